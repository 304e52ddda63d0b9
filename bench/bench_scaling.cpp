// How the cost grows with the robot (issue 15): the generated chains of experiments/scaling/
// (n = 4 ... 48, m = 3.5 n - 2; tools/generate_chain.py) and the 8S neck (n = 24, m = 76) for
// reference. Each experiment is simulated once (untimed: noisy lengths, the estimator, the
// length-mode plant), and what the controller saw is replayed:
//   scaling/modelUpdate/<run>   updateModel at the run's estimated states (q, qdot)
//   scaling/qpWarm/<run>        the QPs the controller built over a window of the run, solved in
//   scaling/qpCold/<run>        order by a fresh solver, warm-started or cold
//   scaling/controlStep/<run>   the whole control step at the run's estimated q and estimated
//                               (filtered finite-difference) qdot, with its reference
//   scaling/controlStepWithK/<run>  the same with the manipulability diagnostic K(q) on (an
//                               eigen-decomposition of L^T L; the experiments switch it off)
// p50 / p99 of the per-call times are counters. scripts/plot_scaling.py draws the times against
// n from --benchmark_out JSON; docs/performance-scaling.md has the numbers and the exponents.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>

#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/experiment_io.hpp"

namespace {

using namespace trispace;

// The estimated states the controller was given, step by step.
struct StateRecorder : RunRecorder {
  std::vector<VecX> q, qdot;
  std::vector<double> t;
  void record(const StepRecord& step) override {
    q.push_back(*step.qEst);
    qdot.push_back(*step.qdotEst);
    t.push_back(step.t);
  }
};

struct Run {
  Experiment experiment;
  StateRecorder states;
  std::vector<Reference> ref;
  std::vector<qp::Problem> qps;  // the controller's QPs over kWindow consecutive steps
  bool success = false;
};

// QPs kept from the middle of the run (a window, not all: n = 48 has 214 x 214 Hessians).
constexpr int kWindow = 100;

const Run& recorded(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Run>> cache;
  auto& slot = cache[name];
  if (slot) return *slot;
  slot = std::make_unique<Run>();
  Run& r = *slot;
  r.experiment = loadExperiment(std::string(TRISPACE_SOURCE_DIR) + "/experiments/" + name + ".yaml");
  Simulation sim = r.experiment.makeSimulation();
  r.success = sim.run(r.experiment.theta0, r.experiment.seed, &r.states).success;
  const Model& model = *r.experiment.model;
  for (double t : r.states.t) {
    Reference ref(model.r);
    r.experiment.trajectory->evaluate(t, ref.x, ref.xd, ref.xdd);
    r.ref.push_back(ref);
  }
  // The controller's own QPs: step a controller through the run and copy each step's problem.
  ReactiveController controller(model, r.experiment.controller);
  StepOutput out(model);
  const double Ts = 1.0 / r.experiment.run.frequency;
  const size_t steps = r.states.q.size();
  const size_t first = steps > 2 * kWindow ? steps / 2 : 0;
  for (size_t k = 0; k < std::min(steps, first + kWindow); ++k) {
    const StepStatus status = controller.step(r.states.q[k], r.states.qdot[k], r.ref[k], r.experiment.theta0, Ts, out);
    if (k >= first && status == StepStatus::Ok) r.qps.push_back(controller.qpProblem());
  }
  return r;
}

void percentiles(benchmark::State& state, std::vector<double>& times) {
  std::sort(times.begin(), times.end());
  if (times.empty()) return;
  state.counters["p50_us"] = times[times.size() / 2];
  state.counters["p99_us"] = times[static_cast<size_t>(0.99 * static_cast<double>(times.size() - 1))];
}

void sizes(benchmark::State& state, const Run& r) {
  const Model& model = *r.experiment.model;
  state.counters["n"] = model.n;
  state.counters["m"] = model.m;
  state.counters["steps"] = static_cast<double>(r.states.q.size());
  if (!r.success) state.SetLabel("the recorded run failed");
}

using Clock = std::chrono::steady_clock;
double microseconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

void modelUpdate(benchmark::State& state, const std::string& name) {
  const Run& r = recorded(name);
  const Model& model = *r.experiment.model;
  Data data(model);
  const size_t steps = r.states.q.size();
  size_t k = 0;
  for (auto _ : state) {
    updateModel(model, data, r.states.q[k], r.states.qdot[k]);
    benchmark::DoNotOptimize(data.B.data());
    k = (k + 1) % steps;
  }
  sizes(state, r);
}

void qpSolve(benchmark::State& state, const std::string& name, bool warm) {
  const Run& r = recorded(name);
  if (r.qps.empty()) {
    state.SkipWithError("no QP recorded");
    return;
  }
  const qp::Problem& p0 = r.qps.front();
  qp::Solver solver(static_cast<int>(p0.H.rows()), static_cast<int>(p0.Aeq.rows()), static_cast<int>(p0.Ain.rows()),
                    r.experiment.controller.qp);
  qp::Result result = solver.makeResult();
  std::vector<double> times;
  times.reserve(1 << 20);
  long long iterations = 0, solves = 0, failures = 0;
  size_t k = 0;
  for (auto _ : state) {
    if (k == 0) solver.resetWarmStart();  // the window starts over: its first solve is cold
    const auto t0 = Clock::now();
    const qp::Status status = solver.solve(r.qps[k], result, warm);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(result.z.data());
    if (times.size() < times.capacity()) times.push_back(microseconds(t0, t1));
    iterations += result.iterations;
    failures += status != qp::Status::Optimal;
    ++solves;
    k = (k + 1) % r.qps.size();
  }
  percentiles(state, times);
  sizes(state, r);
  state.counters["nv"] = static_cast<double>(p0.H.rows());
  state.counters["changes_per_solve"] = static_cast<double>(iterations) / static_cast<double>(std::max(1LL, solves));
  state.counters["failures"] = static_cast<double>(failures);
}

void controlStep(benchmark::State& state, const std::string& name, bool withK) {
  const Run& r = recorded(name);
  const Model& model = *r.experiment.model;
  ControllerSettings settings = r.experiment.controller;
  if (withK) settings.monitorManipulability = true;
  ReactiveController controller(model, settings);
  StepOutput out(model);
  const double Ts = 1.0 / r.experiment.run.frequency;
  const size_t steps = r.states.q.size();
  std::vector<double> times;
  times.reserve(1 << 20);
  size_t k = 0;
  for (auto _ : state) {
    if (k == 0) controller.reset();
    const auto t0 = Clock::now();
    controller.step(r.states.q[k], r.states.qdot[k], r.ref[k], r.experiment.theta0, Ts, out);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(out.a.data());
    if (times.size() < times.capacity()) times.push_back(microseconds(t0, t1));
    k = (k + 1) % steps;
  }
  percentiles(state, times);
  sizes(state, r);
}

const char* const kRuns[] = {"scaling/chain_n4", "scaling/chain_n8",  "scaling/chain_n12",
                             "scaling/chain_n24", "scaling/chain_n48", "neck_head"};

}  // namespace

int main(int argc, char** argv) {
  for (const char* run : kRuns) {
    const std::string label = std::string(run).substr(std::string(run).find('/') + 1);
    const std::string name = run;
    benchmark::RegisterBenchmark(("scaling/modelUpdate/" + label).c_str(), modelUpdate, name)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("scaling/qpWarm/" + label).c_str(), qpSolve, name, true)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("scaling/qpCold/" + label).c_str(), qpSolve, name, false)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("scaling/controlStep/" + label).c_str(), controlStep, name, false)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("scaling/controlStepWithK/" + label).c_str(), controlStep, name, true)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
