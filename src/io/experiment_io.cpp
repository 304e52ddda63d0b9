#include "trispace/io/experiment_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/caspr.hpp"
#include "trispace/io/model_io.hpp"
#include "trispace/learning/learning.hpp"
#include "trispace/model/spatial.hpp"
#include "trispace/trajectory/paper.hpp"
#include "trispace/trajectory/pose.hpp"
#include "trispace/trajectory/shapes.hpp"
#include "trispace/trajectory/spline.hpp"
#include "yaml_node.hpp"

namespace trispace {

namespace {

namespace fs = std::filesystem;
using io::ErrorKind;
using io::YamlNode;

std::string resolvePath(const std::string& base, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base) / path).lexically_normal().string();
}

// A count such as an iteration limit: an integer of at least 1 (0 would make every run fail or
// every solve stop at once).
int readCount(const YamlNode& node) {
  const int v = node.asInt();
  if (v < 1) node.fail("expected an integer >= 1, got " + std::to_string(v));
  return v;
}

// A noise seed: an integer >= 0 (a negative one would wrap round to a huge unsigned number).
std::uint64_t readSeed(const YamlNode& node) {
  const int v = node.asInt();
  if (v < 0) node.fail("expected an integer >= 0, got " + std::to_string(v));
  return static_cast<std::uint64_t>(v);
}

// A scalar or a list: a gain on every row, or one per row.
VecX readPerRow(const YamlNode& node, int size) {
  if (node.isScalar()) return VecX::Constant(size, node.asPositive());
  VecX v = node.asVector(size);
  if ((v.array() <= 0.0).any()) node.fail("every value must be positive");
  return v;
}

// --- Trajectories ---------------------------------------------------------------------------

ShapeFrame readFrame(const YamlNode& node) {
  const Vec3 centre = node["centre"].asVec3();
  // One way of giving the axes; keys of another would be ignored.
  const int ways = static_cast<int>(node.has("u") || node.has("v")) + static_cast<int>(node.has("orientation")) +
                   static_cast<int>(node.has("normal") || node.has("u_hint"));
  if (ways > 1) node.fail("give the shape's axes one way: u and v, orientation, or normal (with u_hint)");
  try {
    if (node.has("u") || node.has("v")) return ShapeFrame{centre, node["u"].asVec3(), node["v"].asVec3()};
    if (node.has("orientation")) return ShapeFrame::fromRotation(centre, eulerXYZToRotation(node["orientation"].asVec3()));
    const Vec3 normal = node.has("normal") ? node["normal"].asVec3() : Vec3::UnitZ();
    const Vec3 hint = node.has("u_hint") ? node["u_hint"].asVec3() : Vec3::UnitX();
    return ShapeFrame::fromNormal(centre, normal, hint);
  } catch (const ConfigError& e) {
    node.fail(e.message());
  }
}

std::vector<double> readTimes(const YamlNode& node, int points) {
  // Either absolute times (first 0) or segment durations (one fewer than the points).
  if (node.has("times") == node.has("durations")) node.fail("give either 'times' or 'durations'");
  if (node.has("times")) {
    const VecX t = node["times"].asVector(points);
    return std::vector<double>(t.data(), t.data() + t.size());
  }
  const VecX d = node["durations"].asVector(points - 1);
  std::vector<double> t(1, 0.0);
  for (Eigen::Index i = 0; i < d.size(); ++i) t.push_back(t.back() + d[i]);
  return t;
}

std::shared_ptr<const Trajectory> readSpline(const YamlNode& node, int dim) {
  const MatX points = node["points"].asMatrix(-1, dim);
  const int count = static_cast<int>(points.rows());
  if (count < 2) node["points"].fail("a spline needs at least two points");
  const std::vector<double> times = readTimes(node, count);
  const MatX v = node.has("velocities") ? node["velocities"].asMatrix(count, dim) : MatX::Zero(count, dim);
  const MatX a = node.has("accelerations") ? node["accelerations"].asMatrix(count, dim) : MatX::Zero(count, dim);
  try {
    return std::make_shared<QuinticSpline>(times, points.transpose(), v.transpose(), a.transpose());
  } catch (const ConfigError& e) {
    node.fail(e.message());
  }
}

