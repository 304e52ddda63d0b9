// Operational references: the shapes of the paper's Table II, quintic splines through waypoints,
// constant, pose and repeated trajectories, each evaluated at one time or at many (vectorised).
#include <Eigen/Geometry>
#include <limits>

#include "common.hpp"
#include "trispace/model/spatial.hpp"
#include "trispace/trajectory/paper.hpp"
#include "trispace/trajectory/pose.hpp"
#include "trispace/trajectory/shape_table.hpp"
#include "trispace/trajectory/spline.hpp"

namespace trispace::python {

namespace {

using TrajectoryPtr = std::shared_ptr<Trajectory>;

// x_d, xdot_d, xddot_d at t: vectors for a scalar t, (len(t), dim) arrays for an array of times.
py::tuple evaluateAt(const Trajectory& traj, py::object t) {
  const int d = traj.dim();
  const bool scalar = py::isinstance<py::float_>(t) || py::isinstance<py::int_>(t) ||
                      (py::isinstance<py::array>(t) && py::reinterpret_borrow<py::array>(t).ndim() == 0);
  if (scalar) {
    if (py::isinstance<py::bool_>(t)) throw py::type_error("t: expected a time in seconds, got a bool");
    const double time = toDouble(t, "t");
    VecX x(d), xd(d), xdd(d);
    traj.evaluate(time, x, xd, xdd);
    return py::make_tuple(x, xd, xdd);
  }
  const VecX times = toVector(t, "t", -1, false);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor x(times.size(), d), xd(times.size(), d), xdd(times.size(), d);
  VecX a(d), b(d), c(d);
  for (Eigen::Index k = 0; k < times.size(); ++k) {
    traj.evaluate(times[k], a, b, c);
    x.row(k) = a.transpose();
    xd.row(k) = b.transpose();
    xdd.row(k) = c.transpose();
  }
  return py::make_tuple(x, xd, xdd);
}

// A spline's waypoints, given as rows (as in an experiment file), as the d x N columns the
// spline takes; velocities and accelerations may be None (rest).
struct Waypoints {
  MatX points, velocities, accelerations;
  Waypoints(py::object p, py::object v, py::object a) : points(toMatrix(p, "points", -1, -1).transpose()) {
    if (!v.is_none()) velocities = toMatrix(v, "velocities", points.cols(), points.rows()).transpose();
    if (!a.is_none()) accelerations = toMatrix(a, "accelerations", points.cols(), points.rows()).transpose();
  }
};

// A shape's keyword arguments: its frame's and its fields' (shape_table.hpp); any other is an
// error.
class KwargsValues final : public ShapeValues {
 public:
  KwargsValues(const py::kwargs& kw, const std::vector<std::string>& known, const char* className) : kw_(kw) {
    for (auto item : kw_) {
      const std::string key = item.first.cast<std::string>();
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw py::type_error(std::string(className) + "() got an unexpected keyword argument '" + key + "' (expected " +
                           list + ")");
    }
  }
  bool has(const char* key) const override { return kw_.contains(key); }
  double real(const char* key) const override { return toDouble(kw_[key], key); }
  int integer(const char* key) const override {
    const long long v = toInteger(kw_[key], key);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      throw py::value_error(std::string(key) + ": " + std::to_string(v) + " is out of range");
    return static_cast<int>(v);
  }
  Vec3 vec3(const char* key, const Vec3& fallback) const {
    return has(key) ? Vec3(toVector(kw_[key], key, 3)) : fallback;
  }

 private:
  const py::kwargs& kw_;
};

// The frame as the experiment file gives it: centre with u and v, orientation, or normal with u_hint.
ShapeFrame readFrame(const KwargsValues& r) {
  const Vec3 centre = r.vec3("centre", Vec3::Zero());
  const bool uv = r.has("u") || r.has("v"), orientation = r.has("orientation"),
             normal = r.has("normal") || r.has("u_hint");
  if (uv + orientation + normal > 1)
    throw py::value_error("give the shape's axes one way: u and v, orientation, or normal (with u_hint)");
  if (uv) return ShapeFrame{centre, r.vec3("u", Vec3::UnitX()), r.vec3("v", Vec3::UnitY())};
  if (orientation) return ShapeFrame::fromRotation(centre, eulerXYZToRotation(r.vec3("orientation", Vec3::Zero())));
  return ShapeFrame::fromNormal(centre, r.vec3("normal", Vec3::UnitZ()), r.vec3("u_hint", Vec3::UnitX()));
}

constexpr const char* kFrameDoc = R"doc(
Where the shape lies, as in an experiment file: centre (3), and its axes either as u and v
(orthonormal), as orientation (XYZ Euler angles of [u v w]), or as normal (w) with u_hint.
duration is in seconds. Formulas, start points and defaults: docs/trajectories.md.)doc";

// A shape class of the table, whose constructor takes the frame and the fields as keyword
// arguments: "Star(centre=, radius=0.1, ...): what it draws", a line per field, the frame.
template <typename Spec>
void bindShape(py::module_& m, const Spec& spec) {
  using Shape = typename Spec::Shape;
  std::vector<std::string> known(std::begin(kShapeFrameKeys), std::end(kShapeFrameKeys));
  std::string signature = std::string(spec.className) + "(centre=";
  std::string fields;
  for (const auto& f : spec.fields) {
    known.push_back(f.key);
    signature += std::string(", ") + f.key + "=" + formatShapeDefault(f.defaultValue);
    fields += std::string("\n") + f.key + (*f.unit ? std::string(" (") + f.unit + ")" : "") + ": " + f.meaning;
  }
  const std::string doc = signature + ", ...): " + spec.summary + ".\n" + fields + "\n" + kFrameDoc;
  py::class_<Shape, Trajectory, std::shared_ptr<Shape>>(m, spec.className, doc.c_str())
      .def(py::init([&spec, known](const py::kwargs& kw) {
        const KwargsValues values(kw, known, spec.className);
        return std::make_shared<Shape>(shapeParams(spec, readFrame(values), values));
      }));
}

}  // namespace

