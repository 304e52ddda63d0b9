// trispace calibrate LOG... --model M.yaml -o corrected.yaml: kinematic calibration from logged
// runs (docs/calibration.md).
#include <fstream>
#include <iomanip>
#include <iostream>

#include "cli_util.hpp"
#include "commands.hpp"
#include "trispace/calibration/calibration.hpp"
#include "trispace/io/calibration_io.hpp"
#include "trispace/io/model_io.hpp"

namespace trispace::cli {

namespace {

struct CalibrateOptions : ModelFitOptions {
  std::string params = "attachments,offsets";
  bool noMocap = false;
  int maxSamples = 400;
  double maxSigma = 5e-4;
  double minTension = 1.0;
  double lengthStd = 0.0, mocapStd = 0.0;
  double buildTolerance = 0.0;
  std::optional<double> homingTolerance;
  int considerDraws = 30;
};

void printReport(const Model& model, const CalibrationResult& r) {
  std::cout << std::setprecision(4) << "calibrated " << model.name << " from " << r.samples << " samples ("
            << r.iterations << " iterations" << (r.converged ? "" : ", not converged") << "): "
            << r.identified.cols() << " of " << r.parameters.size() << " parameter directions identified, "
            << r.held.size() << " held at the prior; " << r.slackLengths << " slack length readings left out\n";
  std::cout << "residual sigma: lengths " << r.lengthSigma * 1e6 << " um";
  if (r.mocapRms.size() > 0) std::cout << ", mocap " << r.mocapSigma * 1e6 << " um";
  std::cout << "\n  parameter                        change (mm)   sigma (mm)\n";
  for (const auto& p : r.parameters)
    std::cout << "  " << std::left << std::setw(32) << p.name << std::right << std::setw(10)
              << (p.estimate - p.prior) * 1e3 << std::setw(12) << p.sigma * 1e3 << (p.identifiable ? "" : "   (partly held)")
              << "\n";
  if (!r.held.empty() && r.covariance.isApprox(r.noiseCovariance))
    std::cout << "  (sigmas are the noise's, with the " << r.held.size()
              << " held directions taken as exactly at the prior; give --build-tolerance to take their error in)\n";
  std::cout << "  length residual rms per cable (um), before -> after:";
  for (int i = 0; i < model.m; ++i) std::cout << " " << r.lengthRmsBefore[i] * 1e6 << "->" << r.lengthRms[i] * 1e6;
  std::cout << "\n";
}

}  // namespace

void registerCalibrate(CLI::App& app) {
  auto opts = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand("calibrate", "Kinematic calibration from logged runs: attachment points and cable "
                                              "length offsets by robust least squares (docs/calibration.md)");
  addModelFitOptions(cmd, *opts, "log.csv files of `simulate` or `run` (with lm_<cable> columns)");
  cmd->add_option("--params", opts->params, "What to estimate: attachments, offsets, or both comma-separated")
      ->capture_default_str();
  cmd->add_flag("--no-mocap", opts->noMocap, "Ignore the mocap columns (self-calibration from the cables alone)");
  cmd->add_option("--max-samples", opts->maxSamples, "Samples used, evenly spaced over the logs")->capture_default_str();
  cmd->add_option("--max-sigma", opts->maxSigma,
                  "m: a direction the data fix no better than this is held at the prior")->capture_default_str();
  cmd->add_option("--min-tension", opts->minTension,
                  "N: with tm_ columns, a cable below this is slack and its length unused")->capture_default_str();
  cmd->add_option("--length-std", opts->lengthStd,
                  "m: the encoders' noise (quantisation q: q / sqrt(12)); default: estimated from the residuals");
  cmd->add_option("--mocap-std", opts->mocapStd, "m: the motion capture's noise; default: estimated from the residuals");
  cmd->add_option("--build-tolerance", opts->buildTolerance,
                  "m: how far each attachment coordinate of the robot as built may be from the model (one standard "
                  "deviation); the held directions keep it, and the covariance takes it in (docs/calibration.md)");
  cmd->add_option("--homing-tolerance", opts->homingTolerance,
                  "m: the same for each cable's length offset (default: the build tolerance)");
  cmd->add_option("--consider-draws", opts->considerDraws,
                  "Refits from the solution that draw the tolerance through the held directions")
      ->capture_default_str();
  cmd->callback([opts] {
    const Model model = loadModelWith(opts->model, opts->modelOptions);
    CalibrationSettings settings;
    settings.attachments = opts->params.find("attachments") != std::string::npos;
    settings.lengthOffsets = opts->params.find("offsets") != std::string::npos;
    if (!settings.attachments && !settings.lengthOffsets)
      throw ConfigError("--params: expected attachments, offsets or both, got '" + opts->params + "'");
    settings.useMocap = !opts->noMocap;
    settings.maxSigma = opts->maxSigma;
    settings.minTension = opts->minTension;
    settings.lengthStd = opts->lengthStd;
    settings.mocapStd = opts->mocapStd;
    settings.attachmentTolerance = opts->buildTolerance;
    settings.offsetTolerance = opts->homingTolerance;
    settings.considerDraws = opts->considerDraws;
    const CalibrationSamples samples = readCalibrationLogs(opts->logs, model, opts->maxSamples);
    const CalibrationResult result = calibrate(model, samples, settings);
    printReport(model, result);
    writeModelFit(*opts, result.model, calibrationJson(model, result));
  });
}

}  // namespace trispace::cli