// One key of a shape's parameters: a real or an integer member of its params struct.
template <typename Params>
struct ShapeField {
  const char* key;
  double Params::*real = nullptr;
  int Params::*integer = nullptr;
  ShapeField(const char* k, double Params::*m) : key(k), real(m) {}
  ShapeField(const char* k, int Params::*m) : key(k), integer(m) {}
};

// A parametric shape: its frame, its duration and its own fields, each defaulting to the
// params struct's documented default.
template <typename Shape, typename Params>
std::shared_ptr<const Trajectory> readShape(const YamlNode& node, std::initializer_list<ShapeField<Params>> fields) {
  Params p;
  p.frame = readFrame(node);
  if (node.has("duration")) p.duration = node["duration"].asDouble();
  for (const auto& f : fields) {
    if (!node.has(f.key)) continue;
    if (f.real) p.*f.real = node[f.key].asDouble();
    else p.*f.integer = node[f.key].asInt();
  }
  try {
    return std::make_shared<Shape>(p);
  } catch (const ConfigError& e) {
    node.fail(e.message());
  }
}

std::shared_ptr<const Trajectory> readPositionTrajectory(const YamlNode& node, const std::string& baseDir, int dim) {
  const std::string type = node["type"].asString();
  // Only the keys this type reads: a 'duration' on a spline or 'laps' on a spherical helix would
  // otherwise be ignored without a word. Shapes also take a frame and a duration.
  auto allow = [&](std::initializer_list<const char*> own, bool shape) {
    std::vector<const char*> keys = {"type", "repeat", "orientation_euler", "orientation_spline"};
    if (shape) keys.insert(keys.end(), {"centre", "normal", "u_hint", "u", "v", "orientation", "duration"});
    keys.insert(keys.end(), own.begin(), own.end());
    node.allowKeys(keys, "for a " + type + " trajectory");
  };
  if (type == "spline") {
    allow({"points", "times", "durations", "velocities", "accelerations"}, false);
    return readSpline(node, dim);
  }
  if (type == "bmarm_star") {
    allow({}, false);
    if (dim != 3) node.fail("the BMArm star is a position trajectory (r = 3)");
    return std::make_shared<QuinticSpline>(bmarmStar());
  }
  if (type == "caspr") {
    allow({"file", "id"}, false);
    const YamlNode fileNode = node["file"];
    const std::string file = resolvePath(baseDir, fileNode.asString());
    const std::string id = node["id"].asString();
    try {
      const CasprTrajectory t = loadCasprOperationalTrajectory(file, id, dim);
      return std::make_shared<QuinticSpline>(t.times, t.y.transpose(), t.ydot.transpose(), t.yddot.transpose());
    } catch (const Error& e) {
      // Keep the XML file's own location, and say which experiment line pointed to it.
      fileNode.fail(std::string("cannot load CASPR trajectory '") + id + "': " + e.what());
    }
  }
  if (dim != 3) node.fail("a " + type + " is a position shape; for a pose space add orientation_euler or orientation_spline");
  if (type == "star") {
    allow({"radius", "first_vertex_angle", "laps"}, true);
    return readShape<Star, StarParams>(node, {{"radius", &StarParams::radius},
                                               {"first_vertex_angle", &StarParams::firstVertexAngle},
                                               {"laps", &StarParams::laps}});
  }
  if (type == "rectangle") {
    allow({"width", "height", "laps"}, true);
    return readShape<Rectangle, RectangleParams>(
        node, {{"width", &RectangleParams::width}, {"height", &RectangleParams::height}, {"laps", &RectangleParams::laps}});
  }
  if (type == "toroidal") {
    allow({"major_radius", "minor_radius", "turns", "laps"}, true);
    return readShape<Toroidal, ToroidalParams>(node, {{"major_radius", &ToroidalParams::majorRadius},
                                                      {"minor_radius", &ToroidalParams::minorRadius},
                                                      {"turns", &ToroidalParams::turns},
                                                      {"laps", &ToroidalParams::laps}});
  }
  if (type == "spherical_helix") {
    allow({"radius", "turns", "polar_start", "polar_end"}, true);
    return readShape<SphericalHelix, SphericalHelixParams>(node, {{"radius", &SphericalHelixParams::radius},
                                                                  {"turns", &SphericalHelixParams::turns},
                                                                  {"polar_start", &SphericalHelixParams::polarStart},
                                                                  {"polar_end", &SphericalHelixParams::polarEnd}});
  }
  if (type == "rose") {
    allow({"amplitude", "k", "laps"}, true);
    return readShape<Rose, RoseParams>(
        node, {{"amplitude", &RoseParams::amplitude}, {"k", &RoseParams::k}, {"laps", &RoseParams::laps}});
  }
  if (type == "cylindrical_sine") {
    allow({"radius", "amplitude", "waves", "laps"}, true);
    return readShape<CylindricalSine, CylindricalSineParams>(node, {{"radius", &CylindricalSineParams::radius},
                                                                    {"amplitude", &CylindricalSineParams::amplitude},
                                                                    {"waves", &CylindricalSineParams::waves},
                                                                    {"laps", &CylindricalSineParams::laps}});
  }
  node["type"].fail("unknown trajectory type '" + type +
                    "' (expected spline, bmarm_star, caspr, star, rectangle, toroidal, spherical_helix, rose or "
                    "cylindrical_sine)");
}

