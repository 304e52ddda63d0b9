// CASPR's 8S neck (issue 14; not a robot of the paper), from experiments/neck_head.yaml: the skull
// centre tracks a 1 cm star with noisy lengths, held by the null-space stabilisation (an extension,
// docs/controller.md). Without it the vertebral column's self-motions run away within a second
// even with perfect sensing: the check that the extension, not luck, makes the run.
#include <gtest/gtest.h>

#include "trispace/io/experiment_io.hpp"

namespace trispace {
namespace {

RunResult run(const std::vector<std::string>& overrides) {
  const Experiment ex = loadExperiment(std::string(TRISPACE_SOURCE_DIR) + "/experiments/neck_head.yaml", overrides);
  Simulation sim = ex.makeSimulation();
  return sim.run(ex.theta0, ex.seed);
}

TEST(Neck, HeadStarSucceedsWithNoise) {
  const RunResult r = run({});
  EXPECT_TRUE(r.success) << r.failureReason;
  EXPECT_LT(r.metrics.rmse.maxCoeff(), 5e-4);  // m, against a 1 cm star
}

// The same 2 s with perfect sensing, with and without the extension: only with it does it run.
TEST(Neck, WithoutNullSpaceStabilisationTheColumnRunsAway) {
  const RunResult held = run({"sensing.perfect=true", "duration=2"});
  EXPECT_TRUE(held.success) << held.failureReason;
  const RunResult free = run({"control.null_space.kp=0", "control.null_space.kd=0", "sensing.perfect=true", "duration=2"});
  EXPECT_FALSE(free.success);
  EXPECT_LT(free.failureTime, 1.5);  // today 0.81 s at 1 kHz (0.17 s at 100 Hz)
}

}  // namespace
}  // namespace trispace
