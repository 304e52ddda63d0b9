// The `trajectory:` section of an experiment file: splines, CASPR trajectories, the shapes, pose
// references and repeats (docs/experiment-format.md).
#include "experiment_sections.hpp"

#include "trispace/io/caspr.hpp"
#include "trispace/model/spatial.hpp"
#include "trispace/trajectory/fourier.hpp"
#include "trispace/trajectory/paper.hpp"
#include "trispace/trajectory/pose.hpp"
#include "trispace/trajectory/shape_table.hpp"
#include "trispace/trajectory/spline.hpp"

namespace trispace::io {

namespace {

// A spline's keys, as a trajectory or as a pose trajectory's orientation.
const std::vector<const char*> kSplineKeys = {"points", "times", "durations", "velocities", "accelerations"};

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

// A shape's fields as the experiment file gives them.
class YamlShapeValues final : public ShapeValues {
 public:
  explicit YamlShapeValues(const YamlNode& node) : node_(node) {}
  bool has(const char* key) const override { return node_.has(key); }
  double real(const char* key) const override { return node_[key].asDouble(); }
  int integer(const char* key) const override { return node_[key].asInt(); }

 private:
  const YamlNode& node_;
};

// A parametric shape of the table (shape_table.hpp): its frame and its fields, each defaulting to
// the params struct's documented default.
std::shared_ptr<const Trajectory> readShape(const YamlNode& node, const std::string& type) {
  const ShapeFrame frame = readFrame(node);
  try {
    return makeShape(type, frame, YamlShapeValues(node));
  } catch (const ConfigError& e) {
    if (!e.where().file.empty()) throw;  // a value the file gives, already located
    node.fail(e.message());
  }
}

std::shared_ptr<const Trajectory> readPositionTrajectory(const YamlNode& node, const std::string& baseDir, int dim) {
  const std::string type = node["type"].asString();
  // Only the keys this type reads: a 'duration' on a spline or 'laps' on a spherical helix would
  // otherwise be ignored without a word. Shapes also take a frame.
  auto allow = [&](const std::vector<const char*>& own, bool shape) {
    std::vector<const char*> keys = {"type", "repeat", "orientation_euler", "orientation_spline"};
    if (shape) keys.insert(keys.end(), std::begin(kShapeFrameKeys), std::end(kShapeFrameKeys));
    keys.insert(keys.end(), own.begin(), own.end());
    node.allowKeys(keys, "for a " + type + " trajectory");
  };
  if (type == "spline") {
    allow(kSplineKeys, false);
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
  if (const ShapeTypeInfo* shape = findShapeType(type)) {
    std::vector<const char*> own;
    for (const auto& f : shape->fields) own.push_back(f.key.c_str());
    allow(own, true);
    return readShape(node, type);
  }
  std::string expected = "spline, bmarm_star, caspr";
  for (const auto& shape : shapeTypes()) expected += ", " + shape.type;
  expected += " or joint_fourier";
  node["type"].fail("unknown trajectory type '" + type + "' (expected " + expected + ")");
}

// A joint Fourier series (an excitation trajectory, trispace excite), tracked in operational
// space: the pose of the joint trajectory by forward kinematics, with its derivatives.
std::shared_ptr<const Trajectory> readJointFourier(const YamlNode& node, const Model& model) {
  const std::unique_ptr<JointFourier> joint = readJointFourierSeries(node, model);
  const double knotStep = node.has("knot_step") ? node["knot_step"].asPositive() : 0.01;
  try {
    return std::make_shared<QuinticSpline>(operationalReference(model, *joint, knotStep));
  } catch (const ConfigError& e) {
    node.fail(e.message());
  }
}

std::shared_ptr<const Trajectory> readSingleTrajectory(const YamlNode& node, const std::string& baseDir,
                                                       const Model& model) {
  if (node["type"].asString() == "joint_fourier") return readJointFourier(node, model);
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
      spline.allowKeys(kSplineKeys, "");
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
}  // namespace

std::unique_ptr<JointFourier> readJointFourierSeries(const YamlNode& node, const Model& model) {
  node.allowKeys({"type", "repeat", "period", "periods", "q0", "a", "b", "knot_step"}, "for a joint_fourier trajectory");
  FourierCoefficients c;
  c.period = node["period"].asPositive();
  c.q0 = node["q0"].asVector(model.n);
  c.a = node["a"].asMatrix(model.n, -1);
  c.b = node["b"].asMatrix(model.n, static_cast<int>(c.a.cols()));
  const int periods = node.has("periods") ? readCount(node["periods"]) : 1;
  try {
    return std::make_unique<JointFourier>(std::move(c), periods);
  } catch (const ConfigError& e) {
    if (!e.where().file.empty()) throw;
    node.fail(e.message());
  }
}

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

}  // namespace trispace::io
