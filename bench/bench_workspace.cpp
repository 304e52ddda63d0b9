// Workspace conditions per point, one thread (so items per second are points per second per core).
// Goals (issue 18): static condition on the BMArm >= 100 000 points/s, on the SpiderArm >= 20 000.
// Grid points are taken in grid order, as `trispace workspace` evaluates them.
#include <benchmark/benchmark.h>

#include "trispace/io/model_io.hpp"
#include "trispace/workspace/analysis.hpp"

namespace {

using namespace trispace;

void workspacePoints(benchmark::State& state, const char* name, unsigned conditions) {
  const Model model = loadModelYaml(std::string(TRISPACE_SOURCE_DIR) + "/models/" + name + ".yaml");
  WorkspaceSettings settings;
  settings.conditions = conditions;
  PointEvaluator evaluator(model, settings);
  const Grid grid = parseGrid(model, "rest=3", model.qInitial);
  VecX q(model.n);
  PointResult r;
  std::uint64_t i = 0;
  for (auto _ : state) {
    grid.point(i++ % grid.size(), q);
    evaluator.evaluate(q, r);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

BENCHMARK_CAPTURE(workspacePoints, StaticBMArm, "bmarm", kStatic);
BENCHMARK_CAPTURE(workspacePoints, StaticSpiderArm, "spiderarm", kStatic);
BENCHMARK_CAPTURE(workspacePoints, StaticFASTKIT, "fastkit_planar", kStatic);
BENCHMARK_CAPTURE(workspacePoints, AllBMArm, "bmarm", kAllConditions);
BENCHMARK_CAPTURE(workspacePoints, AllSpiderArm, "spiderarm", kAllConditions);

}  // namespace

BENCHMARK_MAIN();
