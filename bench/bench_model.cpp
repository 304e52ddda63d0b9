// One full model update (poses, l, L, x, J, Jdot qdot, M, C, G, B and the Cholesky factor of M)
// per shipped robot, at random states. Goal (issue 2): SpiderArm <= 5 us, BMArm <= 2 us.
#include <benchmark/benchmark.h>

#include <random>

#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/model_io.hpp"

namespace {

using namespace trispace;

void modelUpdate(benchmark::State& state, const char* name) {
  const Model model = loadModelYaml(std::string(TRISPACE_SOURCE_DIR) + "/models/" + name + ".yaml");
  Data data(model);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<VecX> qs, qds;
  for (int i = 0; i < 64; ++i) {
    VecX q = model.qInitial, qd(model.n);
    for (int j = 0; j < model.n; ++j) {
      q[j] += 0.3 * u(rng);
      qd[j] = u(rng);
    }
    qs.push_back(q);
    qds.push_back(qd);
  }
  size_t i = 0;
  for (auto _ : state) {
    updateModel(model, data, qs[i & 63], qds[i & 63]);
    benchmark::DoNotOptimize(data.B.data());
    ++i;
  }
}

BENCHMARK_CAPTURE(modelUpdate, BMArm, "bmarm");
BENCHMARK_CAPTURE(modelUpdate, SpiderArm, "spiderarm");
BENCHMARK_CAPTURE(modelUpdate, FASTKIT, "fastkit_planar");

}  // namespace

BENCHMARK_MAIN();
