// KKT conditions on random feasible problems, and small problems with answers known by hand.

#include <gtest/gtest.h>

#include <cstdio>

#include "qp_test_support.hpp"

namespace trispace::qp::test {
namespace {

TEST(qpSmall, UnconstrainedIsNewtonStep) {
  Solver solver(2, 0, 0);
  Problem p = solver.makeProblem();
  Result r = solver.makeResult();
  p.H << 2, 0, 0, 4;
  p.c << -2, -4;
  ASSERT_EQ(solver.solve(p, r), Status::Optimal);
  EXPECT_NEAR(r.z[0], 1, 1e-15);
  EXPECT_NEAR(r.z[1], 1, 1e-15);
  EXPECT_NEAR(r.objective, -3, 1e-14);
  EXPECT_EQ(r.iterations, 0);
}

TEST(qpSmall, BoundsAndSignConventions) {
  // min 1/2 |z|^2 - z0 + z1  s.t. z0 <= 0.5, z1 >= 0: optimum (0.5, 0), upper multiplier 0.5 on
  // z0 (positive), lower multiplier -1 on z1 (negative).
  Solver solver(2, 0, 0);
  Problem p = solver.makeProblem();
  Result r = solver.makeResult();
  p.H.setIdentity();
  p.c << -1, 1;
  p.ub[0] = 0.5;
  p.lb[1] = 0;
  ASSERT_EQ(solver.solve(p, r), Status::Optimal);
  EXPECT_NEAR(r.z[0], 0.5, 1e-15);
  EXPECT_NEAR(r.z[1], 0, 1e-15);
  EXPECT_NEAR(r.yBound[0], 0.5, 1e-15);
  EXPECT_NEAR(r.yBound[1], -1, 1e-15);
  EXPECT_EQ(r.activeBounds, 2);
}

TEST(qpSmall, EqualityAndInequalitySignConventions) {
  // min 1/2 |z|^2 s.t. z0 + z1 = 2, z0 - z1 <= -1: optimum (0.5, 1.5).
  Solver solver(2, 1, 1);
  Problem p = solver.makeProblem();
  Result r = solver.makeResult();
  p.H.setIdentity();
  p.Aeq << 1, 1;
  p.beq << 2;
  p.Ain << 1, -1;
  p.bin << -1;
  p.nin = 1;
  ASSERT_EQ(solver.solve(p, r), Status::Optimal);
  EXPECT_NEAR(r.z[0], 0.5, 1e-15);
  EXPECT_NEAR(r.z[1], 1.5, 1e-15);
  // z + Aeq^T yEq + Ain^T yIn = 0: yIn = 0.5, yEq = -1.
  EXPECT_NEAR(r.yIn[0], 0.5, 1e-15);
  EXPECT_NEAR(r.yEq[0], -1, 1e-15);
  EXPECT_NEAR(r.objective, 0.5 * (0.25 + 2.25), 1e-14);
}

TEST(qpSmall, EqualBoundsFixTheVariable) {
  Solver solver(3, 0, 0);
  Problem p = solver.makeProblem();
  Result r = solver.makeResult();
  p.H.setIdentity();
  p.c << 1, 1, 1;
  p.lb << -kInf, 2, -kInf;
  p.ub << kInf, 2, kInf;
  ASSERT_EQ(solver.solve(p, r), Status::Optimal);
  EXPECT_NEAR(r.z[1], 2, 1e-15);
  EXPECT_NEAR(r.yBound[1], -3, 1e-14);  // z1 + c1 + y1 = 0
}

struct Tally {
  Kkt worst;
  int problems = 0;
  void add(const Kkt& k) {
    worst.stationarity = std::max(worst.stationarity, k.stationarity);
    worst.primal = std::max(worst.primal, k.primal);
    worst.dual = std::max(worst.dual, k.dual);
    worst.complementarity = std::max(worst.complementarity, k.complementarity);
    ++problems;
  }
  void print(const char* what) const {
    std::printf("[ kkt ] %s: %d problems, max scaled residuals: stationarity %.2e, primal %.2e, "
                "dual %.2e, complementarity %.2e\n",
                what, problems, worst.stationarity, worst.primal, worst.dual, worst.complementarity);
  }
};

GeneratorOptions randomOptions(Rng& rng) {
  static const double conds[] = {1, 1e2, 1e4, 1e6, 1e8};
  GeneratorOptions o;
  o.nv = rng.integer(1, 40);
  o.neq = rng.integer(0, rng.chance(0.1) ? o.nv + 3 : std::max(0, o.nv / 2));
  o.nin = rng.integer(0, 2 * o.nv);
  o.ninCapacity = o.nin + rng.integer(0, 3);
  o.cond = conds[rng.integer(0, 4)];
  o.diagonalH = rng.chance(0.3);
  o.redundantFraction = rng.chance(0.5) ? 0.0 : 0.25;
  o.activeFraction = rng.uniform(0, 0.6);
  o.fixedFraction = rng.chance(0.5) ? 0.0 : 0.15;
  o.knownOptimum = rng.chance(0.4);
  return o;
}

TEST(qpRandom, KktHoldsOnFeasibleProblems) {
  constexpr int kProblems = 10000;
  constexpr double kTol = 1e-8;
  Rng rng(20240601);
  Tally all, illConditioned, degenerate;
  int hardest = 0;
  for (int t = 0; t < kProblems; ++t) {
    const GeneratorOptions o = randomOptions(rng);
    Generated g = generateProblem(rng, o);
    Solver solver(o.nv, o.neq, g.problem.Ain.rows());
    Result r = solver.makeResult();
    const Status s = solver.solve(g.problem, r);
    ASSERT_EQ(s, Status::Optimal) << "problem " << t << " (nv " << o.nv << ", neq " << o.neq
                                  << ", nin " << o.nin << ", cond " << o.cond << "): " << r.detail;
    const Kkt k = kktResiduals(g.problem, r);
    EXPECT_LE(k.worst(), kTol) << "problem " << t << " (nv " << o.nv << ", neq " << o.neq
                               << ", nin " << o.nin << ", cond " << o.cond << "): stationarity "
                               << k.stationarity << " primal " << k.primal << " dual " << k.dual
                               << " complementarity " << k.complementarity;
    all.add(k);
    if (o.cond >= 1e6) illConditioned.add(k);
    if (o.knownOptimum) degenerate.add(k);
    hardest = std::max(hardest, r.iterations);
    if (o.knownOptimum && o.cond <= 1e4) {
      // z0 is the unique optimum: the solution must be it.
      const double scale = std::max(1.0, g.z0.lpNorm<Eigen::Infinity>());
      EXPECT_LE((r.z - g.z0).lpNorm<Eigen::Infinity>(), 1e-8 * scale * o.cond) << "problem " << t;
    }
  }
  all.print("all");
  illConditioned.print("cond(H) >= 1e6");
  degenerate.print("known optimum with zero multipliers on active constraints");
  std::printf("[ kkt ] most active-set changes in one solve: %d\n", hardest);
}

}  // namespace
}  // namespace trispace::qp::test