std::shared_ptr<const Trajectory> readSingleTrajectory(const YamlNode& node, const std::string& baseDir,
                                                       const Model& model);

// Any trajectory, optionally run `repeat` times back to back.
std::shared_ptr<const Trajectory> readTrajectory(const YamlNode& node, const std::string& baseDir, const Model& model) {
  auto single = readSingleTrajectory(node, baseDir, model);
  if (!node.has("repeat")) return single;
  const YamlNode repeat = node["repeat"];
  try {
    return std::make_shared<RepeatedTrajectory>(single, repeat.asInt());
  } catch (const ConfigError& e) {
    repeat.fail(e.message());
  }
}

std::shared_ptr<const Trajectory> readSingleTrajectory(const YamlNode& node, const std::string& baseDir,
                                                       const Model& model) {
  // A pose space (r = 6): a position part plus a constant or spline orientation.
  const bool pose = model.r == 6 && model.opSpaces.size() == 1 && model.opSpaces[0].kind == OpSpaceKind::Pose;
  const bool hasOrientation = node.has("orientation_euler") || node.has("orientation_spline");
  const std::string type = node["type"].asString();
  if (pose && hasOrientation) {
    auto position = readPositionTrajectory(node, baseDir, 3);
    if (node.has("orientation_euler") && node.has("orientation_spline"))
      node.fail("give either orientation_euler or orientation_spline");
    try {
      if (node.has("orientation_euler"))
        return std::make_shared<PoseTrajectory>(position, node["orientation_euler"].asVec3());
      const YamlNode spline = node["orientation_spline"];
      spline.allowKeys({"points", "times", "durations", "velocities", "accelerations"});
      return std::make_shared<PoseTrajectory>(position, readSpline(spline, 3));
    } catch (const ConfigError& e) {
      if (!e.where().file.empty()) throw;
      node.fail(e.message());
    }
  }
  if (hasOrientation) node.fail("orientation_euler and orientation_spline need a model with one pose space (r = 6)");
  if (type != "spline" && type != "caspr" && model.r != 3)
    node.fail("a " + type + " trajectory has 3 dimensions but the model's operational space has r = " +
              std::to_string(model.r));
  return readPositionTrajectory(node, baseDir, model.r);
}

// --- Controller ------------------------------------------------------------------------------

void readCommon(const YamlNode& node, AvoidanceCommon& c) {
  c.enabled = node.has("enabled") ? node["enabled"].asBool() : true;
  if (node.has("k1")) c.k1 = node["k1"].asPositive();
  if (node.has("hard")) c.hard = node["hard"].asBool();
  if (node.has("hard_rate")) c.hardRate = node["hard_rate"].asNonNegative();
}

