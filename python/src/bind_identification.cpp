// Calibration from logged runs (docs/calibration.md): `calibrate` as `trispace calibrate` does
// it, dynamic identification, the regressor and `identify` as `trispace identify` does it, the
// excitation design as `trispace excite` makes it, and the simulated robot's true model.
#include "common.hpp"
#include "trispace/calibration/calibration.hpp"
#include "trispace/calibration/identification.hpp"
#include "trispace/io/calibration_io.hpp"
#include "trispace/io/excitation_io.hpp"
#include "trispace/io/identification_io.hpp"
#include "trispace/io/model_io.hpp"
#include "trispace/robots/sim/physics.hpp"

namespace trispace::python {

void bindIdentification(py::module_& m) {
  m.def(
      "calibrate",
      [](const std::vector<std::string>& logs, const ModelHandle& h, const std::string& output, bool attachments,
         bool offsets, bool mocap, int maxSamples, double maxSigma, double minTension, double lengthStd,
         double mocapStd, double buildTolerance, std::optional<double> homingTolerance, int considerDraws) {
        CalibrationSettings settings;
        settings.attachments = attachments;
        settings.lengthOffsets = offsets;
        settings.useMocap = mocap;
        settings.maxSigma = maxSigma;
        settings.minTension = minTension;
        settings.lengthStd = lengthStd;
        settings.mocapStd = mocapStd;
        settings.attachmentTolerance = buildTolerance;
        settings.offsetTolerance = homingTolerance;
        settings.considerDraws = considerDraws;
        const CalibrationSamples samples = readCalibrationLogs(logs, *h.model, maxSamples);
        const CalibrationResult result = calibrate(*h.model, samples, settings);
        if (!output.empty()) saveModelYaml(result.model, output);
        py::dict out = fromJson(calibrationJson(*h.model, result));
        out["model"] = std::make_shared<ModelHandle>(std::make_shared<const Model>(result.model));
        return out;
      },
      py::arg("logs"), py::arg("model"), py::arg("output") = "", py::arg("attachments") = true,
      py::arg("offsets") = true, py::arg("mocap") = true, py::arg("max_samples") = 400, py::arg("max_sigma") = 5e-4,
      py::arg("min_tension") = 1.0, py::arg("length_std") = 0.0, py::arg("mocap_std") = 0.0,
      py::arg("build_tolerance") = 0.0, py::arg("homing_tolerance") = py::none(), py::arg("consider_draws") = 30,
      R"doc(Kinematic calibration from log.csv files (lm_<cable> columns, and mocap_ ones when
there are), as `trispace calibrate` does it, with its options under their Python names
(`mocap=False` is --no-mocap; the stds and tolerances in m, 0 for the CLI's defaults, and
homing_tolerance None for the build tolerance): returns
the report (the JSON of --report, as a dict) with the corrected Model under "model" (tension_delay: as --tension-delay, s); writes the
corrected model's YAML to `output` when given. Raises ConfigError naming the file and the problem.)doc");
  m.def(
      "inertial_parameters", [](const ModelHandle& h) { return inertialParameters(*h.model); }, py::arg("model"),
      R"doc(The ten standard inertial parameters of every link, link after link:
[m, m cx, m cy, m cz, Ixx, Iyy, Izz, Ixy, Ixz, Iyz], the inertia about the link origin in the
link frame (tensor entries).)doc");
  m.def(
      "inertial_regressor",
      [](const ModelHandle& h, py::handle q, py::handle qdot, py::handle qdd) {
        const Model& model = *h.model;
        const VecX vq = toVector(q, "q", model.n), vqd = toVector(qdot, "qdot", model.n),
                   vqdd = toVector(qdd, "qdd", model.n);
        MatX Y;
        inertialRegressor(model, *h.data, vq, vqd, vqdd, Y);
        return Y;
      },
      py::arg("model"), py::arg("q"), py::arg("qdot"), py::arg("qdd"),
      R"doc(Y (n x 10 links) with M qdd + C + G = Y @ inertial_parameters(model) at (q, qdot, qdd).)doc");
  m.def(
      "identify",
      [](const std::vector<std::string>& logs, const ModelHandle& h, const std::string& output, int window, int order,
         double maxSigma, int maxSamples, double tensionDelay) {
        IdentificationSettings settings;
        settings.tensionDelay = tensionDelay;
        settings.window = window;
        settings.order = order;
        settings.maxRelativeSigma = maxSigma;
        const IdentificationSamples samples = readIdentificationLogs(logs, *h.model, settings, maxSamples);
        const IdentificationResult result = identifyInertia(*h.model, samples, settings);
        if (!output.empty()) saveModelYaml(result.model, output);
        py::dict out = fromJson(identificationJson(*h.model, result));
        out["model"] = std::make_shared<ModelHandle>(std::make_shared<const Model>(result.model));
        return out;
      },
      py::arg("logs"), py::arg("model"), py::arg("output") = "", py::arg("window") = 11, py::arg("order") = 3,
      py::arg("max_sigma") = 0.05, py::arg("max_samples") = 0, py::arg("tension_delay") = 0.0,
      R"doc(Dynamic identification from log.csv files with measured tensions (tm_<cable>), as
`trispace identify` does it: returns the report (the JSON of --report, as a dict) with the
corrected Model under "model" (tension_delay: as --tension-delay, s); writes the corrected model's YAML to `output` when given.
Raises ConfigError naming the file and the problem (another robot's log, no load cells, too few
samples, no excitation).)doc");
  m.def(
      "excite",
      [](const std::shared_ptr<Experiment>& ex, const std::string& output, int harmonics, double period, int periods,
         int samples, double maxSpeed, double jointMargin, double tensionMargin, double minJacobianSigma,
         const std::string& method, int iterations, std::uint64_t seed) {
        if (!ex) throw py::type_error("experiment: expected a trispace.Experiment, got None");
        ExcitationSettings s;
        s.harmonics = harmonics;
        s.period = period;
        s.samples = samples;
        s.maxJointSpeed = maxSpeed;
        s.jointMargin = jointMargin;
        s.tensionMargin = tensionMargin;
        s.minJacobianSigma = minJacobianSigma;
        s.seed = seed;
        ExcitationDesign d;
        {
          py::gil_scoped_release release;
          d = designExcitationFor(*ex, s, method, iterations, periods);
        }
        const Model& model = *ex->model;
        if (output.empty()) requireFeasible(d);
        else writeExcitationDesign(ex->sourcePath, model, d, output);
        const ExcitationResult& r = d.result;
        py::dict check;
        check["condition"] = d.check.condition;
        check["joint_excess"] = d.check.jointExcess;
        check["speed_excess"] = d.check.speedExcess;
        check["infeasible_samples"] = d.check.infeasibleSamples;
        check["samples"] = d.check.samples;
        check["min_jacobian_sigma"] = d.check.minJacobianSigma;
        check["step"] = d.checkStep;
        py::dict out;
        out["rank"] = r.rank;
        out["initial_condition"] = r.initialCondition;
        out["condition"] = r.condition;
        out["cost"] = r.cost;
        out["evaluations"] = r.evaluations;
        out["iterations"] = r.search.iterationsRun;
        out["stop_reason"] = r.search.stopReason;
        out["period"] = r.coefficients.period;
        out["q0"] = r.coefficients.q0;
        out["a"] = r.coefficients.a;
        out["b"] = r.coefficients.b;
        out["check"] = check;
        out["summary"] = excitationSummary(model, d);
        out["seconds"] = d.seconds;
        return out;
      },
      py::arg("experiment"), py::arg("output") = "", py::arg("harmonics") = ExcitationSettings{}.harmonics,
      py::arg("period") = ExcitationSettings{}.period, py::arg("periods") = 1,
      py::arg("samples") = ExcitationSettings{}.samples, py::arg("max_speed") = ExcitationSettings{}.maxJointSpeed,
      py::arg("joint_margin") = ExcitationSettings{}.jointMargin,
      py::arg("tension_margin") = ExcitationSettings{}.tensionMargin,
      py::arg("min_jacobian_sigma") = ExcitationSettings{}.minJacobianSigma, py::arg("method") = "pattern_search",
      py::arg("iterations") = ExcitationSettings::defaultSearch().iterations,
      py::arg("seed") = ExcitationSettings{}.seed,
      R"doc(An excitation trajectory for `identify`, as `trispace excite EXPERIMENT` designs it
(docs/calibration.md, "Excitation trajectory"), with its options under their Python names
(max_speed is --max-speed, and so on): a joint Fourier series from the experiment's initial
state whose coefficients minimise the condition number of the inertial regressor within the
limits. Returns a dict: rank, initial_condition and condition (the design grid), cost,
evaluations, iterations, stop_reason, the series (period, q0, a and b: n x harmonics), check
(the limits and the condition on a 1 ms grid over `periods` periods), summary (the lines the CLI
prints) and seconds. Writes the experiment with the series as its trajectory to `output` when
given (the file the experiment was read from, as the CLI writes it). Raises ConfigError when
nothing within the limits was found, or on settings that cannot work. The GIL is released while
it searches.)doc");
  m.def(
      "robot_truth_model",
      [](const std::shared_ptr<Experiment>& ex) {
        if (!ex) throw py::type_error("experiment: expected a trispace.Experiment, got None");
        const Model& built = ex->robot.model ? *ex->robot.model : *ex->model;
        return std::make_shared<ModelHandle>(
            std::make_shared<const Model>(robotTruthModel(built, ex->plant, ex->robot.mismatch)));
      },
      py::arg("experiment"),
      R"doc(The true model of the experiment's simulated robot (`run --robot sim`): its robot.model
(default: the experiment's model) with robot.mismatch applied (the attachment offsets its seed
draws, the links' scales and centre-of-mass offsets): what a calibration is checked against.)doc");
}

}  // namespace trispace::python
