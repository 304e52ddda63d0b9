#pragma once
// quadprog's qpgen2 (Turlach's Fortran Goldfarb-Idnani dual active-set solver, Debian
// r-cran-quadprog) on a trispace::qp::Problem: the reference implementation of the method our
// solver uses, for the tests and benchmarks. Built only when CMake finds it
// (TRISPACE_HAVE_QUADPROG).
//
// qpgen2 solves  min -dvec^T z + 1/2 z^T Dmat z  s.t.  Amat^T z >= bvec, the first meq columns as
// equalities (the interface of R's quadprog::solve.QP). It overwrites Dmat (with R^-1, D = R^T R)
// and dvec, so every solve needs its inputs loaded again: load() does that outside a timed region,
// solve() is only the call. It has no warm start.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>

#include "trispace/qp/qp.hpp"

extern "C" void qpgen2_(double* dmat, double* dvec, const int* fddmat, const int* n, double* sol, double* lagr,
                        double* crval, double* amat, double* bvec, const int* fdamat, const int* q, const int* meq,
                        int* iact, int* nact, int* iter, double* work, int* ierr);

namespace trispace::qp::test {

class QuadprogQp {
 public:
  QuadprogQp(int nv, int neq, int ninCapacity) : nv_(nv), neq_(neq) {
    const int qMax = neq + 2 * nv + ninCapacity;
    D_.resize(nv, nv);
    d_.resize(nv);
    A_.resize(nv, qMax);
    b_.resize(qMax);
    z_.resize(nv);
    lagr_.resize(qMax);
    iact_.resize(qMax);
    const int r = std::min(nv, qMax);
    work_.resize(2 * nv + r * (r + 5) / 2 + 2 * qMax + 1);
  }

  // R^-1 for H = R^T R (R upper triangular): what qpgen2 takes instead of H when told that H is
  // factorised, so a caller that keeps H can factorise it once, as our solver does.
  static Eigen::MatrixXd inverseFactor(const Eigen::MatrixXd& H) {
    const Eigen::MatrixXd R = H.llt().matrixU();
    return R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(H.rows(), H.cols()));
  }

  // Dmat = H (or R^-1 from inverseFactor(H) when given), dvec = -c; the constraint columns:
  // equalities, the finite lower bounds (e_k), the finite upper bounds (-e_k), then the inequality
  // rows (-a_i): bounds are plain constraints here.
  void load(const Problem& p, const Eigen::MatrixXd* rInverse = nullptr) {
    D_ = rInverse ? *rInverse : p.H;
    d_ = -p.c;
    int q = 0;
    auto column = [&](double rhs) {
      b_[q] = rhs;
      A_.col(q).setZero();
      return A_.col(q++);
    };
    for (int i = 0; i < neq_; ++i) column(p.beq[i]) = p.Aeq.row(i).transpose();
    for (int k = 0; k < nv_; ++k)
      if (std::isfinite(p.lb[k])) column(p.lb[k])[k] = 1.0;
    for (int k = 0; k < nv_; ++k)
      if (std::isfinite(p.ub[k])) column(-p.ub[k])[k] = -1.0;
    for (int i = 0; i < p.nin; ++i) column(-p.bin[i]) = -p.Ain.row(i).transpose();
    q_ = q;
    work_.setZero();
    ierr_ = rInverse ? 1 : 0;  // on entry: whether Dmat holds R^-1 or D itself
  }

  // qpgen2 on what load() set up. Returns its ierr: 0 solved, 1 constraints inconsistent,
  // 2 D not positive definite.
  int solve() {
    qpgen2_(D_.data(), d_.data(), &nv_, &nv_, z_.data(), lagr_.data(), &objective_, A_.data(), b_.data(), &nv_, &q_,
            &neq_, iact_.data(), &nact_, iter_, work_.data(), &ierr_);
    return ierr_;
  }

  const Eigen::VectorXd& z() const { return z_; }
  double objective() const { return objective_; }  // 1/2 z^T H z + c^T z
  int iterations() const { return iter_[0]; }      // solve.QP's iterations[1]: its iterations
  int constraints() const { return q_; }

 private:
  int nv_, neq_, q_ = 0, nact_ = 0, ierr_ = 0;
  int iter_[2] = {0, 0};
  double objective_ = 0.0;
  Eigen::MatrixXd D_, A_;
  Eigen::VectorXd d_, b_, z_, lagr_, work_;
  Eigen::VectorXi iact_;
};

}  // namespace trispace::qp::test
