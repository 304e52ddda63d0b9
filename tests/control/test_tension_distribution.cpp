// Tension distributions: every method's actuation reproduces the asked wrench and respects the
// bounds; the norm-minimal ones are minimal against ALGLIB's QP and LP and against each other;
// infeasible wrenches are reported; a solve allocates nothing.
#include <gtest/gtest.h>

#include <random>

#include "qp/qp_alglib.hpp"
#include "support/alloc_counter.hpp"
#include "support/random_models.hpp"
#include "trispace/control/tension_distribution.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "workspace/workspace_alglib.hpp"

namespace trispace {
namespace {

constexpr DistributionMethod kAll[] = {DistributionMethod::MinTwoNorm,      DistributionMethod::MinOneNorm,
                                       DistributionMethod::MinInfinityNorm, DistributionMethod::ClosedForm,
                                       DistributionMethod::ImprovedClosedForm, DistributionMethod::Puncture};
constexpr bool isExact(DistributionMethod m) {
  return m == DistributionMethod::MinTwoNorm || m == DistributionMethod::MinOneNorm ||
         m == DistributionMethod::MinInfinityNorm || m == DistributionMethod::Puncture;
}

// A random problem shaped like an HCDR's: `cables` forces in [f_lo, f_hi] with 0 < f_lo, then
// `motors` efforts in [-tau, tau]; W random, and a wrench W a0 with a0 strictly inside the bounds.
struct Problem {
  MatX W;
  VecX w, lo, hi;
};

Problem randomProblem(std::mt19937& rng, int rows, int cables, int motors) {
  std::uniform_real_distribution<double> u(-1, 1), pos(0, 1);
  Problem p;
  const int cols = cables + motors;
  p.W = MatX::NullaryExpr(rows, cols, [&] { return u(rng); });
  p.lo.resize(cols);
  p.hi.resize(cols);
  VecX a0(cols);
  for (int i = 0; i < cols; ++i) {
    if (i < cables) {
      p.lo[i] = 1 + 10 * pos(rng);
      p.hi[i] = p.lo[i] + 50 + 100 * pos(rng);
    } else {
      p.hi[i] = 5 + 20 * pos(rng);
      p.lo[i] = -p.hi[i];
    }
    a0[i] = p.lo[i] + (0.1 + 0.8 * pos(rng)) * (p.hi[i] - p.lo[i]);
  }
  p.w = p.W * a0;
  return p;
}

// W a = w to round-off, relative to the sizes involved.
void expectReproduces(const Problem& p, const VecX& a, const std::string& what) {
  const double scale = 1 + p.W.cwiseAbs().maxCoeff() * a.cwiseAbs().maxCoeff();
  EXPECT_LE((p.W * a - p.w).lpNorm<Eigen::Infinity>(), 1e-9 * scale) << what;
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_GE(a[i], p.lo[i]) << what << " entry " << i;
    EXPECT_LE(a[i], p.hi[i]) << what << " entry " << i;
  }
}

double alglibMinTwoNorm(const Problem& p) {
  const int cols = static_cast<int>(p.W.cols()), rows = static_cast<int>(p.W.rows());
  qp::Problem qp(cols, rows, 0);
  qp.H.setIdentity();
  qp.Aeq = p.W;
  qp.beq = p.w;
  qp.lb = p.lo;
  qp.ub = p.hi;
  qp::test::AlglibQp alglib(cols, rows, 0, qp::test::AlglibAlgo::DenseIpm, 1e-12);
  VecX z;
  EXPECT_GT(alglib.solve(qp, z), 0);
  return z.norm();
}

// min sum t_i s.t. W a = w, -t <= a <= t, bounds on a: an independent formulation (ours gives a t
// only to entries whose bounds straddle 0).
double alglibMinOneNorm(const Problem& p) {
  const int cols = static_cast<int>(p.W.cols()), rows = static_cast<int>(p.W.rows());
  VecX c = VecX::Zero(2 * cols), lb(2 * cols), ub(2 * cols), bin = VecX::Zero(2 * cols);
  c.tail(cols).setOnes();
  lb << p.lo, VecX::Zero(cols);
  ub << p.hi, VecX::Constant(cols, 1e6);
  MatX Aeq = MatX::Zero(rows, 2 * cols), Ain = MatX::Zero(2 * cols, 2 * cols);
  Aeq.leftCols(cols) = p.W;
  for (int i = 0; i < cols; ++i) {
    Ain(2 * i, i) = 1, Ain(2 * i, cols + i) = -1;
    Ain(2 * i + 1, i) = -1, Ain(2 * i + 1, cols + i) = -1;
  }
  return test::alglibLp(c, Aeq, p.w, lb, ub, Ain, bin);
}

double alglibMinInfinityNorm(const Problem& p) {
  const int cols = static_cast<int>(p.W.cols()), rows = static_cast<int>(p.W.rows());
  VecX c = VecX::Zero(cols + 1), lb(cols + 1), ub(cols + 1), bin = VecX::Zero(2 * cols);
  c[cols] = 1;
  lb << p.lo, 0.0;
  ub << p.hi, 1e6;
  MatX Aeq = MatX::Zero(rows, cols + 1), Ain = MatX::Zero(2 * cols, cols + 1);
  Aeq.leftCols(cols) = p.W;
  for (int i = 0; i < cols; ++i) {
    Ain(2 * i, i) = 1, Ain(2 * i, cols) = -1;
    Ain(2 * i + 1, i) = -1, Ain(2 * i + 1, cols) = -1;
  }
  return test::alglibLp(c, Aeq, p.w, lb, ub, Ain, bin);
}

TEST(TensionDistribution, NamesRoundTrip) {
  for (DistributionMethod m : kAll) {
    DistributionMethod back = DistributionMethod::MinTwoNorm;
    ASSERT_TRUE(parseDistributionMethod(distributionMethodName(m), back));
    EXPECT_EQ(back, m);
  }
  DistributionMethod m;
  EXPECT_FALSE(parseDistributionMethod("min_3_norm", m));
}

// Random feasible wrenches, n + 2 actuators (every method applies), with and without motors:
// each method that answers Optimal reproduces w within bounds; the exact ones always answer; the
// norms are minimal against ALGLIB and against every other method's answer.
TEST(TensionDistribution, RandomFeasibleWrenchesAreMinimalAgainstAlglib) {
  std::mt19937 rng(30);
  int closedFormAnswers = 0, improvedAnswers = 0;
  const int trials = 150;
  for (int trial = 0; trial < trials; ++trial) {
    const int rows = 2 + trial % 5, motors = trial % 3 == 0 ? 0 : 1 + trial % 2;
    const int cols = rows + 2;
    const Problem p = randomProblem(rng, rows, cols - motors, motors);
    std::vector<VecX> answers;
    for (DistributionMethod m : kAll) {
      auto dist = makeTensionDistribution(m, rows, p.lo, p.hi);
      VecX a = VecX::Zero(cols);
      const DistributionStatus s = dist->solve(p.W, p.w, a);
      const std::string what = std::string(distributionMethodName(m)) + " trial " + std::to_string(trial);
      if (isExact(m)) ASSERT_EQ(s, DistributionStatus::Optimal) << what << ": " << distributionStatusName(s);
      else
        EXPECT_TRUE(s == DistributionStatus::Optimal || s == DistributionStatus::OutOfBounds) << what;
      if (s != DistributionStatus::Optimal) continue;
      closedFormAnswers += m == DistributionMethod::ClosedForm;
      improvedAnswers += m == DistributionMethod::ImprovedClosedForm;
      expectReproduces(p, a, what);
      answers.push_back(a);
    }
    const VecX& two = answers[0];
    const VecX& one = answers[1];
    const VecX& inf = answers[2];
    const double alglibTwo = alglibMinTwoNorm(p), alglibOne = alglibMinOneNorm(p), alglibInf = alglibMinInfinityNorm(p);
    EXPECT_NEAR(two.norm(), alglibTwo, 1e-6 * (1 + alglibTwo)) << trial;
    EXPECT_NEAR(one.lpNorm<1>(), alglibOne, 1e-6 * (1 + alglibOne)) << trial;
    EXPECT_NEAR(inf.lpNorm<Eigen::Infinity>(), alglibInf, 1e-6 * (1 + alglibInf)) << trial;
    for (const VecX& a : answers) {
      EXPECT_LE(two.norm(), a.norm() * (1 + 1e-9)) << trial;
      EXPECT_LE(one.lpNorm<1>(), a.lpNorm<1>() * (1 + 1e-9)) << trial;
      EXPECT_LE(inf.lpNorm<Eigen::Infinity>(), a.lpNorm<Eigen::Infinity>() * (1 + 1e-9)) << trial;
    }
  }
  // The improved closed form answers whenever the plain one does, and more often.
  EXPECT_GE(improvedAnswers, closedFormAnswers);
  std::printf("[ closed forms ] %d / %d answered by the closed form, %d by the improved one\n", closedFormAnswers,
              trials, improvedAnswers);
}

// More redundancy than the puncture method handles: the other five, on larger problems.
TEST(TensionDistribution, HigherRedundancy) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 60; ++trial) {
    const int rows = 3 + trial % 4, motors = trial % 2, cols = rows + 3 + trial % 4;
    const Problem p = randomProblem(rng, rows, cols - motors, motors);
    for (DistributionMethod m : kAll) {
      if (m == DistributionMethod::Puncture) {
        EXPECT_THROW(makeTensionDistribution(m, rows, p.lo, p.hi), ConfigError);
        continue;
      }
      auto dist = makeTensionDistribution(m, rows, p.lo, p.hi);
      VecX a = VecX::Zero(cols);
      const DistributionStatus s = dist->solve(p.W, p.w, a);
      if (isExact(m)) ASSERT_EQ(s, DistributionStatus::Optimal) << distributionMethodName(m) << " " << trial;
      if (s == DistributionStatus::Optimal) expectReproduces(p, a, distributionMethodName(m));
    }
    auto two = makeTensionDistribution(DistributionMethod::MinTwoNorm, rows, p.lo, p.hi);
    VecX a = VecX::Zero(cols);
    ASSERT_EQ(two->solve(p.W, p.w, a), DistributionStatus::Optimal);
    EXPECT_NEAR(a.norm(), alglibMinTwoNorm(p), 1e-6 * (1 + a.norm())) << trial;
  }
}

