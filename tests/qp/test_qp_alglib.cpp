// The same optimal objective as ALGLIB's minqp, an independent solver, on random problems.
// ALGLIB's BLEIC (an active-set method, run with epsx = 1e-12) is its most accurate mode here;
// on the few problems it refuses (it reports rank-deficient equalities as inconsistent) its
// dense interior-point method (eps = 1e-12) is used instead.

#include <gtest/gtest.h>

#include <cstdio>

#include "qp_alglib.hpp"
#include "qp_test_support.hpp"

namespace trispace::qp::test {
namespace {

TEST(qpAlglib, SameOptimalObjectiveAsAlglib) {
  constexpr int kProblems = 600;
  constexpr double kTol = 1e-7;  // |f - f_alglib| / max(1, |f|)
  Rng rng(4242);
  double worst = 0;
  int viaIpm = 0;
  for (int t = 0; t < kProblems; ++t) {
    GeneratorOptions o;
    o.nv = rng.integer(1, 40);
    o.neq = rng.integer(0, o.nv / 2);
    o.nin = rng.integer(0, 2 * o.nv);
    o.cond = std::pow(10.0, rng.uniform(0, 8));
    o.diagonalH = rng.chance(0.3);
    o.redundantFraction = rng.chance(0.5) ? 0.0 : 0.2;
    o.knownOptimum = rng.chance(0.4);
    const Generated g = generateProblem(rng, o);
    Solver solver(o.nv, o.neq, o.nin);
    Result r = solver.makeResult();
    ASSERT_EQ(solver.solve(g.problem, r), Status::Optimal) << "problem " << t << ": " << r.detail;

    Eigen::VectorXd za;
    AlglibQp bleic(o.nv, o.neq, o.nin, AlglibAlgo::Bleic, 1e-12);
    if (bleic.solve(g.problem, za) <= 0) {
      AlglibQp ipm(o.nv, o.neq, o.nin, AlglibAlgo::DenseIpm, 1e-12);
      ASSERT_GT(ipm.solve(g.problem, za), 0) << "ALGLIB failed on problem " << t;
      ++viaIpm;
    }
    const double fa = objectiveOf(g.problem, za);
    const double rel = std::abs(fa - r.objective) / std::max(1.0, std::abs(r.objective));
    EXPECT_LE(rel, kTol) << "problem " << t << " (nv " << o.nv << ", cond " << o.cond
                         << "): ours " << r.objective << ", ALGLIB " << fa;
    worst = std::max(worst, rel);
  }
  std::printf("[ alglib ] %d problems (%d via ALGLIB's dense IPM), worst relative objective "
              "difference %.2e\n", kProblems, viaIpm, worst);
}

}  // namespace
}  // namespace trispace::qp::test
