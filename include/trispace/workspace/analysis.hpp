#pragma once
// Evaluating a grid: a range of its points on several threads, and the statistics of a whole
// grid. Each point's result depends only on its configuration, so any split of the points over
// threads or processes gives the same results.

#include <array>
#include <memory>

#include "trispace/workspace/conditions.hpp"
#include "trispace/workspace/grid.hpp"

namespace trispace {

class GridEvaluator {
 public:
  GridEvaluator(const Model& model, const WorkspaceSettings& settings, int jobs);
  ~GridEvaluator();
  // Points [begin, end) of the grid into out[0 .. end - begin).
  void evaluate(const Grid& grid, std::uint64_t begin, std::uint64_t end, PointResult* out);
  int jobs() const { return static_cast<int>(workers_.size()); }

 private:
  const Model& model_;
  std::vector<std::unique_ptr<PointEvaluator>> workers_;
};

// The range of a metric over the points where it is finite.
struct MetricRange {
  double min = 0, max = 0;
  std::uint64_t finite = 0;
  void add(double v);
  void merge(const MetricRange& other);
};

// Counts and ranges over a grid, accumulated point by point; counts, minima and maxima do not
// depend on the order, so the stats of parts merge into exactly the stats of the whole. Plain
// data, so ranks exchange it as bytes.
struct WorkspaceStats {
  std::uint64_t points = 0;
  std::uint64_t staticFeasible = 0, wrenchClosure = 0, interferenceFree = 0, all = 0;
  MetricRange capacityMargin, tensionFactor, minDistance, manipulability, conditionNumber;
  void add(const PointResult& r, unsigned conditions);
  void merge(const WorkspaceStats& other);
};

}  // namespace trispace
