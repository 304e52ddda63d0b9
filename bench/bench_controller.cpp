// One full control step (model update, avoidance, QP) per shipped robot, over the states of a
// whole trajectory run (so warm starts see realistic step-to-step changes). Goal (issue 4):
// median <= 20 us for BMArm and <= 60 us for SpiderArm, 99th percentile within 3x the median;
// median <= 150 us for the 8S neck (issue 14).
// Reported: the mean from Google Benchmark, and p50/p99 of the per-step times as counters.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "trispace/io/experiment_io.hpp"

namespace {

using namespace trispace;

struct Recorded {
  Experiment experiment;
  std::vector<VecX> q, qdot;
  std::vector<Reference> ref;
};

Recorded record(const std::string& name) {
  Recorded r{loadExperiment(std::string(TRISPACE_SOURCE_DIR) + "/experiments/" + name + ".yaml"), {}, {}, {}};
  Simulation sim = r.experiment.makeSimulation();
  const RunResult run = sim.run(r.experiment.theta0, r.experiment.seed, true);
  const Model& model = *r.experiment.model;
  for (int k = 0; k < run.log.rows; ++k) {
    r.q.push_back(run.log.qEst.row(k).transpose());
    r.qdot.push_back(run.log.qdot.row(k).transpose());
    Reference ref(model.r);
    r.experiment.trajectory->evaluate(run.log.t[k], ref.x, ref.xd, ref.xdd);
    r.ref.push_back(ref);
  }
  return r;
}

void controlStep(benchmark::State& state, const char* name) {
  const Recorded r = record(name);
  const Model& model = *r.experiment.model;
  ReactiveController controller(model, r.experiment.controller);
  StepOutput out(model);
  const double Ts = 1.0 / r.experiment.run.frequency;
  const size_t steps = r.q.size();
  std::vector<double> times;
  times.reserve(1 << 20);
  size_t k = 0;
  for (auto _ : state) {
    if (k == steps) {
      k = 0;
      controller.reset();
    }
    const auto t0 = std::chrono::steady_clock::now();
    controller.step(r.q[k], r.qdot[k], r.ref[k], r.experiment.theta0, Ts, out);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out.a.data());
    if (times.size() < times.capacity()) times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    ++k;
  }
  std::sort(times.begin(), times.end());
  if (!times.empty()) {
    state.counters["p50_us"] = times[times.size() / 2];
    state.counters["p99_us"] = times[static_cast<size_t>(0.99 * static_cast<double>(times.size() - 1))];
    state.counters["max_us"] = times.back();
  }
  state.counters["steps"] = static_cast<double>(steps);
}

BENCHMARK_CAPTURE(controlStep, BMArm_star_row3, "bmarm_star_row3")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(controlStep, SpiderArm_rose, "spiderarm_rose")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(controlStep, FASTKIT_star, "fastkit_star")->Unit(benchmark::kMicrosecond);
// The 8S neck (n = 24, m = 76) at 1 kHz; goal (issue 14): median <= 150 us.
BENCHMARK_CAPTURE(controlStep, Neck_head, "neck_head")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
