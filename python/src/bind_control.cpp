// trispace.Controller: the reactive tri-space controller, one step at a time from Python.
#include "common.hpp"
#include "trispace/io/experiment_io.hpp"

namespace trispace::python {

namespace {

bool isNumber(py::object v) {
  return py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v) ||
         (py::isinstance<py::array>(v) && py::reinterpret_borrow<py::array>(v).ndim() == 0);
}

// reference: (x_d, xdot_d, xddot_d), or x_d alone (at rest).
void copyReference(py::object value, Reference& ref) {
  const bool triple = (py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) && py::len(value) == 3 &&
                      !isNumber(py::reinterpret_borrow<py::sequence>(value)[0]);
  if (!triple) {
    copyVector(value, "reference", ref.x);
    ref.xd.setZero();
    ref.xdd.setZero();
    return;
  }
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
  copyVector(seq[0], "reference[0] (x_d)", ref.x);
  copyVector(seq[1], "reference[1] (xdot_d)", ref.xd);
  copyVector(seq[2], "reference[2] (xddot_d)", ref.xdd);
}

// The control section as YAML, one top-level key a line so a message's line names the key.
std::string settingsYaml(py::object settings, const py::kwargs& kwargs) {
  py::dict merged;
  if (!settings.is_none()) {
    if (!py::isinstance<py::dict>(settings))
      throw py::type_error(
          "settings: expected a dict of control settings (the keys of an experiment's control section)");
    for (auto item : py::reinterpret_borrow<py::dict>(settings)) merged[item.first] = item.second;
  }
  for (auto item : kwargs) merged[item.first] = item.second;
  std::string text;
  for (auto item : merged) {
    if (!py::isinstance<py::str>(item.first)) throw py::type_error("settings: keys must be strings");
    const std::string key = item.first.cast<std::string>();
    text += key + ": " + toYaml(item.second, key) + "\n";
  }
  return text;
}

}  // namespace

ControllerHandle::ControllerHandle(std::shared_ptr<ModelHandle> m, const ControllerSettings& settings, VecX theta0_,
                                   double frequency_)
    : model(std::move(m)),
      controller(*model->model, settings),
      theta0(std::move(theta0_)),
      frequency(frequency_),
      q(model->model->n),
      qdot(model->model->n),
      theta(theta0),
      reference(model->model->r),
      out(*model->model) {}

