#pragma once
// What `trispace workspace` writes: DIR/workspace.csv (one row per grid point, in index order)
// and DIR/summary.json (format: docs/workspace.md).

#include <string>

#include "trispace/io/json.hpp"
#include "trispace/workspace/analysis.hpp"

namespace trispace {

// The conditions of a comma-separated list ("static,wrench_closure,interference,dexterity", or
// "all"). Throws ConfigError on an unknown name.
unsigned parseConditions(const std::string& list);

// Header line of workspace.csv (with its newline).
std::string workspaceCsvHeader(const Model& model, unsigned conditions);
// Appends one row: index, q, operational position, then each evaluated condition and metric.
// Numbers in their shortest exact form, so equal results give equal bytes.
void appendWorkspaceCsvRow(std::string& out, std::uint64_t index, const VecX& q, const PointResult& r,
                           unsigned conditions);

struct WorkspaceRunInfo {
  std::string source;  // the model or experiment file
  std::string gridSpec;
  double wallTimeS = 0;
  int ranks = 1, jobsPerRank = 1;
};

nlohmann::json workspaceSummary(const Model& model, const Grid& grid, const WorkspaceSettings& settings,
                                const WorkspaceStats& stats, const WorkspaceRunInfo& info);

}  // namespace trispace
