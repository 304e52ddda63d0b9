#pragma once
// The workspace LPs solved by ALGLIB's LP solver (dual simplex), as an independent reference.
#include <optimization.h>

#include <Eigen/Core>
#include <limits>

namespace trispace::test {

// min c^T z s.t. Aeq z = beq, lb <= z <= ub, Ain z <= bin. Returns the optimum, or +inf when
// ALGLIB finds no feasible point.
inline double alglibLp(const Eigen::VectorXd& c, const Eigen::MatrixXd& Aeq, const Eigen::VectorXd& beq,
                       const Eigen::VectorXd& lb, const Eigen::VectorXd& ub, const Eigen::MatrixXd& Ain,
                       const Eigen::VectorXd& bin) {
  const int nv = static_cast<int>(c.size()), neq = static_cast<int>(Aeq.rows()), nin = static_cast<int>(Ain.rows());
  alglib::minlpstate state;
  alglib::minlpcreate(nv, state);
  alglib::real_1d_array ac, al, au, x;
  ac.setlength(nv);
  al.setlength(nv);
  au.setlength(nv);
  for (int i = 0; i < nv; ++i) {
    ac[i] = c[i];
    al[i] = std::isfinite(lb[i]) ? lb[i] : alglib::fp_neginf;
    au[i] = std::isfinite(ub[i]) ? ub[i] : alglib::fp_posinf;
  }
  alglib::minlpsetcost(state, ac);
  alglib::minlpsetbc(state, al, au);
  const int k = neq + nin;
  if (k > 0) {
    alglib::real_2d_array A;
    alglib::real_1d_array rl, ru;
    A.setlength(k, nv);
    rl.setlength(k);
    ru.setlength(k);
    for (int r = 0; r < k; ++r) {
      for (int i = 0; i < nv; ++i) A[r][i] = r < neq ? Aeq(r, i) : Ain(r - neq, i);
      rl[r] = r < neq ? beq[r] : alglib::fp_neginf;
      ru[r] = r < neq ? beq[r] : bin[r - neq];
    }
    alglib::minlpsetlc2dense(state, A, rl, ru, k);
  }
  alglib::minlpsetalgodss(state, 0.0);
  alglib::minlpoptimize(state);
  alglib::minlpreport rep;
  alglib::minlpresults(state, x, rep);
  if (rep.terminationtype <= 0) return std::numeric_limits<double>::infinity();
  double v = 0;
  for (int i = 0; i < nv; ++i) v += c[i] * x[i];
  return v;
}

// The capacity margin in the actuation itself: max t s.t. B a = G, a_min + t half <= a <= a_max - t half.
inline double alglibCapacityMargin(const Eigen::MatrixXd& B, const Eigen::VectorXd& G, const Eigen::VectorXd& aMin,
                                   const Eigen::VectorXd& aMax) {
  const int n = static_cast<int>(B.rows()), k = static_cast<int>(B.cols());
  const Eigen::VectorXd half = (aMax - aMin) / 2;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(k + 1), lb(k + 1), ub(k + 1), bin(2 * k);
  c[k] = -1;
  lb.head(k) = aMin;
  ub.head(k) = aMax;
  lb[k] = -1e3;
  ub[k] = 1;
  Eigen::MatrixXd Aeq = Eigen::MatrixXd::Zero(n, k + 1), Ain = Eigen::MatrixXd::Zero(2 * k, k + 1);
  Aeq.leftCols(k) = B;
  for (int i = 0; i < k; ++i) {
    Ain(2 * i, i) = -1, Ain(2 * i, k) = half[i], bin[2 * i] = -aMin[i];
    Ain(2 * i + 1, i) = 1, Ain(2 * i + 1, k) = half[i], bin[2 * i + 1] = aMax[i];
  }
  lb.head(k) = aMin - 1e3 * half;
  ub.head(k) = aMax + 1e3 * half;
  return -alglibLp(c, Aeq, G, lb, ub, Ain, bin);
}

// max t s.t. LM^T f = 0, t <= f_i <= 1.
inline double alglibTensionFactor(const Eigen::MatrixXd& LM) {
  const int m = static_cast<int>(LM.rows()), nm = static_cast<int>(LM.cols());
  Eigen::VectorXd c = Eigen::VectorXd::Zero(m + 1), lb = Eigen::VectorXd::Zero(m + 1), ub = Eigen::VectorXd::Ones(m + 1);
  c[m] = -1;
  Eigen::MatrixXd Aeq = Eigen::MatrixXd::Zero(nm, m + 1), Ain = Eigen::MatrixXd::Zero(m, m + 1);
  Aeq.leftCols(m) = LM.transpose();
  for (int i = 0; i < m; ++i) Ain(i, i) = -1, Ain(i, m) = 1;
  return -alglibLp(c, Aeq, Eigen::VectorXd::Zero(nm), lb, ub, Ain, Eigen::VectorXd::Zero(m));
}

}  // namespace trispace::test
