#include "cli_util.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>
#include <vector>

namespace trispace::cli {

void addOutputDirectoryOption(CLI::App* cmd, std::string& output, const std::string& defaultDirectory) {
  cmd->add_option("-o,--output", output, "Output directory (default: " + defaultDirectory + ")");
}

void addOverridesOption(CLI::App* cmd, std::vector<std::string>& overrides, const std::string& what) {
  cmd->add_option("--set", overrides, "Override " + what + ": key.path=value (repeatable)");
}

void addModelFitOptions(CLI::App* cmd, ModelFitOptions& options, const std::string& logsHelp) {
  cmd->add_option("logs", options.logs, logsHelp)->required();
  cmd->add_option("--model", options.model, "The model the logs were run with (YAML or CASPR directory)")->required();
  addModelOptions(cmd, options.modelOptions);
  cmd->add_option("-o,--output", options.output, "The corrected model (YAML)")->required();
  cmd->add_option("--report", options.report, "The JSON report (default: the output with .json)");
}

void writeModelFit(const ModelFitOptions& options, const Model& corrected, const nlohmann::json& report) {
  saveModelYaml(corrected, options.output);
  std::string path = options.report;
  if (path.empty()) {
    const auto dot = options.output.rfind('.');
    path = (dot == std::string::npos ? options.output : options.output.substr(0, dot)) + ".json";
  }
  std::ofstream out(path);
  if (!out) throw ConfigError(SourceLocation{path, 0, 0, ""}, "cannot write file");
  out << std::setprecision(12) << report.dump(2) << "\n";
  std::cout << "wrote " << options.output << " and " << path << "\n";
}

void addQuietFlag(CLI::App* cmd, bool& quiet, const std::string& what) { cmd->add_flag("-q,--quiet", quiet, what); }

void addJobsOption(CLI::App* cmd, int& jobs, const std::string& what) {
  cmd->add_option("-j,--jobs", jobs, what + " (default: the number of cores)");
}

int jobsOrDefault(int jobs) {
  return jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void addModelOptions(CLI::App* cmd, ModelOptions& options) {
  cmd->add_option("--model-format", options.format, "yaml, caspr or auto (a directory is CASPR)");
  cmd->add_option("--cable-set", options.caspr.cableSet, "CASPR models: the cable set (default: the file's default)");
  cmd->add_option("--opspace-set", options.caspr.opSet,
                  "CASPR models: the operational set (default: the file's default)");
  cmd->add_option("--effort-bound", options.caspr.defaultEffortBound,
                  "CASPR models: effort bound of every actuated joint (N or N m)");
}

Model loadModelWith(const std::string& path, const ModelOptions& options) {
  return loadModel(path, options.format, options.caspr);
}

Eigen::VectorXd parseVectorOption(const std::string& text, const std::string& option, int expectedSize) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size() || !std::isfinite(v))
      throw ConfigError(option + ": '" + item + "' is not a finite number (expected comma-separated numbers)");
    values.push_back(v);
  }
  if (static_cast<int>(values.size()) != expectedSize)
    throw ConfigError(option + ": expected " + std::to_string(expectedSize) + " comma-separated numbers, got " +
                      std::to_string(values.size()));
  return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace trispace::cli
