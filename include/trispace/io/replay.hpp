#pragma once
// The 3D replay of runs (`trispace view`, docs/viewer.md): the world positions of every joint,
// link end and cable attachment at each logged step, computed with the library's kinematics from
// a run directory's model.yaml and the true q of its log.csv, plus the time series the page
// plots, as the JSON object the viewer page reads.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "trispace/model/model.hpp"

namespace trispace {

// log.csv as numbers by column (NaN where a cell is not a number), with the status column as text.
struct RunLogTable {
  std::vector<std::string> names;
  MatX values;  // rows x names.size(); the status column is NaN here
  std::vector<std::string> status;
  int rows() const { return static_cast<int>(values.rows()); }
  // Index of a column, -1 when absent.
  int column(const std::string& name) const;
};

// Reads a log.csv; throws ConfigError naming the file (and line) when it cannot be used.
RunLogTable readRunLog(const std::string& path);

struct ReplayOptions {
  int maxFrames = 3000;    // longer logs are sampled evenly down to this many frames (first and last kept)
  std::string modelPath;   // the model to draw; empty: DIR/model.yaml of each run
};

// The replay of one run: the frames of `log` drawn with `model`; summary is the run's
// summary.json (null when absent); source names the run in messages. Throws ConfigError when the
// log has fewer than two rows (a run that stopped at its first step has no motion to show) or
// does not fit the model.
nlohmann::json replayRun(const Model& model, const RunLogTable& log, const nlohmann::json& summary,
                         const ReplayOptions& options, const std::string& source);

// The replay of a run directory (log.csv, summary.json, model.yaml) or a learn directory
// (learn.json, before/, after/): {"kind": "run" | "learn", "title", "runs": [...]}. Throws
// ConfigError with a message that says what is missing.
nlohmann::json replayDirectory(const std::string& directory, const ReplayOptions& options);

}  // namespace trispace
