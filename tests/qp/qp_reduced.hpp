#pragma once
// The box-only reduced form of a controller QP, for the peers that take bounds only (ALGLIB's
// QuickQP), when it has one: no inequality row in use, and either no equalities (the controller's
// own reduced QP over a, which it solves whenever the sizes favour it: the problem is then taken
// as it is) or the first neq variables free (the full QP's qdd, whose block of [M -B] is M), when
// z1 = A1^-1 (beq - A2 z2) eliminates them, leaving
//   min 1/2 y^T (T^T H T) y + (T^T (H t0 + c))^T y   s.t.  lb2 <= y <= ub2,
// with z = T y + t0, T = [-A1^-1 A2; I], t0 = [A1^-1 beq; 0]. Allocates (a benchmark's and
// test's helper, not the controller's path). Defined in qp_test_support.cpp.

#include <Eigen/LU>

#include "trispace/qp/qp.hpp"

namespace trispace::qp::test {

class BoxReducedQp {
 public:
  // False when the problem has no such form: inequality rows in use, a bound on an eliminated
  // variable, or A1 singular.
  bool make(const Problem& p);
  // The full problem's z from the reduced one's y.
  Eigen::VectorXd full(const Eigen::VectorXd& y) const;
  // The reduced y of a full z (its last variables).
  Eigen::VectorXd reducedOf(const Eigen::VectorXd& z) const { return z.tail(reduced.H.rows()); }

  Problem reduced;

 private:
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::MatrixXd T_;
  Eigen::VectorXd t0_;
};

}  // namespace trispace::qp::test
