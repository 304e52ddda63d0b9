#pragma once
// Small helpers shared by the subcommands.
#include <Eigen/Core>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "trispace/io/model_io.hpp"
#include "trispace/model/model.hpp"

namespace trispace::cli {

// How to read a model given on the command line (YAML file or CASPR directory).
struct ModelOptions {
  std::string format = "auto";
  CasprOptions caspr;
};
// --model-format, --cable-set, --opspace-set and --effort-bound on a subcommand.
void addModelOptions(CLI::App* cmd, ModelOptions& options);
Model loadModelWith(const std::string& path, const ModelOptions& options);

// The options the running subcommands (simulate, learn, study, run, workspace, virtual-robot)
// share, each spelt and explained once.
// -o/--output DIR; defaultDirectory is what the help says the command writes to without it.
void addOutputDirectoryOption(CLI::App* cmd, std::string& output, const std::string& defaultDirectory);
// --set key.path=value, repeatable; `what` is the field overridden ("a field of every experiment").
void addOverridesOption(CLI::App* cmd, std::vector<std::string>& overrides, const std::string& what = "a field");
// -q/--quiet; `what` is what it turns off ("No progress bars").
void addQuietFlag(CLI::App* cmd, bool& quiet, const std::string& what = "No progress bar");
// -j/--jobs N, 0 (the default) for one job per core (jobsOrDefault); `what` is what runs in
// parallel ("Threads per process").
void addJobsOption(CLI::App* cmd, int& jobs, const std::string& what = "Parallel evaluations");
int jobsOrDefault(int jobs);

// What the commands that fit a model to logged runs (calibrate, identify) take: the logs, the
// model they were run with, the corrected model's path and the report's.
struct ModelFitOptions {
  std::vector<std::string> logs;
  std::string model, output, report;
  ModelOptions modelOptions;
};
// The logs (positional; `logsHelp` says which columns they need), --model and its reading
// options, -o/--output and --report.
void addModelFitOptions(CLI::App* cmd, ModelFitOptions& options, const std::string& logsHelp);
// Writes the corrected model to options.output and `report` as JSON to options.report (default:
// the output with .json), and says so.
void writeModelFit(const ModelFitOptions& options, const Model& corrected, const nlohmann::json& report);

// "0.1,0.2,-0.3" -> vector; the option name goes into the error message.
Eigen::VectorXd parseVectorOption(const std::string& text, const std::string& option, int expectedSize);

}  // namespace trispace::cli