SegmentOwner linkOwner(const YamlNode& node, const Model& model) {
  const int link = model.linkNumber(node.asString());
  if (link <= 0) node.fail("'" + node.asString() + "' is not a link of the model");
  return {SegmentOwner::Kind::Link, link};
}

void readInterference(const YamlNode& node, const Model& model, InterferenceSettings& s) {
  node.allowKeys({"enabled", "k1", "hard", "hard_rate", "buffer", "lambda_w", "hard_limit", "hard_margin", "cables",
                  "links", "link_pairs"});
  readCommon(node, s.common);
  if (node.has("buffer")) s.buffer = node["buffer"].asPositive();
  if (node.has("lambda_w")) s.lambdaW = node["lambda_w"].asPositive();
  if (node.has("hard_limit")) s.hardLimit = node["hard_limit"].asNonNegative();
  if (node.has("hard_margin")) s.hardMargin = node["hard_margin"].asNonNegative();
  std::vector<int> cables;
  if (!node.has("cables") || (node["cables"].isScalar() && node["cables"].asString() == "all")) {
    for (int c = 0; c < model.m; ++c) cables.push_back(c);
  } else {
    const YamlNode list = node["cables"];
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string name = list.at(i).asString();
      int found = -1;
      for (int c = 0; c < model.m; ++c)
        if (model.cables[c].name == name) found = c;
      if (found < 0) list.at(i).fail("'" + name + "' is not a cable of the model");
      cables.push_back(found);
    }
  }
  s.pairs.clear();
  if (node.has("links")) {
    const YamlNode links = node["links"];
    for (size_t i = 0; i < links.size(); ++i) {
      const SegmentOwner link = linkOwner(links.at(i), model);
      // A cable attached to the link touches it by construction: its distance is the
      // attachment's offset, not an interference to avoid, so that pair is left out.
      for (int c : cables) {
        const auto& points = model.cables[c].attachments;
        const bool attached = std::any_of(points.begin(), points.end(), [&](const Attachment& a) { return a.link == link.index; });
        if (!attached) s.pairs.push_back({{SegmentOwner::Kind::Cable, c}, link});
      }
    }
  }
  if (node.has("link_pairs")) {
    const YamlNode pairs = node["link_pairs"];
    for (size_t i = 0; i < pairs.size(); ++i) {
      const YamlNode pair = pairs.at(i);
      if (pair.size() != 2) pair.fail("a link pair is a list of two link names");
      s.pairs.push_back({linkOwner(pair.at(0), model), linkOwner(pair.at(1), model)});
    }
  }
  if (s.common.enabled && s.pairs.empty()) node.fail("interference needs 'links' (cable-link pairs) or 'link_pairs'");
}

