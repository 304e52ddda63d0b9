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

void ours(benchmark::State& state, const ControllerShape& shape, bool warm) {
  const auto& seq = sequence(shape);
  Solver solver(shape.nv(), shape.n, shape.ninMax);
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
    tune(benchmark::RegisterBenchmark((n + "/ours_warm").c_str(), ours, *shape, true));
    tune(benchmark::RegisterBenchmark((n + "/ours_cold").c_str(), ours, *shape, false));
    tune(benchmark::RegisterBenchmark((n + "/alglib_bleic").c_str(), alglib, *shape, AlglibAlgo::Bleic));
    tune(benchmark::RegisterBenchmark((n + "/alglib_denseipm").c_str(), alglib, *shape, AlglibAlgo::DenseIpm));
  }
}

// Console output as usual, plus the medians kept for the summary.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> medians;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median")
        medians[run.run_name.function_name] = run.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  registerAll();
  MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nmedians (us) and ALGLIB / ours ratios, same run:\n");
  for (const ControllerShape* shape : {&kBMArm, &kSpiderArm}) {
    const std::string n = shape->name;
    auto get = [&](const std::string& what) {
      auto it = reporter.medians.find(n + "/" + what);
      return it == reporter.medians.end() ? 0.0 : it->second;
    };
    const double warm = get("ours_warm"), cold = get("ours_cold");
    const double bleic = get("alglib_bleic"), ipm = get("alglib_denseipm");
    std::printf("%-10s warm %8.3f  cold %8.3f  ALGLIB BLEIC %9.2f  DENSE-IPM %9.2f\n", n.c_str(), warm,
                cold, bleic, ipm);
    if (warm > 0 && cold > 0)
      std::printf("%-10s BLEIC/warm %7.1fx  IPM/warm %7.1fx  BLEIC/cold %7.1fx  IPM/cold %7.1fx\n", "",
                  bleic / warm, ipm / warm, bleic / cold, ipm / cold);
  }
  benchmark::Shutdown();
  return 0;
}
