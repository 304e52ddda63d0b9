#include "trispace/io/excitation_io.hpp"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "experiment_sections.hpp"
#include "trispace/base/errors.hpp"
#include "trispace/io/experiment_io.hpp"

namespace trispace {

namespace {

YAML::Node flowList(const Eigen::Ref<const Eigen::VectorXd>& v) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (Eigen::Index i = 0; i < v.size(); ++i) node.push_back(v[i]);
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

YAML::Node rows(const Eigen::MatrixXd& m) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (Eigen::Index r = 0; r < m.rows(); ++r) node.push_back(flowList(m.row(r).transpose()));
  return node;
}

}  // namespace

ExcitationDesign designExcitationFor(const Experiment& ex, ExcitationSettings s, const std::string& method,
                                     int iterations, int periods, double checkStep) {
  const Model& model = *ex.model;
  ExcitationDesign d;
  s.start = ex.run.q0.size() ? ex.run.q0 : model.qInitial;
  s.search.iterations = iterations;
  if (method == "pso") s.search.method = LearningSettings::Method::ParticleSwarm;
  else if (method != "pattern_search") throw ConfigError("--method: expected pattern_search or pso, got '" + method + "'");
  if (periods < 1) throw ConfigError("--periods: expected an integer >= 1, got " + std::to_string(periods));
  d.settings = s;
  d.method = method;
  d.periods = periods;
  d.checkStep = checkStep;
  const auto t0 = std::chrono::steady_clock::now();
  d.result = designExcitation(model, s);
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const JointFourier joint(d.result.coefficients, periods);
  d.check = checkExcitation(model, joint, s, checkStep, d.result.rank);
  return d;
}

std::string excitationSummary(const Model& model, const ExcitationDesign& d) {
  const ExcitationResult& r = d.result;
  const ExcitationCheck& check = d.check;
  std::ostringstream msg;
  msg << std::setprecision(4) << "excitation for " << model.name << ": " << r.rank
      << " identifiable combinations; condition number " << r.initialCondition << " (seeded start) -> "
      << r.condition << " on the design grid (" << d.settings.samples << " samples per period), " << check.condition
      << " on a " << d.checkStep * 1e3 << " ms grid over " << d.periods << " period(s); " << r.evaluations
      << " evaluations (cost " << r.cost << "), " << r.search.iterationsRun << " iterations (" << r.search.stopReason
      << ")\n"
      << "limits on the " << d.checkStep * 1e3 << " ms grid: joint excess " << check.jointExcess
      << ", speed excess " << check.speedExcess << ", samples without feasible tensions " << check.infeasibleSamples
      << " of " << check.samples << ", smallest singular value of J " << check.minJacobianSigma << "\n";
  return msg.str();
}

void requireFeasible(const ExcitationDesign& d) {
  if (!d.result.feasible)
    throw ConfigError("excite: no trajectory within the limits was found (the search ended at cost " +
                      std::to_string(d.result.cost) + ", a violation); the seeded start may already violate them: "
                      "try another --seed, a shorter --period or fewer --harmonics, or wider limits");
}

void writeExcitationDesign(const std::string& experimentPath, const Model& model, const ExcitationDesign& d,
                           const std::string& outputPath) {
  requireFeasible(d);
  const ExcitationSettings& s = d.settings;
  std::ostringstream header;
  header << "Excitation trajectory for " << model.name << ", written by trispace excite " << experimentPath
         << "\n(--seed " << s.seed << " --harmonics " << s.harmonics << " --period " << s.period << " --periods "
         << d.periods << " --max-speed " << s.maxJointSpeed << " --joint-margin " << s.jointMargin
         << " --tension-margin " << s.tensionMargin << " --min-jacobian-sigma " << s.minJacobianSigma << " --samples "
         << s.samples << " --method " << d.method << " --iterations " << s.search.iterations
         << "; docs/calibration.md, \"Excitation trajectory\"):\n"
         << excitationSummary(model, d);
  writeExcitationExperiment(experimentPath, d.result.coefficients, d.periods, outputPath, header.str());
}

void writeExcitationExperiment(const std::string& experimentPath, const FourierCoefficients& c, int periods,
                               const std::string& outputPath, const std::string& header) {
  namespace fs = std::filesystem;
  YAML::Node root;
  try {
    root = YAML::LoadFile(experimentPath);
  } catch (const YAML::Exception& e) {
    throw ConfigError(experimentPath + ": cannot read the experiment: " + e.what());
  }
  if (root["model"] && root["model"].IsScalar()) {
    const fs::path model(root["model"].as<std::string>());
    if (model.is_relative()) {
      const fs::path from = fs::absolute(fs::path(experimentPath)).parent_path() / model;
      const fs::path outDir = fs::absolute(fs::path(outputPath)).parent_path();
      root["model"] = fs::relative(fs::weakly_canonical(from), fs::weakly_canonical(outDir)).generic_string();
    }
  }
  const std::string name = root["name"] && root["name"].IsScalar() ? root["name"].as<std::string>() : std::string("experiment");
  root["name"] = name + "_excitation";
  root["description"] = "the experiment " + name + " with an excitation trajectory for dynamic identification (trispace excite)";
  Eigen::VectorXd q(c.q0.size()), qd(c.q0.size()), qdd(c.q0.size());
  JointFourier(c, periods).evaluate(0.0, q, qd, qdd);
  YAML::Node initial(YAML::NodeType::Map);
  initial["q"] = flowList(q);
  root["initial_state"] = initial;
  YAML::Node traj(YAML::NodeType::Map);
  traj["type"] = "joint_fourier";
  traj["period"] = c.period;
  traj["periods"] = periods;
  traj["q0"] = flowList(c.q0);
  traj["a"] = rows(c.a);
  traj["b"] = rows(c.b);
  root["trajectory"] = traj;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  std::ofstream file(outputPath);
  if (!file) throw ConfigError(outputPath + ": cannot write the experiment");
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) file << "# " << line << "\n";
  file << out.c_str() << "\n";
  if (!file) throw ConfigError(outputPath + ": cannot write the experiment");
}

JointFourier loadJointFourier(const std::string& experimentPath) {
  const Experiment ex = loadExperiment(experimentPath);
  const io::YamlNode root = io::YamlNode::loadFile(experimentPath, io::ErrorKind::Config);
  const io::YamlNode traj = root["trajectory"];
  if (traj["type"].asString() != "joint_fourier") traj["type"].fail("expected a joint_fourier trajectory");
  return *io::readJointFourierSeries(traj, *ex.model);
}

}  // namespace trispace