void readController(const YamlNode& node, const Model& model, Experiment& ex) {
  node.allowKeys({"frequency", "kp", "kd", "alpha", "beta", "d", "wq", "wa", "pinv", "null_space",
                  "monitor_manipulability", "manipulability", "interference", "joint_limits", "qp"});
  ControllerSettings& c = ex.controller;
  if (node.has("frequency")) ex.run.frequency = node["frequency"].asPositive();
  if (node.has("kp")) c.kp = readPerRow(node["kp"], model.r);
  if (node.has("kd")) c.kd = readPerRow(node["kd"], model.r);
  if (node.has("wq")) c.wq = readPerRow(node["wq"], model.n);
  if (node.has("wa")) c.wa = readPerRow(node["wa"], model.m + model.p);
  const double alpha = node.has("alpha") ? node["alpha"].asPositive() : 1e-6;
  const double beta = node.has("beta") ? node["beta"].asNonNegative() : 0.0;
  ex.theta0 = ReactiveController::defaultTheta(model, alpha, beta);
  if (node.has("d")) ex.theta0.head(model.n) = node["d"].asVector(model.n);
  if (node.has("pinv")) {
    const YamlNode p = node["pinv"];
    p.allowKeys({"epsilon", "damping"});
    if (p.has("epsilon")) c.pinvEpsilon = p["epsilon"].asPositive();
    if (p.has("damping")) c.pinvDamping = p["damping"].asPositive();  // 0 would leave a singular J undamped
  }
  if (node.has("monitor_manipulability")) c.monitorManipulability = node["monitor_manipulability"].asBool();
  if (node.has("null_space")) {  // an extension beyond the paper, off by default (docs/controller.md)
    const YamlNode ns = node["null_space"];
    ns.allowKeys({"kp", "kd"});
    if (ns.has("kp")) c.nullSpaceKp = ns["kp"].asNonNegative();
    if (ns.has("kd")) c.nullSpaceKd = ns["kd"].asNonNegative();
  }
  if (node.has("manipulability")) {
    const YamlNode m = node["manipulability"];
    m.allowKeys({"enabled", "k1", "hard", "hard_rate", "weight", "hard_min", "hard_margin"});
    readCommon(m, c.manipulability.common);
    if (m.has("weight")) c.manipulability.weight = m["weight"].asNonNegative();
    if (m.has("hard_min")) c.manipulability.hardMin = m["hard_min"].asDouble();
    if (m.has("hard_margin")) c.manipulability.hardMargin = m["hard_margin"].asNonNegative();
  }
  if (node.has("interference")) readInterference(node["interference"], model, c.interference);
  if (node.has("joint_limits")) {
    const YamlNode j = node["joint_limits"];
    j.allowKeys({"enabled", "k1", "hard", "hard_rate", "buffer_fraction", "weight", "hard_margin"});
    readCommon(j, c.jointLimits.common);
    if (j.has("buffer_fraction")) c.jointLimits.bufferFraction = j["buffer_fraction"].asNonNegative();
    if (j.has("weight")) c.jointLimits.weight = j["weight"].asNonNegative();
    if (j.has("hard_margin")) c.jointLimits.hardMargin = j["hard_margin"].asNonNegative();
  }
  if (node.has("qp")) {
    const YamlNode q = node["qp"];
    q.allowKeys({"formulation", "max_iterations", "feasibility_tol", "dependency_tol"});
    if (q.has("formulation")) {
      const std::string f = q["formulation"].asString();
      if (f == "auto") c.qpFormulation = QpFormulation::Automatic;
      else if (f == "full") c.qpFormulation = QpFormulation::Full;
      else if (f == "reduced") c.qpFormulation = QpFormulation::Reduced;
      else q["formulation"].fail("unknown QP formulation '" + f + "' (expected auto, full or reduced)");
    }
    if (q.has("max_iterations")) c.qp.maxIterations = readCount(q["max_iterations"]);
    if (q.has("feasibility_tol")) c.qp.feasibilityTol = q["feasibility_tol"].asPositive();
    if (q.has("dependency_tol")) c.qp.dependencyTol = q["dependency_tol"].asPositive();
  }
}

void readPlant(const YamlNode& node, Experiment& ex) {
  node.allowKeys({"mode", "substeps", "predict_from", "mass_scale", "inertia_scale", "random_relative", "seed"});
  PlantSettings& p = ex.plant;
  if (node.has("mode")) {
    const std::string mode = node["mode"].asString();
    if (mode == "length") p.mode = ActuationMode::Length;
    else if (mode == "force") p.mode = ActuationMode::Force;
    else node["mode"].fail("unknown plant mode '" + mode + "' (expected length or force)");
  }
  if (node.has("predict_from")) {
    const std::string from = node["predict_from"].asString();
    if (from == "estimate") p.predictFrom = PredictionStart::Estimate;
    else if (from == "command") p.predictFrom = PredictionStart::Command;
    else node["predict_from"].fail("unknown prediction start '" + from + "' (expected estimate or command)");
  }
  if (node.has("substeps")) p.substeps = readCount(node["substeps"]);
  if (node.has("mass_scale")) p.massScale = node["mass_scale"].asPositive();
  if (node.has("inertia_scale")) p.inertiaScale = node["inertia_scale"].asPositive();
  if (node.has("random_relative")) {
    p.randomRelative = node["random_relative"].asNonNegative();
    if (p.randomRelative >= 1.0) node["random_relative"].fail("random_relative must be below 1");
  }
  if (node.has("seed")) p.seed = readSeed(node["seed"]);
  // In length mode the plant goes where the commanded lengths put it: its own inertia plays no
  // part, so a perturbation there would be silently ignored.
  if (p.mode == ActuationMode::Length) {
    for (const char* key : {"mass_scale", "inertia_scale", "random_relative"})
      if (node.has(key))
        node[key].fail(std::string(key) + " has no effect in length mode (the plant follows the commanded cable "
                       "lengths); use mode: force to simulate a plant heavier or lighter than the model");
  }
}

