// The state estimator on what real runs feed it: estimate/<run>/<estimator> replays, in order,
// the sensor samples of one noisy run of each recorded experiment (bench/recorded_runs.hpp),
// through the adaptive Kalman filter (the default for noisy sensing) and, beside it in the same
// run, the finite difference (forward kinematics, then a backward difference). Each sample goes
// in with the run's commanded acceleration (the filter's process input) and the run's own
// interval. One iteration is one sample, timed alone (UseManualTime); counters p50/p99/max.
// With the control step (bench_controller) this is the loop's work per period: issue 28's
// "8S neck <= 60 us with the Kalman estimator" is the sum of the two.
//
// The samples are the cable lengths the estimator received in that run (StepRecord::lengths).
// The active joints' encoder readings are not in the record; where the robot has active joints
// their values are the run's estimate at that step, which is within the encoder noise of what
// was read and costs the estimator the same.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "recorded_runs.hpp"
#include "step_times.hpp"
#include "trispace/sim/estimation.hpp"
#include "trispace/sim/simulation.hpp"

namespace {

using namespace trispace;
using Clock = std::chrono::steady_clock;

struct Samples {
  Experiment experiment;
  std::vector<VecX> lengths, active, qdd;
  VecX q0, qdot0;
};

// Keeps what the estimator was given at every step that had a sample.
class SampleRecorder : public RunRecorder {
 public:
  SampleRecorder(const Model& model, Samples& out) : model_(model), out_(out) {}
  void record(const StepRecord& s) override {
    if (!s.lengths) return;
    out_.lengths.push_back(*s.lengths);
    VecX active(model_.p);
    for (int j = 0; j < model_.p; ++j) active[j] = (*s.qEst)[model_.activeDofs[j]];
    out_.active.push_back(active);
    out_.qdd.push_back(*s.qdd);
  }

 private:
  const Model& model_;
  Samples& out_;
};

std::unique_ptr<Samples> recordSamples(const bench::RecordedRun& run) {
  auto s = std::make_unique<Samples>();
  s->experiment = bench::loadRecordedExperiment(run);
  const Experiment& ex = s->experiment;
  std::fprintf(stderr, "%s: recording the sensor samples of experiments/%s.yaml (seed %llu)\n", run.name,
               run.experiment, static_cast<unsigned long long>(ex.seed));
  Simulation sim = ex.makeSimulation();
  SampleRecorder recorder(*ex.model, *s);
  sim.run(ex.theta0, ex.seed, &recorder);
  s->q0 = ex.run.q0;
  s->qdot0 = ex.run.qdot0.size() == ex.model->n ? ex.run.qdot0 : VecX::Zero(ex.model->n);
  return s;
}

void estimate(benchmark::State& state, const Samples* samples, EstimatorType type) {
  const Experiment& ex = samples->experiment;
  SensingSettings sensing = ex.sensing;
  sensing.estimator = type;
  StateEstimator estimator(*ex.model, sensing);
  const double Ts = 1.0 / ex.run.frequency;
  const size_t n = samples->lengths.size();
  std::vector<double> times;
  times.reserve(static_cast<size_t>(state.max_iterations));
  long failed = 0;
  size_t k = 0;
  for (auto _ : state) {
    if (k == 0) estimator.reset(samples->q0, samples->qdot0);
    const auto t0 = Clock::now();
    failed += !estimator.estimate(samples->lengths[k], samples->active[k], Ts);
    estimator.setCommandedAcceleration(samples->qdd[k]);
    const auto t1 = Clock::now();
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    times.push_back(1e6 * dt);
    benchmark::DoNotOptimize(estimator.q().data());
    k = k + 1 == n ? 0 : k + 1;
  }
  bench::setPercentileCounters(state, times);
  state.counters["samples"] = static_cast<double>(n);
  state.counters["failed"] = static_cast<double>(failed);
}

}  // namespace

int main(int argc, char** argv) try {
  std::vector<std::unique_ptr<Samples>> all;
  for (const bench::RecordedRun& run : bench::kRecordedRuns) {
    const std::string base = std::string("estimate/") + run.name;
    if (!bench::selected(argc, argv, {base + "/kalman", base + "/finite_difference"})) continue;
    all.push_back(recordSamples(run));
    const Samples* s = all.back().get();
    if (s->lengths.empty()) continue;  // perfect sensing: nothing to estimate
    // Three passes over the run: the first one's cold caches weigh a third.
    const auto iterations = static_cast<benchmark::IterationCount>(3 * s->lengths.size());
    for (const auto& [suffix, type] : {std::pair{"/kalman", EstimatorType::Kalman},
                                       std::pair{"/finite_difference", EstimatorType::FiniteDifference}})
      benchmark::RegisterBenchmark((base + suffix).c_str(), estimate, s, type)
          ->UseManualTime()
          ->Unit(benchmark::kMicrosecond)
          ->Iterations(iterations);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
