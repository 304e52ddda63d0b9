// Experiment files: the top level (model, initial state, failure, duration), the --set overrides
// and the entry points. Each other section has its reader in a file of its own
// (experiment_sections.hpp).
#include "trispace/io/experiment_io.hpp"

#include <filesystem>
#include <sstream>

#include "experiment_sections.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/caspr.hpp"
#include "trispace/io/model_io.hpp"
#include "trispace/learning/learning.hpp"

namespace trispace {

namespace fs = std::filesystem;

namespace io {

std::string resolvePath(const std::string& base, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base) / path).lexically_normal().string();
}

int readCount(const YamlNode& node) {
  const int v = node.asInt();
  if (v < 1) node.fail("expected an integer >= 1, got " + std::to_string(v));
  return v;
}

std::uint64_t readSeed(const YamlNode& node) {
  const int v = node.asInt();
  if (v < 0) node.fail("expected an integer >= 0, got " + std::to_string(v));
  return static_cast<std::uint64_t>(v);
}

}  // namespace io

namespace {

using io::ErrorKind;
using io::YamlNode;

Experiment readExperiment(const YamlNode& root, const std::string& baseDir) {
  root.allowKeys({"name", "description", "model", "model_format", "model_options", "seed", "initial_state", "trajectory", "control",
                  "plant", "sensing", "failure", "duration", "learning", "robot", "online"});
  Experiment ex;
  ex.sourcePath = root.file();
  ex.name = root.has("name") ? root["name"].asString() : fs::path(root.file()).stem().string();
  if (root.has("description")) ex.description = root["description"].asString();
  const YamlNode modelNode = root["model"];
  const std::string format = root.has("model_format") ? root["model_format"].asString() : "auto";
  if (format != "auto" && format != "yaml" && format != "caspr")
    root["model_format"].fail("unknown model format '" + format + "' (expected yaml, caspr or auto)");
  CasprOptions caspr;
  if (root.has("model_options")) {
    const YamlNode o = root["model_options"];
    o.allowKeys({"cable_set", "opspace_set", "effort_bound"});
    if (o.has("cable_set")) caspr.cableSet = o["cable_set"].asString();
    if (o.has("opspace_set")) caspr.opSet = o["opspace_set"].asString();
    if (o.has("effort_bound")) caspr.defaultEffortBound = o["effort_bound"].asPositive();
  }
  try {
    ex.model = std::make_shared<const Model>(loadModel(io::resolvePath(baseDir, modelNode.asString()), format, caspr));
  } catch (const ModelError& e) {
    // Keep the model file's own location, and say which experiment line pointed to it.
    modelNode.fail(std::string("cannot load the model: ") + e.what());
  }
  const Model& model = *ex.model;
  if (root.has("seed")) ex.seed = readSeed(root["seed"]);
  if (root.has("initial_state")) {
    const YamlNode s = root["initial_state"];
    s.allowKeys({"q", "qdot"});
    if (s.has("q")) ex.run.q0 = s["q"].asVector(model.n);
    if (s.has("qdot")) ex.run.qdot0 = s["qdot"].asVector(model.n);
  }
  // A model may have zero principal moments of inertia; a run needs M positive definite.
  try {
    checkMassMatrix(model, ex.run.q0.size() == model.n ? ex.run.q0 : model.qInitial);
  } catch (const ModelError& e) {
    (root.has("initial_state") ? root["initial_state"] : modelNode).fail(e.what());
  }
  ex.trajectory = readTrajectory(root["trajectory"], baseDir, model);
  ex.theta0 = ReactiveController::defaultTheta(model, 1e-6, 0.0);
  if (root.has("control")) readController(root["control"], model, ex);
  if (root.has("plant")) readPlant(root["plant"], ex);
  if (root.has("sensing")) readSensing(root["sensing"], ex);
  if (root.has("failure")) {
    const YamlNode f = root["failure"];
    f.allowKeys({"max_error", "max_qp_failures"});
    if (f.has("max_error")) ex.run.failure.maxError = f["max_error"].asPositive();
    if (f.has("max_qp_failures")) ex.run.failure.maxQpFailures = readCount(f["max_qp_failures"]);
  }
  if (root.has("duration")) ex.run.duration = root["duration"].asPositive();
  if (root.has("robot"))
    readRobot(root["robot"], ex,
              [&](const std::string& path) { return loadModel(io::resolvePath(baseDir, path), format, caspr); });
  if (root.has("online")) readOnline(root["online"], model, ex);
  if (root.has("learning")) readLearning(root["learning"], model, ex);
  // Catch what only the assembled pieces can tell (sizes, settings the controller rejects, a
  // theta0 outside the learning box).
  try {
    resolveRunDefaults(ex);
    (void)ex.makeSimulation();
    if (ex.hasLearning) {
      VecX lower, upper;
      learningBounds(ex.learning, ex.theta0, lower, upper);
    }
  } catch (const ConfigError& e) {
    root.fail(e.message());
  }
  return ex;
}

// --- Overrides -------------------------------------------------------------------------------

struct Override {
  std::string text, path, value;
};

Override parseOverride(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + text + ": expected key.path=value (for example control.alpha=1e-5)");
  return {text, text.substr(0, eq), text.substr(eq + 1)};
}