void readSensing(const YamlNode& node, Experiment& ex) {
  node.allowKeys({"perfect", "length_noise_std", "encoder_noise_std", "velocity_cutoff_hz", "fk"});
  SensingSettings& s = ex.sensing;
  if (node.has("perfect")) s.perfect = node["perfect"].asBool();
  if (node.has("length_noise_std")) s.lengthNoiseStd = node["length_noise_std"].asNonNegative();
  if (node.has("encoder_noise_std")) s.encoderNoiseStd = node["encoder_noise_std"].asNonNegative();
  if (node.has("velocity_cutoff_hz")) s.velocityCutoffHz = node["velocity_cutoff_hz"].asNonNegative();
  if (node.has("fk")) {
    const YamlNode f = node["fk"];
    f.allowKeys({"max_iterations", "tolerance", "step_tolerance", "damping"});
    if (f.has("max_iterations")) s.fk.maxIterations = readCount(f["max_iterations"]);
    if (f.has("tolerance")) s.fk.tolerance = f["tolerance"].asPositive();
    if (f.has("step_tolerance")) s.fk.stepTolerance = f["step_tolerance"].asPositive();
    if (f.has("damping")) s.fk.damping = f["damping"].asPositive();
  }
}

// A positive scale per link: one number for every link, or a list.
VecX readLinkScales(const YamlNode& node, int links) {
  const VecX v = node.isScalar() ? VecX::Constant(links, node.asPositive()) : node.asVector(links);
  if (!(v.array() > 0.0).all()) node.fail("scales must be positive");
  return v;
}

