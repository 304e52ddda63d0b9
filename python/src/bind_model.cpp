// trispace.Model: loading, sizes and names, the model's terms at a state, forward and inverse
// dynamics, forward kinematics from cable lengths.
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>

#include "common.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/model_io.hpp"
#include "trispace/io/run_io.hpp"
#include "trispace/io/urdf.hpp"
#include "trispace/sim/estimation.hpp"

namespace trispace::python {

namespace {

// The state arguments of the one-off computations: q defaults to q_initial, qdot to rest.
void setState(const ModelHandle& h, py::object q, py::object qdot) {
  const Model& model = *h.model;
  const VecX qv = toVectorOr(q, "q", model.n, model.qInitial);
  const VecX qdotv = toVectorOr(qdot, "qdot", model.n, VecX::Zero(model.n));
  updateModel(model, *h.data, qv, qdotv);
}

// A URDF robot and its cable sidecar (the default one beside it when none is named). A missing
// URDF or sidecar is a FileNotFoundError, as a missing model is, in a build that reads URDF; in
// one without liburdfdom, the ModelError that says so comes whatever the files.
Model loadUrdf(const std::string& path, const std::optional<std::filesystem::path>& cables) {
  const std::string sidecar = cables ? cables->string() : urdfSidecarPath(path);
  if (!urdfReaderAvailable()) return loadUrdfModel(path, sidecar);
  return loadFrom(path, [&] { return loadFrom(sidecar, [&] { return loadUrdfModel(path, sidecar); }); });
}

bool isUrdf(const std::string& path, const std::string& format) {
  return format == "urdf" || (format == "auto" && std::filesystem::path(path).extension() == ".urdf");
}

// Names of the actuation vector a = [f; tau], as summary.json and the plots label them.
std::vector<std::string> actuatorNames(const Model& model) {
  std::vector<std::string> names;
  for (const auto& cable : model.cables) names.push_back("f_" + cable.name);
  for (int dof : model.activeDofs) names.push_back("tau" + std::to_string(dof + 1));
  return names;
}

}  // namespace

void bindModel(py::module_& m) {
  m.def("urdf_reader_available", &urdfReaderAvailable,
        "Whether this trispace reads URDF (it was built with liburdfdom); Model.load of a URDF needs it.");
  py::class_<FkResult>(m, "ForwardKinematicsResult", "What forward kinematics from cable lengths found.")
      .def_readonly("converged", &FkResult::converged, "True when the lengths were matched (or the step vanished)")
      .def_readonly("iterations", &FkResult::iterations, "Levenberg-Marquardt iterations used")
      .def_readonly("residual", &FkResult::residual, "||s1(q) - l|| at the returned q (m)")
      .def("__repr__", [](const FkResult& r) {
        std::ostringstream s;
        s << "ForwardKinematicsResult(converged=" << (r.converged ? "True" : "False") << ", iterations=" << r.iterations
          << ", residual=" << std::setprecision(3) << r.residual << ")";
        return s.str();
      });

  py::class_<ModelHandle, std::shared_ptr<ModelHandle>>(m, "Model", R"doc(
A robot model: links, joints, cables, active joints and operational spaces (fixed once loaded).

Load one with Model.load(path). Sizes: n joints (degrees of freedom), m cables, p active joint
efforts, r operational rows. The actuation vector is a = [f (m cable forces); tau (p efforts)],
and the equations of motion are M qdd + C + G = B a with B = [-L^T  A].
)doc")
      .def_static(
          "load",
          [](const std::filesystem::path& file, const std::string& format, const std::string& cableSet,
             const std::string& opspaceSet, double effortBound, const std::optional<std::filesystem::path>& cables) {
            const std::string path = file.string();
            if (isUrdf(path, format)) {
              return std::make_shared<ModelHandle>(std::make_shared<const Model>(loadUrdf(path, cables)), path);
            }
            if (cables)
              throw py::value_error("cables: a cable sidecar goes with a URDF (a .urdf file, or format=\"urdf\"); " + path +
                                    " is read as " + (format == "auto" ? std::string("a trispace YAML or CASPR model") : format));
            CasprOptions caspr;
            caspr.cableSet = cableSet;
            caspr.opSet = opspaceSet;
            caspr.defaultEffortBound = effortBound;
            auto model = loadFrom(path, [&] { return loadModel(path, format, caspr); });
            return std::make_shared<ModelHandle>(std::make_shared<const Model>(std::move(model)), path);
          },
          py::arg("path"), py::arg("format") = "auto", py::arg("cable_set") = "", py::arg("opspace_set") = "",
          py::arg("effort_bound") = CasprOptions{}.defaultEffortBound, py::arg("cables") = py::none(), R"doc(
Load a model: a trispace YAML file, a CASPR model directory (or its *_bodies.xml), or a URDF
robot with its cable sidecar (docs/urdf.md).

format: "yaml", "caspr", "urdf" or "auto" (a directory is CASPR, a .urdf file URDF). The CASPR
options are those of the CLI's --cable-set, --opspace-set and --effort-bound: cable_set and
opspace_set choose a set by id ("" = the file's default); effort_bound bounds every actuated
joint (N or N m). cables: a URDF's sidecar, as `convert urdf --cables` takes it; by default the
one beside it that export-urdf writes (robot.urdf -> robot.cables.yaml). Reading URDF needs a
trispace built with liburdfdom (urdf_reader_available()); without it, a ModelError says so.
Raises FileNotFoundError for a missing path (or sidecar) and ModelError (a ValueError) naming
the file, line and key (URDF: line and element) for anything wrong inside it.
)doc")
      .def_property_readonly("name", [](const ModelHandle& h) { return h.model->name; })
      .def_property_readonly(
          "path", [](const ModelHandle& h) { return h.path; }, "The file it was loaded from")
      .def_property_readonly(
          "n", [](const ModelHandle& h) { return h.model->n; }, "Joints (degrees of freedom)")
      .def_property_readonly(
          "m", [](const ModelHandle& h) { return h.model->m; }, "Cables")
      .def_property_readonly(
          "p", [](const ModelHandle& h) { return h.model->p; }, "Active joint efforts")
      .def_property_readonly(
          "r", [](const ModelHandle& h) { return h.model->r; }, "Operational rows")
      .def_property_readonly(
          "link_names",
          [](const ModelHandle& h) {
            std::vector<std::string> names;
            for (const auto& link : h.model->links) names.push_back(link.name);
            return names;
          },
          "Link names, in order (link number k + 1 at index k)")
      .def_property_readonly(
          "joint_types",
          [](const ModelHandle& h) {
            std::vector<std::string> types;
            for (const auto& link : h.model->links) types.push_back(jointTypeName(link.joint.type));
            return types;
          },
          "The joint type of each link (R_X, ..., SPATIAL_EULER_XYZ)")
      .def_property_readonly(
          "cable_names",
          [](const ModelHandle& h) {
            std::vector<std::string> names;
            for (const auto& cable : h.model->cables) names.push_back(cable.name);
            return names;
          },
          "Cable names, in the order of l and f")
      .def_property_readonly(
          "attachments",
          [](const ModelHandle& h) {
            py::list out;
            for (const auto& cable : h.model->cables) {
              MatX points(static_cast<Eigen::Index>(cable.attachments.size()), 3);
              for (size_t j = 0; j < cable.attachments.size(); ++j)
                points.row(static_cast<Eigen::Index>(j)) = cable.attachments[j].location.transpose();
              out.append(points);
            }
            return out;
          },
          "Per cable (in the order of cable_names), its attachment points as rows (m, each in the frame of "
          "the link it is on; the first on the base), as a calibration moves them")
      .def_property_readonly(
          "actuator_names", [](const ModelHandle& h) { return actuatorNames(*h.model); },
          "Names of the entries of a = [f; tau]: f_<cable>, then tau<dof> (1-based dof)")
      .def_property_readonly(
          "operational_names", [](const ModelHandle& h) { return operationalLabels(*h.model); },
          "Labels of the operational rows of x: x, y, z, a, b, g (space.x with several spaces)")
      .def_property_readonly(
          "active_dofs", [](const ModelHandle& h) { return h.model->activeDofs; },
          "The dof index (0-based) of each active effort tau")
      .def_property_readonly("q_initial", [](const ModelHandle& h) { return h.model->qInitial; })
      .def_property_readonly("q_min", [](const ModelHandle& h) { return h.model->qMin; })
      .def_property_readonly("q_max", [](const ModelHandle& h) { return h.model->qMax; })
      .def_property_readonly(
          "a_min", [](const ModelHandle& h) { return h.model->aMin; }, "Lower actuation bounds")
      .def_property_readonly(
          "a_max", [](const ModelHandle& h) { return h.model->aMax; }, "Upper actuation bounds")
      .def_property_readonly("gravity", [](const ModelHandle& h) { return Vec3(h.model->gravity); })
      .def(
          "evaluate",
          [](const ModelHandle& h, py::object q, py::object qdot) {
            setState(h, q, qdot);
            const Data& d = *h.data;
            py::dict out;
            out["q"] = d.q;
            out["qdot"] = d.qdot;
            out["l"] = d.l;
            out["L"] = d.L;
            out["x"] = d.x;
            out["J"] = d.J;
            out["Jdot_qdot"] = d.Jdot_qdot;
            out["M"] = d.M;
            out["C"] = d.C;
            out["G"] = d.G;
            out["B"] = d.B;
            return out;
          },
          py::arg("q") = py::none(), py::arg("qdot") = py::none(), R"doc(
Every term of the model at (q, qdot), as a dict of numpy arrays (the numbers of
`trispace inspect --json`, whose "cable_lengths" is l here):
  l (m) cable lengths, eq (1);       L (m x n) = dl/dq, eq (2);
  x (r) operational pose, eq (5);    J (r x n) = dx/dq, eq (6);   Jdot_qdot (r), eq (7);
  M (n x n), C (n), G (n), B (n x (m + p)) = [-L^T A]: M qdd + C + G = B a, eqs (3), (11), (12).
q defaults to the model's q_initial, qdot to zero. Orientation rows of x are XYZ Euler angles.
)doc")
      .def(
          "forward_dynamics",
          [](const ModelHandle& h, py::object q, py::object qdot, py::object a) {
            const Model& model = *h.model;
            const VecX qv = toVector(q, "q", model.n), qdotv = toVector(qdot, "qdot", model.n);
            const VecX av = toVector(a, "a", model.m + model.p);
            updateDynamics(model, *h.data, qv, qdotv);
            VecX qdd(model.n);
            forwardDynamics(model, *h.data, av, qdd);
            return qdd;
          },
          py::arg("q"), py::arg("qdot"), py::arg("a"),
          "qdd = M^-1 (B a - C - G): the joint accelerations the actuation a = [f; tau] gives at (q, qdot).")
      .def(
          "inverse_dynamics",
          [](const ModelHandle& h, py::object q, py::object qdot, py::object qdd) {
            const Model& model = *h.model;
            const VecX qv = toVector(q, "q", model.n), qdotv = toVector(qdot, "qdot", model.n);
            const VecX qddv = toVector(qdd, "qdd", model.n);
            updateDynamics(model, *h.data, qv, qdotv);
            inverseDynamics(model, *h.data, qddv);
            return VecX(h.data->tau);
          },
          py::arg("q"), py::arg("qdot"), py::arg("qdd"),
          "tau = M qdd + C + G (recursive Newton-Euler): the generalized forces that give qdd at (q, qdot).")
      .def(
          "forward_kinematics",
          [](const ModelHandle& h, py::object lengths, py::object qGuess, py::object active, int maxIterations,
             double tolerance) {
            const Model& model = *h.model;
            const VecX l = toVector(lengths, "lengths", model.m);
            VecX q = toVectorOr(qGuess, "q_guess", model.n, model.qInitial);
            VecX activeValues(model.p);
            for (int j = 0; j < model.p; ++j) activeValues[j] = q[model.activeDofs[j]];
            activeValues = toVectorOr(active, "active", model.p, activeValues);
            if (maxIterations < 1) throw py::value_error("max_iterations: expected an integer >= 1");
            if (!(tolerance > 0.0)) throw py::value_error("tolerance: expected a positive number");
            ForwardKinematicsSettings settings;
            settings.maxIterations = maxIterations;
            settings.tolerance = tolerance;
            ForwardKinematicsSolver solver(model, settings);
            const FkResult result = solver.solve(l, activeValues, q);
            return py::make_tuple(q, result);
          },
          py::arg("lengths"), py::arg("q_guess") = py::none(), py::arg("active") = py::none(),
          py::arg("max_iterations") = ForwardKinematicsSettings{}.maxIterations,
          py::arg("tolerance") = ForwardKinematicsSettings{}.tolerance, R"doc(
Joint positions from cable lengths (what the robot's state estimate does): minimises
||s1(q) - lengths||^2 over the passive dofs by Levenberg-Marquardt, from q_guess (default
q_initial); the active dofs are held at `active` (p values; default: q_guess's).
Returns (q, ForwardKinematicsResult).
)doc")
      .def("__repr__", [](const ModelHandle& h) {
        const Model& model = *h.model;
        return "<trispace.Model '" + model.name + "': n=" + std::to_string(model.n) + ", m=" + std::to_string(model.m) +
               ", p=" + std::to_string(model.p) + ", r=" + std::to_string(model.r) + ">";
      });
}

}  // namespace trispace::python
