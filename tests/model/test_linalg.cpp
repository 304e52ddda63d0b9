// The allocation-free Jacobi eigen-solver (model/linalg.hpp), cold and warm-started, against
// Eigen's SelfAdjointEigenSolver (tridiagonal QR), an independent method.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <limits>
#include <random>

#include "trispace/model/linalg.hpp"

namespace trispace {
namespace {

Eigen::MatrixXd randomSymmetric(std::mt19937& rng, int n, double spread) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd q = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return normal(rng); });
  q = Eigen::HouseholderQR<Eigen::MatrixXd>(q).householderQ();
  Eigen::VectorXd values(n);
  for (int i = 0; i < n; ++i) values[i] = std::pow(spread, normal(rng));
  return q * values.asDiagonal() * q.transpose();
}

void expectDecomposition(const Eigen::MatrixXd& a, const Eigen::VectorXd& values, const Eigen::MatrixXd& vectors) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> reference(a);
  const double scale = a.norm();
  const int n = static_cast<int>(a.rows());
  EXPECT_LT((values - reference.eigenvalues()).norm(), 1e-12 * scale);
  EXPECT_LT((vectors.transpose() * vectors - Eigen::MatrixXd::Identity(n, n)).norm(), 1e-12);
  EXPECT_LT((a * vectors - vectors * values.asDiagonal()).norm(), 1e-12 * scale);
  for (int i = 1; i < n; ++i) EXPECT_LE(values[i - 1], values[i]);
}

TEST(SymmetricEigen, ColdAgainstEigen) {
  std::mt19937 rng(41);
  for (int n : {1, 2, 3, 6, 12, 24})
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::MatrixXd a = randomSymmetric(rng, n, 10.0);
      Eigen::MatrixXd work = a, vectors(n, n);
      Eigen::VectorXd values(n);
      symmetricEigen(work, values, vectors);
      expectDecomposition(a, values, vectors);
    }
}

// Warm-started along a slowly moving sequence, as the controller does, and from a poor start.
TEST(SymmetricEigen, WarmAlongASequenceAndFromAnyStart) {
  std::mt19937 rng(42);
  std::normal_distribution<double> normal;
  for (int n : {2, 6, 12}) {
    Eigen::MatrixXd a = randomSymmetric(rng, n, 10.0), vectors(n, n), work(n, n), scratch(n, n);
    Eigen::VectorXd values(n);
    work = a;
    symmetricEigen(work, values, vectors);
    for (int step = 0; step < 200; ++step) {
      Eigen::MatrixXd d = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return 1e-3 * normal(rng); });
      a += d + d.transpose();
      work = a;
      symmetricEigenWarm(work, values, vectors, scratch);
      expectDecomposition(a, values, vectors);
    }
    // A start that is no rotation at all (not orthonormal, rank deficient) still gives the answer.
    vectors.setOnes();
    work = a;
    symmetricEigenWarm(work, values, vectors, scratch);
    expectDecomposition(a, values, vectors);
  }
}

// Repeated eigenvalues: any orthonormal basis of the eigenspace is right.
TEST(SymmetricEigen, RepeatedEigenvalues) {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(4, 4) * 3.0;
  Eigen::MatrixXd work = a, vectors(4, 4), scratch(4, 4);
  Eigen::VectorXd values(4);
  symmetricEigen(work, values, vectors);
  expectDecomposition(a, values, vectors);
  work = a;
  symmetricEigenWarm(work, values, vectors, scratch);
  expectDecomposition(a, values, vectors);
}

// The control step's M^-1 B (model/linalg.hpp, choleskySolveInPlace, and from the right on B^T,
// choleskySolveRightInPlace) from Eigen's factor:
// the residual M X - B, and Eigen's own solve, for sizes 1-30 and condition numbers to about 1e5, with
// NaN in the factor's strictly upper triangle, which must not be read.
TEST(CholeskySolve, SolvesFromTheLeftAndFromTheRight) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  for (int n : {1, 2, 3, 8, 14, 30}) {
    for (double spread : {1.0, 3.0, 10.0}) {
      const Eigen::MatrixXd m = randomSymmetric(rng, n, spread);  // positive eigenvalues spread^N(0,1)
      const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues();
      const double cond = eig.maxCoeff() / eig.minCoeff();
      const Eigen::LLT<Eigen::MatrixXd> llt(m);
      ASSERT_EQ(llt.info(), Eigen::Success);
      // The strictly upper triangle is not part of the factor: NaN there must not reach X.
      Eigen::MatrixXd packed = llt.matrixLLT();
      packed.triangularView<Eigen::StrictlyUpper>().setConstant(std::numeric_limits<double>::quiet_NaN());
      const Eigen::MatrixXd b = Eigen::MatrixXd::NullaryExpr(n, 14, [&] { return normal(rng); });
      Eigen::MatrixXd x = b;
      choleskySolveInPlace(packed, x);
      const Eigen::MatrixXd reference = llt.solve(b);
      EXPECT_LT((m * x - b).norm(), 1e-13 * cond * m.norm() * x.norm() + 1e-14) << n << " " << spread;
      EXPECT_LT((x - reference).norm(), 1e-12 * cond * reference.norm()) << n << " " << spread;
      Eigen::VectorXd v = b.col(3);
      choleskySolveInPlace(packed, v);
      EXPECT_EQ(v, x.col(3));
      // From the right, on B^T: X M = B^T, so X = (M^-1 B)^T.
      Eigen::MatrixXd xt = b.transpose();
      choleskySolveRightInPlace(packed, xt);
      EXPECT_LT((xt * m - b.transpose()).norm(), 1e-13 * cond * m.norm() * xt.norm() + 1e-14) << n << " " << spread;
      EXPECT_LT((xt.transpose() - reference).norm(), 1e-12 * cond * reference.norm()) << n << " " << spread;
    }
  }
}

}  // namespace
}  // namespace trispace
