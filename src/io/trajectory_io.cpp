// The `trajectory:` section of an experiment file: splines, CASPR trajectories, the shapes, pose
// references and repeats (docs/experiment-format.md).
#include "experiment_sections.hpp"

#include "trispace/io/caspr.hpp"
#include "trispace/model/spatial.hpp"
#include "trispace/trajectory/paper.hpp"
#include "trispace/trajectory/pose.hpp"
#include "trispace/trajectory/shapes.hpp"
#include "trispace/trajectory/spline.hpp"

namespace trispace::io {

namespace {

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
}  // namespace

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
