// trispace simulate EXPERIMENT [-o DIR] [--set key.path=value ...] [--record-problems FILE
// [--record-steps FIRST COUNT]]: one run of an experiment.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "cli_util.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "trispace/io/experiment_io.hpp"
#include "trispace/io/log_writer.hpp"
#include "trispace/io/run_io.hpp"
#include "trispace/sim/problem_recording.hpp"

namespace trispace::cli {

namespace {

struct SimulateOptions {
  std::string experiment;
  std::string output;
  std::vector<std::string> overrides;
  std::string recordProblems;
  std::vector<int> recordSteps{0, -1};
  bool quiet = false;
};

}  // namespace

void printRunSummary(const Experiment& ex, const RunResult& result, std::ostream& out) {
  const RunMetrics& m = result.metrics;
  const auto labels = operationalLabels(*ex.model);
  out << std::setprecision(4);
  out << ex.name << ": " << (result.success ? "success" : "FAILURE") << " after " << m.steps << " steps";
  if (!result.success) out << " at t = " << result.failureTime << " s: " << result.failureReason;
  out << "\n  RMSE";
  for (size_t i = 0; i < labels.size(); ++i) out << "  " << labels[i] << " " << m.rmse[static_cast<Eigen::Index>(i)];
  out << "\n  average cable force norm " << m.avgCableForceNorm << " N";
  if (ex.model->p > 0) out << ", average direct actuation norm " << m.avgDirectNorm;
  out << "\n  min K(q) " << m.minManipulability;
  if (std::isfinite(m.minDistance)) out << ", min interference distance " << m.minDistance << " m";
  out << "\n  controller step: median " << m.stepP50Us << " us, 99th percentile " << m.stepP99Us << " us, max "
      << m.stepMaxUs << " us; QP failures " << m.qpFailures;
  if (m.qpFailures > 0) {  // which statuses they were
    const char* sep = " (";
    for (int k = 1; k < kStepStatusCount; ++k)
      if (const int c = m.statusCounts[static_cast<size_t>(k)]; c > 0) {
        out << sep << stepStatusName(static_cast<StepStatus>(k)) << " " << c;
        sep = ", ";
      }
    out << ")";
  }
  out << "; wall time " << result.wallTimeS << " s\n";
}

void registerSimulate(CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "Run an experiment's trajectory on the simulated robot");
  cmd->add_option("experiment", opts->experiment, "Experiment file (YAML)")->required();
  addOutputDirectoryOption(cmd, opts->output, "results/<experiment name>");
  addOverridesOption(cmd, opts->overrides);
  addQuietFlag(cmd, opts->quiet);
  cmd->add_option("--record-problems", opts->recordProblems,
                  "Also write every state the controller saw and every QP it solved to FILE (docs/performance.md)");
  cmd->add_option("--record-steps", opts->recordSteps, "Record only COUNT steps from step FIRST (default: all)")
      ->expected(2);
  cmd->callback([opts] {
    const Experiment ex = loadExperiment(opts->experiment, opts->overrides);
    const std::string dir = opts->output.empty() ? "results/" + ex.name : opts->output;
    Simulation sim = ex.makeSimulation();
    createOutputDirectory(dir);
    // The log streams to disk as the run goes: memory stays flat however long the run.
    CsvLogWriter log(dir + "/log.csv", ex);
    std::ofstream problemFile;
    if (!opts->recordProblems.empty()) {
      problemFile.open(opts->recordProblems, std::ios::binary);
      if (!problemFile) throw ConfigError(SourceLocation{opts->recordProblems, 0, 0, ""}, "cannot be written");
    }
    ProblemRecorder problems(sim, ex.theta0, problemFile, ex.name, opts->recordSteps[0], opts->recordSteps[1]);
    RecorderTee both(log, problems);
    ProgressBar bar("simulate " + ex.name, !opts->quiet && sim.steps() >= 1000);
    const RunResult result = sim.run(ex.theta0, ex.seed, problemFile.is_open() ? static_cast<RunRecorder*>(&both) : &log,
                                     [&](int done, int total) { bar.update(done, total); });
    bar.finish();
    if (problemFile.is_open() && !problemFile)
      throw ConfigError(SourceLocation{opts->recordProblems, 0, 0, ""}, "writing the problem recording failed");
    writeJson(dir + "/summary.json", runSummary(ex, ex.theta0, result));
    writeRunModel(dir, *ex.model);
    printRunSummary(ex, result, std::cout);
    std::cout << "  wrote " << dir << "/log.csv, summary.json and model.yaml";
    if (problemFile.is_open())
      std::cout << ", and " << problems.stepsWritten() << " steps with " << problems.problemsWritten() << " QPs to "
                << opts->recordProblems;
    std::cout << "\n";
  });
}

}  // namespace trispace::cli