// The hardware-like robot (docs/experiment-format.md, `robot:`); every effect is off by default.
void readRobot(const YamlNode& node, Experiment& ex) {
  node.allowKeys({"rate", "substeps", "settle_time", "mismatch", "cables", "friction", "winch", "encoder",
                  "load_cells", "latency"});
  RobotSettings& r = ex.robot;
  const Model& model = *ex.model;
  if (node.has("rate")) r.rate = node["rate"].asPositive();
  if (node.has("substeps")) r.substeps = readCount(node["substeps"]);
  if (node.has("settle_time")) r.settleTime = node["settle_time"].asNonNegative();
  if (node.has("mismatch")) {
    const YamlNode m = node["mismatch"];
    m.allowKeys({"mass_scale", "inertia_scale", "com_offset", "attachment_offset", "seed"});
    if (m.has("mass_scale")) r.mismatch.massScale = readLinkScales(m["mass_scale"], model.numLinks());
    if (m.has("inertia_scale")) r.mismatch.inertiaScale = readLinkScales(m["inertia_scale"], model.numLinks());
    if (m.has("com_offset")) {
      const YamlNode c = m["com_offset"];
      // [x, y, z] for every link, or one [x, y, z] per link.
      const bool perLink = c.isSequence() && c.size() > 0 && c.at(0).isSequence();
      if (perLink && static_cast<int>(c.size()) != model.numLinks())
        c.fail("com_offset: expected one [x, y, z] per link (" + std::to_string(model.numLinks()) + ")");
      for (int k = 0; k < model.numLinks(); ++k) r.mismatch.comOffset.push_back(perLink ? c.at(k).asVec3() : c.asVec3());
    }
    if (m.has("attachment_offset")) r.mismatch.attachmentOffset = m["attachment_offset"].asNonNegative();
    if (m.has("seed")) r.mismatch.seed = readSeed(m["seed"]);
  }
  if (node.has("cables")) {
    const YamlNode c = node["cables"];
    c.allowKeys({"stiffness", "damping"});
    if (c.has("stiffness")) r.cables.stiffness = c["stiffness"].asPositive();
    if (c.has("damping")) r.cables.damping = c["damping"].asNonNegative();
  }
  if (node.has("friction")) {
    const YamlNode f = node["friction"];
    f.allowKeys({"coulomb", "viscous", "velocity_epsilon"});
    if (f.has("coulomb")) r.friction.coulomb = f["coulomb"].asNonNegative();
    if (f.has("viscous")) r.friction.viscous = f["viscous"].asNonNegative();
    if (f.has("velocity_epsilon")) r.friction.velocityEpsilon = f["velocity_epsilon"].asPositive();
  }
  if (node.has("winch")) {
    const YamlNode w = node["winch"];
    w.allowKeys({"bandwidth_hz", "rate_limit", "tension_max", "force_feedforward"});
    if (w.has("bandwidth_hz")) r.winch.bandwidthHz = w["bandwidth_hz"].asPositive();
    if (w.has("rate_limit")) r.winch.rateLimit = w["rate_limit"].asPositive();
    if (w.has("tension_max")) r.winch.tensionMax = w["tension_max"].asPositive();
    if (w.has("force_feedforward")) r.winch.forceFeedforward = w["force_feedforward"].asBool();
  }
  if (node.has("encoder")) {
    const YamlNode e = node["encoder"];
    e.allowKeys({"resolution", "noise_std", "stretch_compensation"});
    if (e.has("resolution")) r.sensors.encoderResolution = e["resolution"].asPositive();
    if (e.has("stretch_compensation")) r.sensors.stretchCompensation = e["stretch_compensation"].asBool();
    if (e.has("noise_std")) r.sensors.encoderNoiseStd = e["noise_std"].asNonNegative();
  }
  if (node.has("load_cells")) {
    const YamlNode l = node["load_cells"];
    l.allowKeys({"noise_std"});
    r.sensors.loadCells = true;
    if (l.has("noise_std")) r.sensors.loadCellNoiseStd = l["noise_std"].asNonNegative();
  }
  if (node.has("latency")) {
    const YamlNode l = node["latency"];
    l.allowKeys({"feedback", "command"});
    if (l.has("feedback")) r.feedbackLatency = l["feedback"].asNonNegative();
    if (l.has("command")) r.commandLatency = l["command"].asNonNegative();
  }
  // Friction, winch dynamics and load cells act through the cables' tensions: they need elastic
  // cables (an ideal, inextensible cable has no tension of its own in length mode).
  if (!r.elastic()) {
    for (const char* key : {"friction", "winch", "load_cells"})
      if (node.has(key) && !(std::string(key) == "load_cells" && ex.plant.mode == ActuationMode::Force))
        node[key].fail(std::string(key) + " acts through the cables' tensions: give cables.stiffness (elastic "
                       "cables between winch and attachment)");
  } else {
    if (ex.plant.mode != ActuationMode::Length)
      node["cables"].fail("elastic cables model length-controlled winches: use plant mode length");
    if (model.p > 0) node["cables"].fail("elastic cables are modelled for robots without active joints (an MCDR)");
  }
}

void readOnline(const YamlNode& node, const Model& model, Experiment& ex) {
  node.allowKeys({"max_feedback_age_periods", "startup_timeout", "length_min", "length_max", "joint_margin"});
  WatchdogSettings& w = ex.watchdog;
  if (node.has("max_feedback_age_periods")) w.maxAgePeriods = node["max_feedback_age_periods"].asPositive();
  if (node.has("startup_timeout")) w.startupTimeout = node["startup_timeout"].asPositive();
  if (node.has("length_min")) w.lengthMin = node["length_min"].isScalar()
                                               ? VecX::Constant(model.m, node["length_min"].asNonNegative())
                                               : node["length_min"].asVector(model.m);
  if (node.has("length_max")) w.lengthMax = node["length_max"].isScalar()
                                               ? VecX::Constant(model.m, node["length_max"].asPositive())
                                               : node["length_max"].asVector(model.m);
  if (node.has("joint_margin")) w.jointMargin = node["joint_margin"].asNonNegative();
}

VecX readBound(const YamlNode& node, int size) {
  if (node.isScalar()) return VecX::Constant(size, node.asDouble());
  return node.asVector(size);
}

