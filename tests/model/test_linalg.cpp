// The allocation-free Jacobi eigen-solver (model/linalg.hpp), cold and warm-started, against
// Eigen's SelfAdjointEigenSolver (tridiagonal QR), an independent method.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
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

}  // namespace
}  // namespace trispace
