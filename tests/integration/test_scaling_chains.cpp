// The generated chains of experiments/scaling/ (tools/generate_chain.py; docs/performance-scaling.md):
// the tip draws a 2 cm circle with noisy lengths, and the run must succeed with no QP failure (the
// chain wrench-feasible along the way) and millimetre-scale tracking. n = 48 (6-11 s of run) is
// left to bench_scaling.
#include <gtest/gtest.h>

#include "trispace/io/experiment_io.hpp"

namespace trispace {
namespace {

TEST(ScalingChains, TipCircleSucceedsWithNoise) {
  for (int n : {4, 8, 12, 24}) {
    const Experiment ex =
        loadExperiment(std::string(TRISPACE_SOURCE_DIR) + "/experiments/scaling/chain_n" + std::to_string(n) + ".yaml");
    ASSERT_EQ(ex.model->n, n);
    Simulation sim = ex.makeSimulation();
    const RunResult r = sim.run(ex.theta0, ex.seed, false);
    EXPECT_TRUE(r.success) << "n = " << n << ": " << r.failureReason;
    EXPECT_EQ(r.metrics.qpFailures, 0) << "n = " << n;
    EXPECT_LT(r.metrics.rmse.maxCoeff(), 2e-4) << "n = " << n;  // m; today 1.4e-5 (n = 4) to 9.6e-5 (n = 24)
  }
}

}  // namespace
}  // namespace trispace