// A wrench row no actuation within bounds reaches: exact methods say Infeasible, the closed
// forms OutOfBounds; none says Optimal.
TEST(TensionDistribution, InfeasibleWrenchesAreReported) {
  std::mt19937 rng(32);
  for (int trial = 0; trial < 40; ++trial) {
    const int rows = 2 + trial % 4, motors = trial % 2;
    Problem p = randomProblem(rng, rows, rows + 2 - motors, motors);
    const VecX reach = p.lo.cwiseAbs().cwiseMax(p.hi.cwiseAbs());
    const int row = trial % rows;
    p.w[row] = (trial % 2 ? 1.0 : -1.0) * 1.05 * p.W.row(row).cwiseAbs().dot(reach);
    for (DistributionMethod m : kAll) {
      auto dist = makeTensionDistribution(m, rows, p.lo, p.hi);
      VecX a = VecX::Zero(rows + 2);
      const DistributionStatus s = dist->solve(p.W, p.w, a);
      EXPECT_EQ(s, isExact(m) ? DistributionStatus::Infeasible : DistributionStatus::OutOfBounds)
          << distributionMethodName(m) << " trial " << trial << ": " << distributionStatusName(s);
      EXPECT_TRUE(a.allFinite()) << distributionMethodName(m);
    }
  }
}

