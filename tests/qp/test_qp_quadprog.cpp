// The same solutions as quadprog's qpgen2 (Turlach's Fortran Goldfarb-Idnani, Debian
// r-cran-quadprog): an independent implementation of the same method, on controller-shaped
// sequences (BMArm, SpiderArm, and a problem the size of the 8S neck's) and on random problems.
// Strictly convex problems have one minimiser, so z itself must agree, not only the objective.
// Built with quadprog only (CMake finds or skips it).

#include <gtest/gtest.h>

#include <cstdio>

#include "qp_test_support.hpp"

#ifdef TRISPACE_HAVE_QUADPROG
#include "qp_quadprog.hpp"
#endif

namespace trispace::qp::test {
namespace {

#ifdef TRISPACE_HAVE_QUADPROG

constexpr double kObjectiveTol = 1e-9;  // |f - f_quadprog| / max(1, |f|)
constexpr double kZTol = 1e-8;          // ||z - z_quadprog||_inf / max(1, ||z||_inf)

struct Agreement {
  double objective = 0, z = 0;
  int problems = 0;
};

void expectAgree(const Problem& p, Solver& solver, Result& r, Agreement& worst, const std::string& what) {
  ASSERT_EQ(solver.solve(p, r), Status::Optimal) << what << ": " << r.detail;
  QuadprogQp quadprog(p.H.rows(), p.Aeq.rows(), p.Ain.rows());
  quadprog.load(p);
  ASSERT_EQ(quadprog.solve(), 0) << what << ": qpgen2 failed";
  // qpgen2's own crval is updated along its iterations (off by up to ~1e-8 relative): the
  // objective is taken at its z.
  const double f = objectiveOf(p, quadprog.z());
  const double relF = std::abs(f - r.objective) / std::max(1.0, std::abs(r.objective));
  const double relZ = (quadprog.z() - r.z).lpNorm<Eigen::Infinity>() / std::max(1.0, r.z.lpNorm<Eigen::Infinity>());
  EXPECT_LE(relF, kObjectiveTol) << what << ": ours " << r.objective << ", quadprog " << f;
  EXPECT_LE(relZ, kZTol) << what;
  worst.objective = std::max(worst.objective, relF);
  worst.z = std::max(worst.z, relZ);
  ++worst.problems;
}

TEST(qpQuadprog, SameSolutionsOnControllerShapedSequences) {
  constexpr ControllerShape kNeckSized{"Neck-sized", 24, 76, 0, 3};
  for (const ControllerShape* shape : {&kBMArm, &kSpiderArm, &kNeckSized}) {
    ControllerSequence sequence(*shape, 7);
    Problem p = makeControllerProblem(*shape);
    Solver solver(shape->nv(), shape->n, shape->ninMax);
    Result r = solver.makeResult();
    Agreement worst;
    for (int k = 0; k < 4000; k += 40) {
      sequence.fill(k, p);
      expectAgree(p, solver, r, worst, std::string(shape->name) + " step " + std::to_string(k));
    }
    std::printf("[ quadprog ] %-10s %d problems: worst relative objective difference %.1e, z %.1e\n", shape->name,
                worst.problems, worst.objective, worst.z);
  }
}

TEST(qpQuadprog, SameSolutionsOnRandomProblems) {
  // qpgen2 refuses linearly dependent active constraints ("inconsistent"), so none here: no
  // redundant rows, no fixed variables (lb = ub gives two opposite columns), and no constraint
  // made active at a known optimum (the degenerate vertices of knownOptimum).
  Rng rng(515);
  Agreement worst;
  for (int t = 0; t < 300; ++t) {
    GeneratorOptions o;
    o.nv = rng.integer(1, 40);
    o.neq = rng.integer(0, o.nv / 2);
    o.nin = rng.integer(0, o.nv);
    o.cond = std::pow(10.0, rng.uniform(0, 6));
    o.diagonalH = rng.chance(0.3);
    o.redundantFraction = 0.0;
    o.fixedFraction = 0.0;
    o.activeFraction = 0.0;
    const Generated g = generateProblem(rng, o);
    Solver solver(o.nv, o.neq, o.nin);
    Result r = solver.makeResult();
    expectAgree(g.problem, solver, r, worst, "problem " + std::to_string(t));
  }
  std::printf("[ quadprog ] %d random problems: worst relative objective difference %.1e, z %.1e\n",
              worst.problems, worst.objective, worst.z);
}

#else

TEST(qpQuadprog, SkippedWithoutQuadprog) {
  GTEST_SKIP() << "quadprog not found at configure time (Debian: r-cran-quadprog)";
}

#endif

}  // namespace
}  // namespace trispace::qp::test
