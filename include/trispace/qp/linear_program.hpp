#pragma once
// A small dense linear program solved exactly by the project's QP solver:
//
//   minimise c^T z  subject to  Aeq z = beq,  lb <= z <= ub,  Ain z <= bin
//
// is solved as  minimise 1/2 z^T z + (1/eps) c^T z  over the same set. For every eps below a
// threshold that depends only on the problem, the minimiser of the regularised problem is an
// exact solution of the LP (the one of least 2-norm: Mangasarian, "Normal solutions of linear
// programs", 1984), so no tolerance is traded for the QP's speed and reliability. It lives with
// the QP solver because it knows nothing of robots: the workspace conditions and control's
// 1-norm and infinity-norm tension distributions both use it. Their LPs are scaled so that their solutions are of order 1, where eps = 1e-7 is far
// below that threshold (tests/workspace checks the optimum against ALGLIB on random problems).
// Sized once; solve() allocates nothing and never throws.

#include "trispace/qp/qp.hpp"

namespace trispace {

class LinearProgram {
 public:
  LinearProgram(int nv, int neq, int nin, double eps = 1e-7);

  // Fill these (c is the LP cost); problem().H and problem().c are managed here.
  Eigen::VectorXd cost;
  qp::Problem& problem() { return problem_; }

  // Optimal, Infeasible (no feasible z), MaxIterations or InvalidInput.
  qp::Status solve() noexcept;
  const Eigen::VectorXd& z() const { return result_.z; }
  double objective() const { return cost.dot(result_.z); }

 private:
  double eps_;
  qp::Solver solver_;
  qp::Problem problem_;
  qp::Result result_;
};

}  // namespace trispace
