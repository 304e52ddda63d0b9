#include "trispace/workspace/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

namespace trispace {

GridEvaluator::GridEvaluator(const Model& model, const WorkspaceSettings& settings, int jobs) : model_(model) {
  for (int j = 0; j < std::max(1, jobs); ++j) workers_.push_back(std::make_unique<PointEvaluator>(model, settings));
}

GridEvaluator::~GridEvaluator() = default;

void GridEvaluator::evaluate(const Grid& grid, std::uint64_t begin, std::uint64_t end, PointResult* out) {
  const std::uint64_t count = end - begin;
  const std::uint64_t threads = std::min<std::uint64_t>(workers_.size(), std::max<std::uint64_t>(1, count / 64));
  auto work = [&](std::uint64_t t) {
    VecX q(model_.n);
    const std::uint64_t from = count * t / threads, to = count * (t + 1) / threads;
    for (std::uint64_t i = from; i < to; ++i) {
      grid.point(begin + i, q);
      workers_[t]->evaluate(q, out[i]);
    }
  };
  if (threads <= 1) {
    work(0);
    return;
  }
  std::vector<std::thread> pool;
  for (std::uint64_t t = 0; t < threads; ++t) pool.emplace_back(work, t);
  for (auto& th : pool) th.join();
}

void MetricRange::add(double v) {
  if (!std::isfinite(v)) return;
  min = finite == 0 ? v : std::min(min, v);
  max = finite == 0 ? v : std::max(max, v);
  ++finite;
}

void MetricRange::merge(const MetricRange& o) {
  if (o.finite == 0) return;
  min = finite == 0 ? o.min : std::min(min, o.min);
  max = finite == 0 ? o.max : std::max(max, o.max);
  finite += o.finite;
}

void WorkspaceStats::merge(const WorkspaceStats& o) {
  points += o.points;
  staticFeasible += o.staticFeasible;
  wrenchClosure += o.wrenchClosure;
  interferenceFree += o.interferenceFree;
  all += o.all;
  capacityMargin.merge(o.capacityMargin);
  tensionFactor.merge(o.tensionFactor);
  minDistance.merge(o.minDistance);
  manipulability.merge(o.manipulability);
  conditionNumber.merge(o.conditionNumber);
}

void WorkspaceStats::add(const PointResult& r, unsigned conditions) {
  ++points;
  staticFeasible += r.staticFeasible;
  wrenchClosure += r.wrenchClosure;
  interferenceFree += r.interferenceFree;
  const bool ok = (!(conditions & kStatic) || r.staticFeasible) && (!(conditions & kWrenchClosure) || r.wrenchClosure) &&
                  (!(conditions & kInterference) || r.interferenceFree);
  all += ok;
  capacityMargin.add(r.capacityMargin);
  tensionFactor.add(r.tensionFactor);
  minDistance.add(r.minDistance);
  manipulability.add(r.manipulability);
  conditionNumber.add(r.conditionNumber);
}

}  // namespace trispace
