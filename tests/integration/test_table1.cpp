// Table I of the paper, BMArm star at 100 Hz (K_p = 200 I, K_d = 28 I, alpha = 1e-6), run from
// the shipped experiment files. What our model reproduces, and where it differs, is explained in
// docs/reproduction.md; these tests hold our model to the outcomes written there.
#include <gtest/gtest.h>

#include "trispace/io/experiment_io.hpp"

namespace trispace {
namespace {

std::string experimentPath(const std::string& name) {
  return std::string(TRISPACE_SOURCE_DIR) + "/experiments/" + name + ".yaml";
}

RunResult run(const std::string& name, const std::vector<std::string>& overrides = {}) {
  const Experiment ex = loadExperiment(experimentPath(name), overrides);
  Simulation sim = ex.makeSimulation();
  return sim.run(ex.theta0, ex.seed);
}

// Row 1: untwisted start, no avoidance: success, over several noise streams.
TEST(TableOne, Row1Succeeds) {
  for (int seed = 1; seed <= 5; ++seed) {
    const RunResult r = run("bmarm_star_row1", {"seed=" + std::to_string(seed)});
    EXPECT_TRUE(r.success) << "seed " << seed << ": " << r.failureReason;
    EXPECT_LT(r.metrics.rmse.maxCoeff(), 0.01) << "seed " << seed;
  }
}

// Row 3: twisted start with manipulability and joint-limit avoidance: success with K well above 0.
TEST(TableOne, Row3SucceedsWithManipulabilityKeptAboveZero) {
  for (int seed = 1; seed <= 5; ++seed) {
    const RunResult r = run("bmarm_star_row3", {"seed=" + std::to_string(seed)});
    EXPECT_TRUE(r.success) << "seed " << seed << ": " << r.failureReason;
    EXPECT_GT(r.metrics.minManipulability, 0.005) << "seed " << seed;
  }
}

// Row 2's mechanism without noise (state from the cable lengths by forward kinematics, as in the
// shipped files, but exact lengths): from the twisted start the twist q2 drifts in the null space
// lap after lap and K(q) falls; from the untwisted start (row 1) it does not.
TEST(TableOne, Row2TwistDriftsAndManipulabilityFallsOverRepetitions) {
  const std::vector<std::string> clean = {"sensing.length_noise_std=0", "trajectory.repeat=4"};
  const RunResult twisted = run("bmarm_star_row2", clean);
  const RunResult untwisted = run("bmarm_star_row1", clean);
  ASSERT_EQ(twisted.log.rows, 2000);
  ASSERT_EQ(untwisted.log.rows, 2000);
  const int last = twisted.log.rows - 1;
  EXPECT_GT(twisted.log.q(last, 1) - 0.2, 0.1) << "the twist should drift";
  EXPECT_LT(std::fabs(untwisted.log.q(last, 1)), 0.1);
  EXPECT_LT(twisted.log.K[last], 0.6 * twisted.log.K[0]);
  EXPECT_GT(untwisted.metrics.minManipulability, 0.9 * untwisted.log.K[0]);
  // Row 3's avoidance keeps K where it started over the same four laps.
  const RunResult avoided = run("bmarm_star_row3", clean);
  EXPECT_TRUE(avoided.success);
  EXPECT_GT(avoided.metrics.minManipulability, 0.9 * avoided.log.K[0]);
}

// Row 2 with sensor noise: it diverges, and K(q) has fallen to about zero before it does.
TEST(TableOne, Row2FailsWithManipulabilityNearZeroBeforeDivergence) {
  const RunResult r = run("bmarm_star_row2", {"trajectory.repeat=4"});
  ASSERT_FALSE(r.success);
  EXPECT_NE(r.failureReason.find("tracking error"), std::string::npos) << r.failureReason;
  EXPECT_LT(r.metrics.minManipulability, 0.002);
  // Row 3 on the same noise and laps survives.
  const RunResult avoided = run("bmarm_star_row3", {"trajectory.repeat=4"});
  EXPECT_TRUE(avoided.success) << avoided.failureReason;
  EXPECT_GT(avoided.metrics.minManipulability, 0.005);
}

// Avoidance raises the smallest K(q) of the twisted start for every noise stream.
TEST(TableOne, AvoidanceRaisesTheSmallestManipulability) {
  for (int seed = 1; seed <= 10; ++seed) {
    const std::string s = "seed=" + std::to_string(seed);
    EXPECT_GE(run("bmarm_star_row3", {s}).metrics.minManipulability, run("bmarm_star_row2", {s}).metrics.minManipulability)
        << "seed " << seed;
  }
}

}  // namespace
}  // namespace trispace