void applyOverride(YAML::Node root, const Override& o) {
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + o.text + ": the value is not valid YAML (" + e.msg + ")");
  }
  // Walk "a.b[2].c": maps by key, lists by index; the last key may be new (it is then checked
  // like any key of the file).
  std::vector<std::pair<std::string, int>> parts;
  std::stringstream in(o.path);
  std::string part;
  while (std::getline(in, part, '.')) {
    int index = -1;
    const size_t bracket = part.find('[');
    if (bracket != std::string::npos) {
      // key[N] with N a plain non-negative integer and nothing after the ']' (std::stoi alone
      // would take "q[-1]" as no index and "q[1x]" or "q[1]x" as q[1]).
      const std::string digits = part.substr(bracket + 1, part.size() - bracket - 2);
      const bool valid = part.back() == ']' && !digits.empty() && digits.size() <= 9 &&
                         digits.find_first_not_of("0123456789") == std::string::npos;
      if (!valid)
        throw ConfigError("--set " + o.text + ": '" + part + "' is not key[N] with a list index N = 0, 1, ...");
      index = std::stoi(digits);
      part = part.substr(0, bracket);
    }
    if (part.empty()) throw ConfigError("--set " + o.text + ": empty key in '" + o.path + "'");
    parts.push_back({part, index});
  }
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i < parts.size(); ++i) {
    YAML::Node current = chain.back();
    const bool last = i + 1 == parts.size();
    if (!current.IsMap()) throw ConfigError("--set " + o.text + ": '" + parts[i].first + "' is not inside a mapping");
    if (!current[parts[i].first].IsDefined() && !(last && parts[i].second < 0)) {
      throw ConfigError("--set " + o.text + ": the file has no key '" + parts[i].first + "' here");
    }
    if (parts[i].second >= 0) {
      YAML::Node list = current[parts[i].first];
      if (!list.IsSequence() || parts[i].second >= static_cast<int>(list.size()))
        throw ConfigError("--set " + o.text + ": '" + parts[i].first + "' has no element " +
                          std::to_string(parts[i].second));
      if (last) list[parts[i].second] = value;
      else chain.push_back(list[parts[i].second]);
    } else if (last) {
      current[parts[i].first] = value;
    } else {
      chain.push_back(current[parts[i].first]);
    }
  }
}

Experiment parseWithOverrides(YamlNode root, const std::string& baseDir, const std::vector<std::string>& overrides) {
  std::vector<Override> parsed;
  // Every error names the file the override was applied to.
  for (const auto& text : overrides) {
    try {
      parsed.push_back(parseOverride(text));
      applyOverride(root.raw(), parsed.back());
    } catch (const ConfigError& e) {
      throw ConfigError(root.file() + ": " + e.message());
    }
  }
  try {
    return readExperiment(root, baseDir);
  } catch (const ConfigError& e) {
    // Name the --set an error comes from (its key is, or lies under, the overridden path).
    const std::string& key = e.where().key;
    for (const auto& o : parsed) {
      const std::string& path = o.path;
      const bool under = key.rfind(path, 0) == 0 &&
                         (key.size() == path.size() || key[path.size()] == '.' || key[path.size()] == '[');
      if (under) throw ConfigError(root.file() + ": --set " + o.text + ": " + e.message());
    }
    throw;
  }
}

}  // namespace

Experiment parseExperiment(const std::string& text, const std::string& sourceName, const std::string& baseDirectory,
                           const std::vector<std::string>& overrides) {
  return parseWithOverrides(YamlNode::loadString(text, sourceName, ErrorKind::Config), baseDirectory, overrides);
}

ControlSection parseControlSection(const std::string& text, const std::string& sourceName, const Model& model) {
  Experiment ex;
  ex.theta0 = ReactiveController::defaultTheta(model, 1e-6, 0.0);
  if (text.find_first_not_of(" \t\r\n") != std::string::npos) {
    const YamlNode root = YamlNode::loadString(text, sourceName, ErrorKind::Config);
    if (!root.isMap()) root.fail("expected a mapping of control settings (kp, kd, alpha, beta, ...)");
    readController(root, model, ex);
    try {
      (void)makeController(model, ex.controller);  // settings only the assembled controller can check
    } catch (const ConfigError& e) {
      root.fail(e.message());
    }
  }
  return {ex.controller, ex.theta0, ex.run.frequency};
}

Experiment loadExperiment(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string base = fs::path(path).parent_path().string();
  return parseWithOverrides(YamlNode::loadFile(path, ErrorKind::Config), base.empty() ? "." : base, overrides);
}

}  // namespace trispace
