#pragma once
// What a run writes: log.csv (one row per control step), summary.json (the paper's Table II
// columns and the run's outcome) and model.yaml (the robot, for the 3D replay).
// Formats: docs/experiment-format.md.

#include <string>
#include <vector>

#include "trispace/io/json.hpp"
#include "trispace/experiment/experiment.hpp"

namespace trispace {

// Labels of the operational rows: x, y, z, a, b, g (prefixed "space." when a model has several).
std::vector<std::string> operationalLabels(const Model& model);

// summary.json of one run.
nlohmann::json runSummary(const Experiment& experiment, const VecX& theta, const RunResult& result);

void writeLogCsv(const std::string& path, const Experiment& experiment, const RunResult& result);
void writeJson(const std::string& path, const nlohmann::json& value);
// Creates an output directory and its parents; a ConfigError naming it when it cannot.
void createOutputDirectory(const std::string& directory);

// DIR/model.yaml: the run's model, so a run directory alone holds the geometry its replay needs
// (`trispace view`, docs/viewer.md).
void writeRunModel(const std::string& directory, const Model& model);

// Writes DIR/log.csv, DIR/summary.json and DIR/model.yaml (creating DIR).
void writeRunOutputs(const std::string& directory, const Experiment& experiment, const VecX& theta,
                     const RunResult& result);

}  // namespace trispace
