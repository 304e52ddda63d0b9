// Shortened versions of the paper's Table II runs (fewer iterations, shorter trajectories), so
// the suite stays fast: learning lowers P on each robot; the SpiderArm's cable-link distance stays
// above its hard limit; every run of a hybrid robot respects its force and torque bounds.
#include <gtest/gtest.h>

#include "trispace/io/learn_io.hpp"
#include "trispace/io/experiment_io.hpp"

namespace trispace {
namespace {

Experiment shortened(const std::string& name, const std::string& duration, const std::string& iterations) {
  return loadExperiment(std::string(TRISPACE_SOURCE_DIR) + "/experiments/table2/" + name + ".yaml",
                        {"duration=" + duration, "learning.iterations=" + iterations});
}

void expectWithinBounds(const Model& model, const RunLog& log, const std::string& label) {
  for (int k = 0; k < log.rows; ++k) {
    for (int i = 0; i < model.m + model.p; ++i) {
      ASSERT_GE(log.a(k, i), model.aMin[i]) << label << " step " << k << " actuator " << i;
      ASSERT_LE(log.a(k, i), model.aMax[i]) << label << " step " << k << " actuator " << i;
    }
  }
}

struct Case {
  const char* experiment;
  const char* duration;
  const char* iterations;
};

class ShortTableTwo : public ::testing::TestWithParam<Case> {};

TEST_P(ShortTableTwo, LearningLowersPAndRespectsBounds) {
  const Case c = GetParam();
  const Experiment ex = shortened(c.experiment, c.duration, c.iterations);
  const LearnOutputs out = learnAndCompare(ex, 2);
  const LearningResult& l = out.learning;
  EXPECT_LT(l.PStar, l.P0) << c.experiment;
  for (size_t i = 1; i < l.PHistory.size(); ++i) EXPECT_LE(l.PHistory[i], l.PHistory[i - 1]);
  ASSERT_TRUE(out.before.success) << out.before.failureReason;
  ASSERT_TRUE(out.after.success) << out.after.failureReason;
  expectWithinBounds(*ex.model, out.before.log, std::string(c.experiment) + " before");
  expectWithinBounds(*ex.model, out.after.log, std::string(c.experiment) + " after");
  const InterferenceSettings& inter = ex.controller.interference;
  if (inter.common.enabled) {
    for (const RunResult* run : {&out.before, &out.after}) {
      EXPECT_GT(run->metrics.minDistance, inter.hardLimit) << c.experiment;
      for (int k = 0; k < run->log.rows; ++k) ASSERT_GT(run->log.dmin[k], inter.hardLimit) << "step " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, ShortTableTwo,
                         ::testing::Values(Case{"bmarm_star", "5", "2"}, Case{"spiderarm_rose", "4", "1"},
                                           Case{"fastkit_star", "5", "1"}),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.experiment); });

}  // namespace
}  // namespace trispace
