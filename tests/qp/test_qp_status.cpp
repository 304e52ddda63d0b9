// Infeasible problems, invalid input and the iteration limit: the status says what happened and
// the result stays well defined (finite z and multipliers).

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "qp_test_support.hpp"

namespace trispace::qp::test {
namespace {

void expectFinite(const Result& r) {
  EXPECT_TRUE(r.z.allFinite());
  EXPECT_TRUE(r.yEq.allFinite());
  EXPECT_TRUE(r.yBound.allFinite());
  EXPECT_TRUE(r.yIn.allFinite());
  EXPECT_TRUE(std::isfinite(r.objective));
}

struct Small {
  Solver solver{3, 2, 3};
  Problem p = solver.makeProblem();
  Result r = solver.makeResult();
  Small() {
    p.H.setIdentity();
    p.c << 1, -1, 0.5;
  }
  Status solve() { return solver.solve(p, r); }
};

TEST(qpInfeasible, ContradictoryEqualities) {
  Small s;
  s.p.Aeq << 1, 1, 0, 2, 2, 0;
  s.p.beq << 1, 3;
  EXPECT_EQ(s.solve(), Status::Infeasible);
  expectFinite(s.r);
  // The consistent version of the same rows is fine (a redundant equality).
  s.p.beq << 1, 2;
  EXPECT_EQ(s.solve(), Status::Optimal);
  EXPECT_NEAR(s.r.z[0] + s.r.z[1], 1, 1e-14);
}

TEST(qpInfeasible, EmptyBoundBox) {
  Small s;
  s.p.Aeq.setZero();
  s.p.lb[1] = 2;
  s.p.ub[1] = 1;
  EXPECT_EQ(s.solve(), Status::Infeasible);
  expectFinite(s.r);
}

TEST(qpInfeasible, InequalityContradictsBounds) {
  Small s;
  s.p.Aeq.setZero();
  s.p.lb << 0, 0, 0;
  s.p.ub << 1, 1, 1;
  s.p.Ain.row(0) << -1, -1, -1;  // z0 + z1 + z2 >= 3.5 in a unit box
  s.p.bin[0] = -3.5;
  s.p.nin = 1;
  EXPECT_EQ(s.solve(), Status::Infeasible);
  expectFinite(s.r);
  s.p.bin[0] = -2.5;
  EXPECT_EQ(s.solve(), Status::Optimal);
}

TEST(qpInfeasible, InequalitiesContradictEachOther) {
  Small s;
  s.p.Aeq.setZero();
  s.p.Ain.row(0) << 1, 1, 0;
  s.p.Ain.row(1) << -1, -1, 0;
  s.p.bin << -1, -1, 0;
  s.p.nin = 2;
  EXPECT_EQ(s.solve(), Status::Infeasible);
  expectFinite(s.r);
}

TEST(qpInfeasible, EqualityContradictsBounds) {
  Small s;
  s.p.Aeq.row(0) << 1, 1, 1;
  s.p.Aeq.row(1).setZero();
  s.p.beq << 5, 0;
  s.p.lb.setZero();
  s.p.ub.setOnes();
  EXPECT_EQ(s.solve(), Status::Infeasible);
  expectFinite(s.r);
  // The equality satisfied when z is in the box holds in the result.
  s.p.beq << 2, 0;
  ASSERT_EQ(s.solve(), Status::Optimal);
  EXPECT_NEAR(s.r.z.sum(), 2, 1e-14);
}

TEST(qpInfeasible, FixedVariableContradictsEquality) {
  Small s;
  s.p.Aeq.row(0) << 1, 0, 0;
  s.p.Aeq.row(1).setZero();
  s.p.beq << 1, 0;
  s.p.lb[0] = s.p.ub[0] = 2;
  EXPECT_EQ(s.solve(), Status::Infeasible);
  expectFinite(s.r);
}

// Random feasible problems made infeasible by a hidden contradiction: a row demanding more than
// the bound box can give, or a pair of rows a^T z <= beta, a^T z >= beta + gap.
TEST(qpInfeasible, RandomInfeasibleProblemsAreNeverOptimal) {
  Rng rng(77);
  int count = 0;
  for (int t = 0; t < 2000; ++t) {
    GeneratorOptions o;
    o.nv = rng.integer(1, 30);
    o.neq = rng.integer(0, o.nv / 2);
    o.nin = rng.integer(0, o.nv);
    o.ninCapacity = o.nin + 2;
    o.cond = std::pow(10.0, rng.integer(0, 8));
    o.diagonalH = rng.chance(0.3);
    Generated g = generateProblem(rng, o);
    Problem& p = g.problem;
    const VectorXd a = rng.normalVector(o.nv);
    if (t % 2 == 0) {
      // a^T z >= max over the box + gap, with every variable boxed.
      double maxOverBox = 0;
      for (int k = 0; k < o.nv; ++k) {
        if (p.lb[k] == -kInf) p.lb[k] = g.z0[k] - rng.uniform(0, 1);
        if (p.ub[k] == kInf) p.ub[k] = g.z0[k] + rng.uniform(0, 1);
        maxOverBox += std::max(a[k] * p.lb[k], a[k] * p.ub[k]);
      }
      p.Ain.row(o.nin) = -a.transpose();
      p.bin[o.nin] = -(maxOverBox + std::pow(10.0, rng.uniform(-4, 0)) * (1 + std::abs(maxOverBox)));
      p.nin = o.nin + 1;
    } else {
      const double beta = a.dot(g.z0), gap = std::pow(10.0, rng.uniform(-4, 0)) * (1 + std::abs(beta));
      p.Ain.row(o.nin) = a.transpose();
      p.bin[o.nin] = beta;
      p.Ain.row(o.nin + 1) = -a.transpose();
      p.bin[o.nin + 1] = -(beta + gap);
      p.nin = o.nin + 2;
    }
    Solver solver(o.nv, o.neq, o.ninCapacity);
    Result r = solver.makeResult();
    EXPECT_EQ(solver.solve(p, r), Status::Infeasible) << "problem " << t;
    expectFinite(r);
    ++count;
  }
  std::printf("[ infeasible ] %d random infeasible problems\n", count);
}

TEST(qpInvalid, NanInfAndSizesAreInvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto expectInvalid = [](const std::function<void(Problem&)>& spoil) {
    Small s;
    spoil(s.p);
    EXPECT_EQ(s.solve(), Status::InvalidInput);
    EXPECT_TRUE(s.r.z.isZero(0));
    EXPECT_TRUE(s.r.yBound.isZero(0));
    EXPECT_STRNE(s.r.detail, "");
    EXPECT_EQ(s.r.objective, 0);
  };
  expectInvalid([&](Problem& p) { p.H(0, 1) = p.H(1, 0) = nan; });
  expectInvalid([&](Problem& p) { p.H(2, 2) = kInf; });
  expectInvalid([&](Problem& p) { p.c[1] = nan; });
  expectInvalid([&](Problem& p) { p.c[1] = -kInf; });
  expectInvalid([&](Problem& p) { p.Aeq(1, 2) = nan; });
  expectInvalid([&](Problem& p) { p.beq[0] = kInf; });
  expectInvalid([&](Problem& p) { p.nin = 2; p.Ain(1, 0) = nan; });
  expectInvalid([&](Problem& p) { p.nin = 1; p.bin[0] = nan; });
  expectInvalid([&](Problem& p) { p.lb[0] = nan; });
  expectInvalid([&](Problem& p) { p.ub[2] = nan; });
  expectInvalid([&](Problem& p) { p.lb[0] = kInf; });
  expectInvalid([&](Problem& p) { p.ub[0] = -kInf; });
  expectInvalid([&](Problem& p) { p.H.resize(2, 2); p.H.setIdentity(); });
  expectInvalid([&](Problem& p) { p.c.resize(4); p.c.setZero(); });
  expectInvalid([&](Problem& p) { p.Aeq.resize(1, 3); p.Aeq.setZero(); });
  expectInvalid([&](Problem& p) { p.beq.resize(3); p.beq.setZero(); });
  expectInvalid([&](Problem& p) { p.lb.resize(2); p.lb.setZero(); });
  expectInvalid([&](Problem& p) { p.nin = 4; });
  expectInvalid([&](Problem& p) { p.nin = -1; });
  expectInvalid([&](Problem& p) { p.H(0, 1) = 0.5; });  // not symmetric
  expectInvalid([&](Problem& p) { p.H << 1, 1, 0, 1, 1, 0, 0, 0, 1; });  // semidefinite
  expectInvalid([&](Problem& p) { p.H(2, 2) = -1; });                    // indefinite
  expectInvalid([&](Problem& p) { p.H(2, 2) = 1e-15; });                 // cond above 1 / pdTol
}

TEST(qpInvalid, RowsPastNinAreIgnoredAndResultSizeIsChecked) {
  Small s;
  s.p.Ain.row(2).setConstant(std::numeric_limits<double>::quiet_NaN());
  s.p.nin = 1;
  s.p.Ain.row(0) << 1, 0, 0;
  s.p.bin[0] = -3;
  ASSERT_EQ(s.solve(), Status::Optimal);
  EXPECT_NEAR(s.r.z[0], -3, 1e-15);
  EXPECT_EQ(s.r.yIn[1], 0);
  Result wrong(2, 2, 3);
  EXPECT_EQ(s.solver.solve(s.p, wrong), Status::InvalidInput);
}

TEST(qpInvalid, SemidefiniteHessianRecoversAfterValidOne) {
  // A rejected H must not leave a stale factorisation behind.
  Small s;
  s.p.H(2, 2) = 0;
  EXPECT_EQ(s.solve(), Status::InvalidInput);
  s.p.H(2, 2) = 1;
  ASSERT_EQ(s.solve(), Status::Optimal);
  EXPECT_NEAR(s.r.z[2], -0.5, 1e-15);
}

TEST(qpMaxIterations, ResultIsTheMinimiserOnTheCurrentActiveSet) {
  Rng rng(5);
  GeneratorOptions o;
  o.nv = 30;
  o.neq = 5;
  o.nin = 40;
  o.activeFraction = 0.5;
  Generated g = generateProblem(rng, o);
  Settings settings;
  settings.maxIterations = 3;
  Solver solver(o.nv, o.neq, o.nin, settings);
  Result r = solver.makeResult();
  ASSERT_EQ(solver.solve(g.problem, r), Status::MaxIterations);
  EXPECT_EQ(r.iterations, 3);
  expectFinite(r);
  // Equalities hold; the multipliers are dual feasible and stationarity holds.
  const Kkt k = kktResiduals(g.problem, r);
  EXPECT_LE((g.problem.Aeq * r.z - g.problem.beq).lpNorm<Eigen::Infinity>(), 1e-9 * (1 + g.problem.beq.lpNorm<Eigen::Infinity>()));
  EXPECT_LE(k.stationarity, 1e-10);
  EXPECT_LE(k.dual, 1e-10);
  EXPECT_GT(k.primal, 1e-8);  // not yet feasible: some constraint is still violated
}

}  // namespace
}  // namespace trispace::qp::test
