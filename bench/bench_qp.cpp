// The QP solver on problems shaped like the reactive controller's (BMArm: 10 variables, 4
// equalities, 12 bounds; SpiderArm: 26 variables, 12 equalities, 28 bounds, 0 to 3 hard rows),
// along a slowly varying 1 kHz sequence: warm and cold solves, and ALGLIB's minqp on the very
// same problems in the same run. Prints the medians and the ALGLIB / ours ratios at the end.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "../tests/qp/qp_alglib.hpp"
#include "../tests/qp/qp_test_support.hpp"

namespace {

using namespace trispace::qp;
using namespace trispace::qp::test;

// 64 consecutive control steps (64 ms at 1 kHz): about 10 KB each for SpiderArm, so the window
// stays in L2 as the controller's freshly written problem would be in cache. A longer sequence
// would mostly measure cache misses on the problem data.
constexpr int kFirstStep = 1000;
constexpr int kSteps = 64;

const std::vector<Problem>& sequence(const ControllerShape& shape) {
  static std::map<std::string, std::vector<Problem>> cache;
  auto& seq = cache[shape.name];
  if (seq.empty()) {
    ControllerSequence gen(shape, 2024, 1e-6, 0.01);
    Problem p = makeControllerProblem(shape);
    for (int k = 0; k < kSteps; ++k) {
      gen.fill(kFirstStep + k, p);
      seq.push_back(p);
    }
  }
  return seq;
}

// Walks the sequence forth and back, so that every solve follows its neighbour step.
struct Walker {
  int i = 0, dir = 1;
  int next() {
    const int k = i;
    if (i + dir < 0 || i + dir >= kSteps) dir = -dir;
    i += dir;
    return k;
  }
};

void ours(benchmark::State& state, const ControllerShape& shape, bool warm, int refinementSteps) {
  const auto& seq = sequence(shape);
  Settings settings;
  settings.refinementSteps = refinementSteps;
  Solver solver(shape.nv(), shape.n, shape.ninMax, settings);
  Result r = solver.makeResult();
  Walker walk;
  long changes = 0, solves = 0, bounds = 0;
  for (auto _ : state) {
    const Status s = solver.solve(seq[walk.next()], r, warm);
    if (s != Status::Optimal) {
      state.SkipWithError(statusName(s));
      break;
    }
    changes += r.iterations;
    bounds += r.activeBounds;
    ++solves;
    benchmark::DoNotOptimize(r.z.data());
  }
  state.counters["changes/solve"] = solves ? double(changes) / solves : 0;
  state.counters["active bounds"] = solves ? double(bounds) / solves : 0;
}

void alglib(benchmark::State& state, const ControllerShape& shape, AlglibAlgo algo) {
  const auto& seq = sequence(shape);
  AlglibQp qp(shape.nv(), shape.n, shape.ninMax, algo, 1e-9);
  Eigen::VectorXd z;
  Walker walk;
  for (auto _ : state) {
    if (qp.solve(seq[walk.next()], z) <= 0) {
      state.SkipWithError("ALGLIB failed");
      break;
    }
    benchmark::DoNotOptimize(z.data());
  }
}

void registerAll() {
  for (const ControllerShape* shape : {&kBMArm, &kSpiderArm}) {
    const std::string n = shape->name;
    auto tune = [](benchmark::internal::Benchmark* b) {
      b->Unit(benchmark::kMicrosecond)->MinTime(0.2)->Repetitions(10)->ReportAggregatesOnly(true);
    };
    tune(benchmark::RegisterBenchmark((n + "/ours_warm").c_str(), ours, *shape, true, 1));
    tune(benchmark::RegisterBenchmark((n + "/ours_cold").c_str(), ours, *shape, false, 1));
    // Without the default refinement step: stationarity to ~1e-11 instead of ~1e-15.
    tune(benchmark::RegisterBenchmark((n + "/ours_warm_norefine").c_str(), ours, *shape, true, 0));
    tune(benchmark::RegisterBenchmark((n + "/alglib_bleic").c_str(), alglib, *shape, AlglibAlgo::Bleic));
    tune(benchmark::RegisterBenchmark((n + "/alglib_denseipm").c_str(), alglib, *shape, AlglibAlgo::DenseIpm));
  }
}

// Console output as usual, plus the medians (real and CPU time) kept for the summary.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, std::pair<double, double>> medians;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median")
        medians[run.run_name.function_name] = {run.GetAdjustedRealTime(), run.GetAdjustedCPUTime()};
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  registerAll();
  MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  // On a shared machine real time includes waiting for a core; CPU time is the solver's cost.
  for (int cpu = 0; cpu < 2; ++cpu) {
    std::printf("\nmedians (us, %s time) and ALGLIB / ours ratios, same run:\n", cpu ? "CPU" : "real");
    for (const ControllerShape* shape : {&kBMArm, &kSpiderArm}) {
      const std::string n = shape->name;
      auto get = [&](const std::string& what) {
        auto it = reporter.medians.find(n + "/" + what);
        if (it == reporter.medians.end()) return 0.0;
        return cpu ? it->second.second : it->second.first;
      };
      const double warm = get("ours_warm"), cold = get("ours_cold"), bare = get("ours_warm_norefine");
      const double bleic = get("alglib_bleic"), ipm = get("alglib_denseipm");
      std::printf("%-10s warm %7.3f  cold %7.3f  warm, no refinement %7.3f  ALGLIB BLEIC %8.2f  DENSE-IPM %8.2f\n",
                  n.c_str(), warm, cold, bare, bleic, ipm);
      if (warm > 0 && cold > 0)
        std::printf("%-10s fastest ALGLIB / warm %6.1fx   / cold %6.1fx   (BLEIC/warm %6.1fx, IPM/warm %6.1fx)\n",
                    "", std::min(bleic, ipm) / warm, std::min(bleic, ipm) / cold, bleic / warm, ipm / warm);
    }
  }
  benchmark::Shutdown();
  return 0;
}