void bindController(py::module_& m) {
  py::class_<StepOutput>(m, "StepOutput", R"doc(
What one controller step returned: status (its name), qdd (n), a = [f; tau] (m + p, always within
bounds and finite), the tracking error e and its rate edot (r; orientation rows: the rotation vector
of R_d R^T), the pose x (r), and diagnostics: the cost terms gt, gf, ga, the manipulability K(q),
the smallest interference distance (NaN without the term), active bounds, hard rows, QP iterations
and the step's wall time in microseconds.
)doc")
      .def_property_readonly(
          "status", [](const StepOutput& o) { return std::string(stepStatusName(o.status)); },
          "ok, qp_infeasible, qp_max_iterations, qp_failed, invalid_input or numerical_failure (as in log.csv)")
      .def_property_readonly("ok", [](const StepOutput& o) { return o.status == StepStatus::Ok; })
      .def_readonly("qdd", &StepOutput::qdd)
      .def_readonly("a", &StepOutput::a)
      .def_readonly("e", &StepOutput::e)
      .def_readonly("edot", &StepOutput::edot)
      .def_readonly("x", &StepOutput::x)
      .def_readonly("gt", &StepOutput::gt)
      .def_readonly("gf", &StepOutput::gf)
      .def_readonly("ga", &StepOutput::ga)
      .def_readonly("manipulability", &StepOutput::manipulability)
      .def_readonly("min_distance", &StepOutput::minDistance)
      .def_readonly("active_bounds", &StepOutput::activeBounds)
      .def_readonly("hard_rows", &StepOutput::hardRows)
      .def_readonly("hard_row_mask", &StepOutput::hardRowMask)
      .def_readonly("qp_iterations", &StepOutput::qpIterations)
      .def_readonly("step_time_us", &StepOutput::stepTimeUs)
      .def("__repr__", [](const StepOutput& o) {
        return "<trispace.StepOutput " + std::string(stepStatusName(o.status)) +
               ", qp_iterations=" + std::to_string(o.qpIterations) + ">";
      });

  py::class_<ControllerHandle>(m, "Controller", R"doc(
The reactive tri-space controller (paper Sections IV-V): one QP per step over [qdd; a].

Controller(model, settings=None, **kwargs): settings is a dict with the keys of an experiment
file's control section (docs/experiment-format.md): frequency, kp, kd, alpha, beta, d, wq, wa,
pinv, manipulability, interference, joint_limits, qp; keyword arguments add to it (and win).
Bad settings raise ConfigError with the key's name. theta0 = [d; ln alpha; ln beta] follows from
alpha, beta and d, as in an experiment.
)doc")
      .def(py::init([](std::shared_ptr<ModelHandle> model, py::object settings, const py::kwargs& kwargs) {
             if (!model) throw py::type_error("model: expected a trispace.Model, got None");
             const ControlSection c =
                 parseControlSection(settingsYaml(settings, kwargs), "controller settings", *model->model);
             return std::make_unique<ControllerHandle>(model, c.settings, c.theta0, c.frequency);
           }),
           py::arg("model"), py::arg("settings") = py::none())
      .def(
          "step",
          [](ControllerHandle& c, py::object q, py::object qdot, py::object reference, py::object theta,
             py::object Ts) {
            copyVector(q, "q", c.q);
            copyVector(qdot, "qdot", c.qdot);
            copyReference(reference, c.reference);
            if (theta.is_none())
              c.theta = c.theta0;
            else
              copyVector(theta, "theta", c.theta);
            const double period = Ts.is_none() ? 1.0 / c.frequency : toDouble(Ts, "Ts");
            c.controller.step(c.q, c.qdot, c.reference, c.theta, period, c.out);
            return c.out;
          },
          py::arg("q"), py::arg("qdot"), py::arg("reference"), py::arg("theta") = py::none(),
          py::arg("Ts") = py::none(), R"doc(
One control step: the state (q, qdot), the reference at t_k as (x_d, xdot_d, xddot_d) (or x_d
alone, at rest; trajectory.evaluate(t) gives the tuple), theta (default theta0) and the period
Ts (default 1 / frequency). Returns a StepOutput. Like the C++ step it never raises for NaN or
infinite inputs: it returns the last feasible actuation with status invalid_input. Wrong shapes
and types raise ValueError and TypeError.
)doc")
      .def(
          "reset", [](ControllerHandle& c) { c.controller.reset(); }, "Forget the warm start (a new run).")
      .def_readonly("theta0", &ControllerHandle::theta0, "[d_1..d_n, ln alpha, ln beta] (eq 24) from the settings")
      .def_readonly("frequency", &ControllerHandle::frequency, "Control rate (Hz)")
      .def_property_readonly(
          "Ts", [](const ControllerHandle& c) { return 1.0 / c.frequency; }, "Control period (s)")
      .def_readonly("model", &ControllerHandle::model, "The Model it controls")
      .def_property_readonly(
          "pd_law", [](const ControllerHandle& c) { return c.controller.pdLaw(); }, "b of the last step (eq 18)")
      .def_property_readonly(
          "tracking_acceleration", [](const ControllerHandle& c) { return c.controller.trackingAcceleration(); },
          "qdd_T of the last step (eq 23)")
      .def_property_readonly(
          "avoiding_acceleration", [](const ControllerHandle& c) { return c.controller.avoidingAcceleration(); },
          "qdd_A of the last step (eq 36)");
}

}  // namespace trispace::python
