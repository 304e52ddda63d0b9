// Learning speed (issue 6): one evaluation (a whole run without logs) per robot, and one theta
// update of the pattern search (its own bookkeeping, on a trivial objective). The full SpiderArm
// learning run (rose, 15 iterations, 436 evaluations) is timed by `trispace learn
// experiments/spiderarm_rose.yaml`, which reports its wall time in learn.json (wall_time_s).
#include <benchmark/benchmark.h>

#include "trispace/io/experiment_io.hpp"
#include "trispace/learning/learning.hpp"

namespace {

using namespace trispace;

void evaluation(benchmark::State& state, const char* path) {
  const Experiment ex = loadExperiment(std::string(TRISPACE_SOURCE_DIR) + "/experiments/" + path + ".yaml");
  Simulation sim = ex.makeSimulation();
  for (auto _ : state) {
    const RunResult r = sim.run(ex.theta0, ex.seed, false);
    benchmark::DoNotOptimize(r.metrics.PE);
  }
  state.counters["steps"] = sim.steps();
}

// The search's own work per iteration, measured by optimiseTheta itself (updateTimeUs).
void thetaUpdate(benchmark::State& state) {
  LearningSettings s;
  s.iterations = 15;
  s.rhoC = s.rhoD = 0.0;
  const int dim = 14;
  const VecX lower = VecX::Constant(dim, -5), upper = VecX::Constant(dim, 5);
  const BatchFunction bowl = [](const std::vector<VecX>& thetas, int iteration) {
    std::vector<Evaluation> out(thetas.size());
    for (size_t k = 0; k < thetas.size(); ++k) {
      out[k].theta = thetas[k];
      out[k].iteration = iteration;
      out[k].success = true;
      out[k].PE = 1.0 + (thetas[k].array() - 0.3).square().sum();
    }
    return out;
  };
  double us = 0.0;
  for (auto _ : state) us = optimiseTheta(s, VecX::Zero(dim), lower, upper, false, 1, bowl).updateTimeUs;
  state.counters["update_us"] = us;
}

BENCHMARK_CAPTURE(evaluation, BMArm_star_row3, "bmarm_star_row3")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluation, SpiderArm_rose, "spiderarm_rose")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluation, FASTKIT_star, "fastkit_star")->Unit(benchmark::kMillisecond);
BENCHMARK(thetaUpdate)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