void readLearning(const YamlNode& node, const Model& model, Experiment& ex) {
  node.allowKeys({"method", "iterations", "step", "min_step", "rho_ilc", "particles", "inertia", "phi_p", "phi_g",
                  "theta_min", "theta_max", "weights", "normalisation", "noise"});
  LearningSettings& l = ex.learning;
  ex.hasLearning = true;
  if (node.has("method")) {
    const std::string method = node["method"].asString();
    if (method == "pattern_search") l.method = LearningSettings::Method::PatternSearch;
    else if (method == "pso") l.method = LearningSettings::Method::ParticleSwarm;
    else node["method"].fail("unknown learning method '" + method + "' (expected pattern_search or pso)");
  }
  if (node.has("iterations")) l.iterations = readCount(node["iterations"]);
  if (node.has("step")) l.step = node["step"].asPositive();
  if (node.has("min_step")) l.minStep = node["min_step"].asPositive();
  if (node.has("rho_ilc")) {
    l.rhoIlc = node["rho_ilc"].asPositive();
    if (l.rhoIlc > 1.0) node["rho_ilc"].fail("rho_ilc must be in (0, 1]");
  }
  if (node.has("particles")) l.particles = readCount(node["particles"]);
  if (node.has("inertia")) l.inertia = node["inertia"].asDouble();
  if (node.has("phi_p")) l.phiP = node["phi_p"].asNonNegative();
  if (node.has("phi_g")) l.phiG = node["phi_g"].asNonNegative();
  const int dim = model.n + 2;
  if (node.has("theta_min")) l.thetaMin = readBound(node["theta_min"], dim);
  if (node.has("theta_max")) l.thetaMax = readBound(node["theta_max"], dim);
  if (l.thetaMin.size() > 0 && l.thetaMax.size() > 0) {
    for (int i = 0; i < dim; ++i)
      if (l.thetaMin[i] > l.thetaMax[i])
        node["theta_min"].fail("theta_min[" + std::to_string(i) + "] is above theta_max[" + std::to_string(i) + "]");
  }
  if (node.has("weights")) {
    const YamlNode w = node["weights"];
    w.allowKeys({"tracking", "cable", "direct"});
    if (w.has("tracking")) l.rhoE = w["tracking"].asNonNegative();
    if (w.has("cable")) l.rhoC = w["cable"].asNonNegative();
    if (w.has("direct")) l.rhoD = w["direct"].asNonNegative();
  }
  if (node.has("normalisation")) {
    const std::string n = node["normalisation"].asString();
    if (n == "initial") l.normalisation = LearningSettings::Normalisation::Initial;
    else if (n == "running_best") l.normalisation = LearningSettings::Normalisation::RunningBest;
    else if (n == "separate") l.normalisation = LearningSettings::Normalisation::Separate;
    else node["normalisation"].fail("unknown normalisation '" + n + "' (expected initial, running_best or separate)");
  }
  if (node.has("noise")) {
    const std::string n = node["noise"].asString();
    if (n == "common") l.noise = LearningSettings::Noise::Common;
    else if (n == "per_iteration") l.noise = LearningSettings::Noise::PerIteration;
    else if (n == "per_evaluation") l.noise = LearningSettings::Noise::PerEvaluation;
    else node["noise"].fail("unknown noise mode '" + n + "' (expected common, per_iteration or per_evaluation)");
  }
}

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
  try {
    CasprOptions caspr;
    if (root.has("model_options")) {
      const YamlNode o = root["model_options"];
      o.allowKeys({"cable_set", "opspace_set", "effort_bound"});
      if (o.has("cable_set")) caspr.cableSet = o["cable_set"].asString();
      if (o.has("opspace_set")) caspr.opSet = o["opspace_set"].asString();
      if (o.has("effort_bound")) caspr.defaultEffortBound = o["effort_bound"].asPositive();
    }
    ex.model = std::make_shared<const Model>(loadModel(resolvePath(baseDir, modelNode.asString()), format, caspr));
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
  if (root.has("robot")) readRobot(root["robot"], ex);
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
      (void)ReactiveController(model, ex.controller);  // settings only the assembled controller can check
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