void bindTrajectories(py::module_& m) {
  py::class_<Trajectory, TrajectoryPtr>(m, "Trajectory", R"doc(
An operational reference x_d(t) with analytic derivatives (dim = the model's r). Outside
[0, duration] it holds its end value at rest. evaluate(t) gives (x_d, xdot_d, xddot_d).
)doc")
      .def_property_readonly("dim", &Trajectory::dim, "Rows of x_d (3 for a position, 6 for a pose)")
      .def_property_readonly("duration", &Trajectory::duration, "Seconds")
      .def("evaluate", &evaluateAt, py::arg("t"), R"doc(
(x_d, xdot_d, xddot_d) at t: three vectors (dim,) for a scalar time, three arrays
(len(t), dim) for an array of times (evaluated in C++, no Python loop).
)doc")
      .def("__repr__", [](const Trajectory& t) {
        return "<trispace.Trajectory dim=" + std::to_string(t.dim()) + ", duration=" + std::to_string(t.duration()) +
               " s>";
      });

  py::class_<QuinticSpline, Trajectory, std::shared_ptr<QuinticSpline>>(m, "QuinticSpline", R"doc(
A quintic spline through waypoints (C2; each waypoint passed with its velocity and
acceleration), CASPR's quintic_spline_trajectory.

QuinticSpline(times, points, velocities=None, accelerations=None): times (N,) absolute seconds,
strictly increasing, times[0] >= 0; points (N, dim), one row per waypoint as in an experiment
file; velocities and accelerations (N, dim) or None for rest at every waypoint.
)doc")
      .def(py::init([](py::object times, py::object points, py::object velocities, py::object accelerations) {
             const Waypoints w(points, velocities, accelerations);
             const VecX t = toVector(times, "times", w.points.cols());
             return std::make_shared<QuinticSpline>(std::vector<double>(t.data(), t.data() + t.size()), w.points,
                                                    w.velocities, w.accelerations);
           }),
           py::arg("times"), py::arg("points"), py::arg("velocities") = py::none(),
           py::arg("accelerations") = py::none())
      .def_static(
          "from_durations",
          [](py::object durations, py::object points, py::object velocities, py::object accelerations) {
            const Waypoints w(points, velocities, accelerations);
            const VecX d = toVector(durations, "durations", std::max<Eigen::Index>(w.points.cols() - 1, 0));
            return std::make_shared<QuinticSpline>(QuinticSpline::fromSegmentDurations(
                std::vector<double>(d.data(), d.data() + d.size()), w.points, w.velocities, w.accelerations));
          },
          py::arg("durations"), py::arg("points"), py::arg("velocities") = py::none(),
          py::arg("accelerations") = py::none(),
          "The same from segment durations (N - 1 of them; the first waypoint is at t = 0).")
      .def_property_readonly("times", [](const QuinticSpline& s) { return s.times(); })
      .def_property_readonly(
          "points", [](const QuinticSpline& s) { return MatX(s.positions().transpose()); },
          "(N, dim): one row per waypoint");

  m.def(
      "bmarm_star", [] { return std::make_shared<QuinticSpline>(bmarmStar()); },
      "The BMArm star of the paper's Fig. 4 (Table I): the reference model's star_m spline, 5 s.");

  py::class_<ConstantTrajectory, Trajectory, std::shared_ptr<ConstantTrajectory>>(
      m, "ConstantTrajectory", "ConstantTrajectory(value, duration): x_d = value at rest (a hold).")
      .def(py::init([](py::object value, double duration) {
             return std::make_shared<ConstantTrajectory>(toVector(value, "value", -1), duration);
           }),
           py::arg("value"), py::arg("duration"));

  py::class_<RepeatedTrajectory, Trajectory, std::shared_ptr<RepeatedTrajectory>>(
      m, "RepeatedTrajectory",
      "RepeatedTrajectory(trajectory, times): a closed trajectory (ending where it starts, at rest) run back to back.")
      .def(py::init([](TrajectoryPtr inner, int times) {
             if (!inner) throw py::type_error("trajectory: expected a trispace.Trajectory, got None");
             return std::make_shared<RepeatedTrajectory>(inner, times);
           }),
           py::arg("trajectory"), py::arg("times"));

  py::class_<PoseTrajectory, Trajectory, std::shared_ptr<PoseTrajectory>>(m, "PoseTrajectory", R"doc(
PoseTrajectory(position, orientation): a pose reference (dim 6) x = [p; e] for a pose space:
a position trajectory (dim 3) and XYZ Euler angles e, either constant (3 numbers) or a dim-3
trajectory of the angles (usually a QuinticSpline).
)doc")
      .def(py::init([](TrajectoryPtr position, py::object orientation) -> std::shared_ptr<PoseTrajectory> {
             if (!position) throw py::type_error("position: expected a trispace.Trajectory, got None");
             if (py::isinstance<Trajectory>(orientation))
               return std::make_shared<PoseTrajectory>(position, orientation.cast<TrajectoryPtr>());
             return std::make_shared<PoseTrajectory>(position, Vec3(toVector(orientation, "orientation", 3)));
           }),
           py::arg("position"), py::arg("orientation"));

  forEachShape([&](const auto& spec) { bindShape(m, spec); });
}

}  // namespace trispace::python
