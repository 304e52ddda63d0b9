// trispace identify LOG... --model M.yaml -o corrected.yaml: dynamic identification of the
// links' inertial parameters from logged runs with measured tensions (docs/calibration.md).
#include <fstream>
#include <iomanip>
#include <iostream>

#include "cli_util.hpp"
#include "commands.hpp"
#include "trispace/calibration/identification.hpp"
#include "trispace/io/identification_io.hpp"
#include "trispace/io/model_io.hpp"

namespace trispace::cli {

namespace {

struct IdentifyOptions : ModelFitOptions {
  int maxSamples = 0;
  int window = 11, order = 3;
  double maxRelativeSigma = 0.05;
  double tensionDelay = 0.0;
};

void printReport(const Model& model, const IdentificationResult& r) {
  std::cout << std::setprecision(4) << "identified " << model.name << " from " << r.samples << " samples ("
            << r.iterations << " iterations" << (r.converged ? "" : ", not converged") << "): " << r.base.size()
            << " of " << r.parameters.size() << " parameter combinations identified, " << r.held.size()
            << " held at the prior; variance factor " << r.varianceFactor << "\n"
            << "  regressor condition number " << r.condition << " over the " << r.structuralRank
            << " structurally identifiable combinations (trispace excite designs runs that lower it)\n";
  std::cout << "  parameter              prior       estimate    sigma\n";
  for (const auto& p : r.parameters)
    std::cout << "  " << std::left << std::setw(20) << p.name << std::right << std::setw(12) << p.prior << std::setw(12)
              << p.estimate << std::setw(12) << p.sigma << (p.identifiable ? "" : "   (partly held)") << "\n";
  std::cout << "  identified combinations (scaled): prior -> estimate +- sigma\n";
  for (const auto& b : r.base)
    std::cout << "    " << b.prior << " -> " << b.estimate << " +- " << b.sigma << "  (singular value " << b.singularValue
              << ")\n";
  std::cout << "  residual rms per joint (N m), before -> after:";
  for (int i = 0; i < model.n; ++i) std::cout << " " << r.rmsBefore[i] << "->" << r.rmsAfter[i];
  std::cout << "\n";
}

}  // namespace

void registerIdentify(CLI::App& app) {
  auto opts = std::make_shared<IdentifyOptions>();
  auto* cmd = app.add_subcommand("identify", "Dynamic identification from logged runs with load cells: the links' "
                                             "masses, centres of mass and inertias (docs/calibration.md)");
  addModelFitOptions(cmd, *opts, "log.csv files of `simulate` or `run` (with tm_<cable> columns)");
  cmd->add_option("--max-samples", opts->maxSamples, "Samples used, evenly spaced over the logs (0: all)")
      ->capture_default_str();
  cmd->add_option("--window", opts->window, "Samples of the Savitzky-Golay differentiation window (odd)")
      ->capture_default_str();
  cmd->add_option("--order", opts->order, "Its polynomial order")->capture_default_str();
  cmd->add_option("--max-sigma", opts->maxRelativeSigma,
                  "A combination the data fix no better than this (relative to the parameter's scale) is held")
      ->capture_default_str();
  cmd->add_option("--tension-delay", opts->tensionDelay,
                  "s: the logged tensions are centred this long after the state (load cells that average: "
                  "robot.sensors.load_cells.average)")
      ->capture_default_str();
  cmd->callback([opts] {
    const Model model = loadModelWith(opts->model, opts->modelOptions);
    IdentificationSettings settings;
    settings.window = opts->window;
    settings.order = opts->order;
    settings.maxRelativeSigma = opts->maxRelativeSigma;
    settings.tensionDelay = opts->tensionDelay;
    const IdentificationSamples samples = readIdentificationLogs(opts->logs, model, settings, opts->maxSamples);
    const IdentificationResult result = identifyInertia(model, samples, settings);
    printReport(model, result);
    writeModelFit(*opts, result.model, identificationJson(model, result));
  });
}

}  // namespace trispace::cli