TEST(TensionDistribution, BadInputs) {
  std::mt19937 rng(33);
  const Problem p = randomProblem(rng, 3, 5, 0);
  for (DistributionMethod m : kAll) {
    auto dist = makeTensionDistribution(m, 3, p.lo, p.hi);
    VecX a = VecX::Zero(5), wrong = VecX::Zero(4);
    EXPECT_EQ(dist->solve(p.W, p.w, wrong), DistributionStatus::InvalidInput) << distributionMethodName(m);
    VecX w = p.w;
    w[1] = std::nan("");
    EXPECT_EQ(dist->solve(p.W, w, a), DistributionStatus::InvalidInput) << distributionMethodName(m);
    // A map of rank 2 for 3 rows: the closed forms and the puncture method need full row rank.
    MatX W = p.W;
    W.row(2) = W.row(0) + W.row(1);
    const DistributionStatus s = dist->solve(W, W * p.lo.cwiseMax(p.hi / 2), a);
    if (!isExact(m) || m == DistributionMethod::Puncture) EXPECT_EQ(s, DistributionStatus::RankDeficient) << distributionMethodName(m);
  }
  EXPECT_THROW(makeTensionDistribution(DistributionMethod::MinTwoNorm, 3, p.lo, p.hi.head(4)), ConfigError);
  VecX lo = p.lo;
  lo[0] = p.hi[0] + 1;
  EXPECT_THROW(makeTensionDistribution(DistributionMethod::ClosedForm, 3, lo, p.hi), ConfigError);
}

// The shipped robots' own map B and the wrench that holds them still (w = G): every method
// applicable to the robot, cables and joint motors together.
TEST(TensionDistribution, ShippedRobotsHoldStill) {
  for (const char* name : {"bmarm", "spiderarm", "fastkit_planar"}) {
    const Model model = loadModelYaml(test::shippedModelPath(name));
    Data data(model);
    updateModel(model, data, model.qInitial, VecX::Zero(model.n));
    Problem p{data.B, data.G, model.aMin, model.aMax};
    for (DistributionMethod m : kAll) {
      if (m == DistributionMethod::Puncture && model.m + model.p != model.n + 2) continue;
      auto dist = makeTensionDistribution(m, model);
      VecX a = VecX::Zero(model.m + model.p);
      const DistributionStatus s = dist->solve(p.W, p.w, a);
      if (isExact(m)) ASSERT_EQ(s, DistributionStatus::Optimal) << name << " " << distributionMethodName(m);
      if (s == DistributionStatus::Optimal) expectReproduces(p, a, std::string(name) + " " + distributionMethodName(m));
    }
  }
}

TEST(TensionDistribution, SolveAllocatesNothing) {
  std::mt19937 rng(34);
  const int rows = 4;
  const Problem p = randomProblem(rng, rows, 5, 1);
  for (DistributionMethod m : kAll) {
    auto dist = makeTensionDistribution(m, rows, p.lo, p.hi);
    VecX a = VecX::Zero(rows + 2), w = p.w;
    dist->solve(p.W, w, a);
    test::AllocationScope scope;
    for (int k = 0; k < 20; ++k) {
      w[k % rows] += 0.01;
      dist->solve(p.W, w, a);
    }
    EXPECT_EQ(scope.count(), 0u) << distributionMethodName(m);
  }
}

}  // namespace
}  // namespace trispace
