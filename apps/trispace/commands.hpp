#pragma once
// Each subcommand lives in its own file and registers itself on the top-level CLI11 app.
#include <CLI/CLI.hpp>
#include <ostream>

#include "trispace/experiment/experiment.hpp"

namespace trispace::cli {

void registerInspect(CLI::App& app);
void registerSimulate(CLI::App& app);
void registerRun(CLI::App& app);
void registerVirtualRobot(CLI::App& app);
void registerLearn(CLI::App& app);
void registerStudy(CLI::App& app);
void registerWorkspace(CLI::App& app);
void registerCalibrate(CLI::App& app);
void registerIdentify(CLI::App& app);
void registerExcite(CLI::App& app);

// Runs tools/plot.py on a directory (see plot.cpp); returns its exit code.
int runPlotScript(const std::string& directory, const std::string& output);

void registerExportMjcf(CLI::App& app);
void registerExportUrdf(CLI::App& app);
void registerConvert(CLI::App& app);
void registerPlot(CLI::App& app);
void registerView(CLI::App& app);

// The short run summary simulate and learn print.
void printRunSummary(const Experiment& experiment, const RunResult& result, std::ostream& out);

}  // namespace trispace::cli
