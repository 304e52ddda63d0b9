#include "trispace/qp/linear_program.hpp"

namespace trispace {

LinearProgram::LinearProgram(int nv, int neq, int nin, double eps)
    : cost(Eigen::VectorXd::Zero(nv)),
      eps_(eps),
      solver_(nv, neq, nin),
      problem_(solver_.makeProblem()),
      result_(solver_.makeResult()) {
  problem_.H.setIdentity();
  problem_.nin = nin;
}

qp::Status LinearProgram::solve() noexcept {
  problem_.c = cost / eps_;
  return solver_.solve(problem_, result_, false);
}

}  // namespace trispace
