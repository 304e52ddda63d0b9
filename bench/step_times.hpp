#pragma once
// Per-iteration times of the replay benchmarks (bench_controller, bench_estimator): each
// iteration times itself, and the run reports the median, the 99th percentile and the maximum.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

namespace trispace::bench {

// Sorts `times` (us) and sets the counters p50_us, p99_us and max_us.
inline void setPercentileCounters(benchmark::State& state, std::vector<double>& times) {
  std::sort(times.begin(), times.end());
  if (times.empty()) return;
  state.counters["p50_us"] = times[times.size() / 2];
  state.counters["p99_us"] = times[static_cast<size_t>(0.99 * static_cast<double>(times.size() - 1))];
  state.counters["max_us"] = times.back();
}

}  // namespace trispace::bench
