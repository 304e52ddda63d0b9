// Calibration from logged runs (docs/calibration.md): `calibrate` as `trispace calibrate` does
// it, and dynamic identification, the regressor and `identify` as `trispace identify` does it.
#include "common.hpp"
#include "trispace/calibration/calibration.hpp"
#include "trispace/calibration/identification.hpp"
#include "trispace/io/calibration_io.hpp"
#include "trispace/io/identification_io.hpp"
#include "trispace/io/model_io.hpp"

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
}

}  // namespace trispace::python
