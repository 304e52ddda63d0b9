// Iterative learning: both searches find the minimum of a smooth function; the best P never
// increases; theta stays inside Theta; failed runs do not stop the search; searches are
// deterministic and a parallel search equals the serial one; on the BMArm star, learning lowers P.
#include <gtest/gtest.h>

#include "trispace/io/experiment_io.hpp"
#include "trispace/learning/learning.hpp"

namespace trispace {
namespace {

// A smooth bowl with its minimum at c: P_E = 1 + |theta - c|^2 (the other indices unused).
BatchFunction bowl(const VecX& c, int* calls = nullptr, double failBeyond = 1e300) {
  return [c, calls, failBeyond](const std::vector<VecX>& thetas, int iteration) {
    std::vector<Evaluation> out;
    for (const auto& t : thetas) {
      Evaluation e;
      e.iteration = iteration;
      e.theta = t;
      e.success = (t - c).norm() < failBeyond;
      e.PE = 1.0 + (t - c).squaredNorm();
      if (calls) ++*calls;
      out.push_back(e);
    }
    return out;
  };
}

LearningSettings trackingOnly(LearningSettings::Method method) {
  LearningSettings s;
  s.method = method;
  s.rhoC = s.rhoD = 0.0;
  s.normalisation = LearningSettings::Normalisation::Initial;
  return s;
}

void expectMonotone(const std::vector<double>& history) {
  for (size_t i = 1; i < history.size(); ++i) EXPECT_LE(history[i], history[i - 1]) << "iteration " << i;
}

TEST(PatternSearch, FindsTheMinimumOfASmoothFunction) {
  const VecX c = (VecX(4) << 1.3, -0.7, 2.25, 0.1).finished();
  LearningSettings s = trackingOnly(LearningSettings::Method::PatternSearch);
  s.iterations = 60;
  s.minStep = 1e-6;
  const VecX lower = VecX::Constant(4, -5), upper = VecX::Constant(4, 5);
  const LearningResult r = optimiseTheta(s, VecX::Zero(4), lower, upper, false, 1, bowl(c));
  EXPECT_LT((r.thetaStar - c).norm(), 1e-4) << r.thetaStar.transpose();
  EXPECT_LT(r.PStar, r.P0);
  expectMonotone(r.PHistory);
  // Each iteration tries +-delta on every coordinate and the incumbent: 2 (n + 2) + 1 with n + 2 = 4.
  EXPECT_EQ(r.evaluations.size(), 1u + 9u * static_cast<size_t>(r.iterationsRun));  // theta0 once
}

TEST(ParticleSwarm, FindsTheMinimumOfASmoothFunction) {
  const VecX c = (VecX(3) << 0.5, -1.5, 1.0).finished();
  LearningSettings s = trackingOnly(LearningSettings::Method::ParticleSwarm);
  s.particles = 12;
  s.iterations = 80;
  const VecX lower = VecX::Constant(3, -2), upper = VecX::Constant(3, 2);
  const LearningResult r = optimiseTheta(s, VecX::Zero(3), lower, upper, false, 7, bowl(c));
  EXPECT_LT((r.thetaStar - c).norm(), 1e-2) << r.thetaStar.transpose();
  expectMonotone(r.PHistory);
  EXPECT_EQ(r.evaluations.size(), 1u + 12u * 80u);  // the initial run sets the normalisers
}

TEST(Searches, KeepThetaInsideTheBoxAndSurviveFailedRuns) {
  // The minimum lies outside the box, and runs far from it fail.
  const VecX c = (VecX(3) << 4.0, -4.0, 0.0).finished();
  const VecX lower = VecX::Constant(3, -1), upper = VecX::Constant(3, 1);
  for (auto method : {LearningSettings::Method::PatternSearch, LearningSettings::Method::ParticleSwarm}) {
    LearningSettings s = trackingOnly(method);
    s.normalisation = LearningSettings::Normalisation::RunningBest;
    s.iterations = 20;
    const LearningResult r = optimiseTheta(s, VecX::Zero(3), lower, upper, false, 3, bowl(c, nullptr, 5.4));
    int failed = 0;
    for (const auto& e : r.evaluations) {
      EXPECT_TRUE((e.theta.array() >= lower.array()).all() && (e.theta.array() <= upper.array()).all());
      if (!e.success) {
        ++failed;
        EXPECT_GE(e.P, kFailurePenalty);
      }
    }
    EXPECT_GT(failed, 0) << "the test needs failed runs";
    EXPECT_GT(r.iterationsRun, 5);
    EXPECT_NEAR(r.thetaStar[0], 1.0, 1e-9);  // the corner nearest the minimum
    EXPECT_NEAR(r.thetaStar[1], -1.0, 1e-9);
  }
}

TEST(Searches, ClimbOutOfARegionWhereEveryRunFails) {
  // Runs fail unless theta[0] > 2; a failed run gets as far as theta[0] allows.
  const BatchFunction partial = [](const std::vector<VecX>& thetas, int iteration) {
    std::vector<Evaluation> out;
    for (const auto& t : thetas) {
      Evaluation e;
      e.iteration = iteration;
      e.theta = t;
      e.plannedSteps = 100;
      e.success = t[0] > 2.0;
      e.metrics.steps = e.success ? 100 : static_cast<int>(std::clamp(50.0 + 20.0 * t[0], 0.0, 99.0));
      e.PE = 1.0 + (t[0] - 3.0) * (t[0] - 3.0) + t[1] * t[1];
      out.push_back(e);
    }
    return out;
  };
  LearningSettings s = trackingOnly(LearningSettings::Method::PatternSearch);
  s.normalisation = LearningSettings::Normalisation::RunningBest;
  s.iterations = 20;
  const LearningResult r = optimiseTheta(s, VecX::Zero(2), VecX::Constant(2, -5), VecX::Constant(2, 5), false, 1, partial);
  EXPECT_GE(r.P0, kFailurePenalty);
  EXPECT_LT(r.PStar, kFailurePenalty);
  EXPECT_GT(r.thetaStar[0], 2.0);
}

TEST(Searches, AreDeterministicForAFixedSeed) {
  const VecX c = (VecX(3) << 0.3, 0.2, -0.4).finished();
  for (auto method : {LearningSettings::Method::PatternSearch, LearningSettings::Method::ParticleSwarm}) {
    LearningSettings s = trackingOnly(method);
    s.iterations = 10;
    const VecX lower = VecX::Constant(3, -1), upper = VecX::Constant(3, 1);
    const LearningResult a = optimiseTheta(s, VecX::Zero(3), lower, upper, false, 11, bowl(c));
    const LearningResult b = optimiseTheta(s, VecX::Zero(3), lower, upper, false, 11, bowl(c));
    ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
    for (size_t i = 0; i < a.evaluations.size(); ++i) EXPECT_EQ(a.evaluations[i].theta, b.evaluations[i].theta);
    EXPECT_EQ(a.PHistory, b.PHistory);
  }
}

Experiment bmarmLearning(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> overrides = {"learning.iterations=3"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return loadExperiment(std::string(TRISPACE_SOURCE_DIR) + "/experiments/bmarm_star_row3.yaml", overrides);
}

TEST(Learning, ParallelEqualsSerial) {
  for (const char* noise : {"learning.noise=common", "learning.noise=per_evaluation"}) {
    const Experiment ex = bmarmLearning({noise, "learning.iterations=2"});
    const LearningResult serial = learnTheta(ex, 1);
    const LearningResult parallel = learnTheta(ex, 2);
    ASSERT_EQ(serial.evaluations.size(), parallel.evaluations.size());
    for (size_t i = 0; i < serial.evaluations.size(); ++i) {
      EXPECT_EQ(serial.evaluations[i].theta, parallel.evaluations[i].theta) << noise << " evaluation " << i;
      EXPECT_EQ(serial.evaluations[i].PE, parallel.evaluations[i].PE) << noise << " evaluation " << i;
      EXPECT_EQ(serial.evaluations[i].PC, parallel.evaluations[i].PC) << noise << " evaluation " << i;
    }
    EXPECT_EQ(serial.thetaStar, parallel.thetaStar);
  }
}

TEST(Learning, LowersThePerformanceFunctionOnTheBMArmStar) {
  const Experiment ex = bmarmLearning();
  const LearningResult r = learnTheta(ex, 2);
  EXPECT_LT(r.PStar, r.P0);
  expectMonotone(r.PHistory);
  EXPECT_EQ(r.PHistory.size(), 3u);
  // The learned theta, run again on the same noise, reproduces its improvement.
  Simulation sim = ex.makeSimulation();
  const RunResult before = sim.run(r.theta0, ex.seed, false), after = sim.run(r.thetaStar, ex.seed, false);
  ASSERT_TRUE(after.success);
  Evaluation b, a;
  b.success = a.success = true;
  b.PE = before.metrics.PE;
  b.PC = before.metrics.PC;
  a.PE = after.metrics.PE;
  a.PC = after.metrics.PC;
  EXPECT_LT(performance(a, r.normalisers, ex.learning), performance(b, r.normalisers, ex.learning));
}

}  // namespace
}  // namespace trispace
