#pragma once
// Random QP generators that are feasible by construction, and a KKT checker, for the qp tests.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "trispace/qp/qp.hpp"

namespace trispace::qp::test {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Rng {
  std::mt19937_64 engine;
  explicit Rng(uint64_t seed) : engine(seed) {}
  double uniform(double a = 0, double b = 1) { return std::uniform_real_distribution<double>(a, b)(engine); }
  double normal() { return std::normal_distribution<double>(0, 1)(engine); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(engine); }
  bool chance(double p) { return uniform() < p; }
  VectorXd normalVector(int n) {
    VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = normal();
    return v;
  }
  MatrixXd normalMatrix(int r, int c) {
    MatrixXd m(r, c);
    for (int j = 0; j < c; ++j)
      for (int i = 0; i < r; ++i) m(i, j) = normal();
    return m;
  }
};

// Symmetric positive definite, eigenvalues log-spaced over [scale / cond, scale], so cond(H) is
// `cond` exactly (up to rounding). Diagonal, or rotated by a random orthogonal matrix.
inline MatrixXd randomHessian(Rng& rng, int n, double cond, bool diagonal) {
  VectorXd lambda(n);
  const double scale = std::pow(10.0, rng.uniform(-1, 2));
  for (int i = 0; i < n; ++i)
    lambda[i] = scale * std::pow(cond, n == 1 ? 0.0 : -double(i) / (n - 1));
  std::shuffle(lambda.data(), lambda.data() + n, rng.engine);
  if (diagonal) return lambda.asDiagonal();
  const MatrixXd Q = rng.normalMatrix(n, n).householderQr().householderQ();
  MatrixXd H = Q * lambda.asDiagonal() * Q.transpose();
  return 0.5 * (H + H.transpose());
}

struct GeneratorOptions {
  int nv = 10;
  int neq = 3;           // rows of Aeq (some may be redundant)
  int nin = 3;           // inequality rows
  int ninCapacity = -1;  // -1: nin
  double cond = 1e2;
  bool diagonalH = false;
  double redundantFraction = 0.2;  // rows (equalities, inequalities) that duplicate others
  double activeFraction = 0.3;     // constraints with zero slack at z0
  double fixedFraction = 0.1;      // variables with lb = ub
  bool knownOptimum = false;       // c makes z0 the optimum with some zero multipliers
};

struct Generated {
  Problem problem;
  VectorXd z0;  // a feasible point; the optimum when knownOptimum
};

// A random problem that z0 satisfies: every right-hand side is computed from z0.
inline Generated generateProblem(Rng& rng, const GeneratorOptions& o) {
  const int n = o.nv;
  const int cap = o.ninCapacity < 0 ? o.nin : o.ninCapacity;
  Generated g{Problem(n, o.neq, cap), VectorXd()};
  Problem& p = g.problem;
  p.nin = o.nin;
  g.z0 = rng.normalVector(n) * std::pow(10.0, rng.uniform(-1, 1));
  const VectorXd& z0 = g.z0;
  p.H = randomHessian(rng, n, o.cond, o.diagonalH);

  auto fillRows = [&](MatrixXd& A, int rows) {
    for (int i = 0; i < rows; ++i) {
      if (i > 0 && rng.chance(o.redundantFraction)) {
        // A scaled copy or a combination of earlier rows: degenerate and redundant constraints.
        const int j = rng.integer(0, i - 1);
        if (rng.chance(0.5)) A.row(i) = A.row(j) * rng.uniform(0.5, 2);
        else A.row(i) = A.row(j) + A.row(rng.integer(0, i - 1)) * rng.uniform(-1, 1);
      } else if (rng.chance(0.1)) {
        A.row(i).setZero();  // a row on one variable: looks like a bound
        A(i, rng.integer(0, n - 1)) = rng.chance(0.5) ? 1.0 : -2.0;
      } else {
        A.row(i) = rng.normalVector(n).transpose();
      }
    }
  };
  fillRows(p.Aeq, o.neq);
  p.beq = p.Aeq * z0;
  fillRows(p.Ain, o.nin);
  for (int i = 0; i < o.nin; ++i) {
    const double s = rng.chance(o.activeFraction) ? 0.0 : rng.uniform(0, 1);
    p.bin[i] = p.Ain.row(i).dot(z0) + s;
  }
  for (int k = 0; k < n; ++k) {
    const double kind = rng.uniform();
    auto gap = [&]() { return rng.chance(o.activeFraction) ? 0.0 : rng.uniform(0, 1); };
    if (kind < o.fixedFraction) {
      p.lb[k] = p.ub[k] = z0[k];
    } else if (kind < 0.25) {
      // free
    } else if (kind < 0.45) {
      p.lb[k] = z0[k] - gap();
    } else if (kind < 0.65) {
      p.ub[k] = z0[k] + gap();
    } else {
      p.lb[k] = z0[k] - gap();
      p.ub[k] = z0[k] + gap();
    }
  }

  if (o.knownOptimum) {
    // c = -H z0 - Aeq^T yEq - yB - Ain^T yIn with multipliers of the right signs on constraints
    // active at z0 (some of them zero: degenerate), so z0 is the unique optimum.
    VectorXd yEq = rng.normalVector(o.neq), yB = VectorXd::Zero(n), yIn = VectorXd::Zero(cap);
    for (int k = 0; k < n; ++k) {
      const double mag = rng.chance(0.3) ? 0.0 : rng.uniform(0, 2);
      if (p.lb[k] == p.ub[k]) yB[k] = rng.normal();
      else if (p.lb[k] == z0[k]) yB[k] = -mag;
      else if (p.ub[k] == z0[k]) yB[k] = mag;
    }
    for (int i = 0; i < o.nin; ++i)
      if (p.bin[i] == p.Ain.row(i).dot(z0)) yIn[i] = rng.chance(0.3) ? 0.0 : rng.uniform(0, 2);
    p.c = -p.H * z0 - p.Aeq.transpose() * yEq - yB - p.Ain.topRows(o.nin).transpose() * yIn.head(o.nin);
  } else {
    // The unconstrained minimiser far from z0, so that many constraints become active.
    const VectorXd target = z0 + rng.normalVector(n) * std::pow(10.0, rng.uniform(-1, 1.5));
    p.c = -p.H * target;
  }
  return g;
}

// KKT residuals, each already divided by its scale (so each is compared with the tolerance):
//   stationarity  ||H z + c + Aeq^T yEq + yB + Ain^T yIn||_inf / S,
//                 S = max(1, ||H z||, ||c||, ||Aeq^T yEq||, ||yB||, ||Ain^T yIn||)  (inf-norms)
//   primal        per row a_i z (=, <=) b_i: violation / max(1, |b_i|, sum_j |a_ij z_j|);
//                 per bound: violation / max(1, |bound|)
//   dual          sign violation of yIn_i, or of yB_k against the bound it belongs to (an infinite
//                 bound must have no multiplier) / Y, Y = max(1, ||yB||, ||yIn||)
//   complementarity  |y_i| * |slack_i| / (Y * rowScale_i)
struct Kkt {
  double stationarity = 0, primal = 0, dual = 0, complementarity = 0;
  double worst() const { return std::max({stationarity, primal, dual, complementarity}); }
};

inline Kkt kktResiduals(const Problem& p, const Result& r) {
  Kkt k;
  const VectorXd& z = r.z;
  const int nin = p.nin;
  const MatrixXd Ain = p.Ain.topRows(nin);
  const VectorXd yIn = r.yIn.head(nin);
  const VectorXd Hz = p.H * z, AeqY = p.Aeq.transpose() * r.yEq, AinY = Ain.transpose() * yIn;
  const double S = std::max({1.0, Hz.lpNorm<Eigen::Infinity>(), p.c.lpNorm<Eigen::Infinity>(),
                             AeqY.lpNorm<Eigen::Infinity>(), r.yBound.lpNorm<Eigen::Infinity>(),
                             AinY.lpNorm<Eigen::Infinity>()});
  k.stationarity = (Hz + p.c + AeqY + r.yBound + AinY).lpNorm<Eigen::Infinity>() / S;
  const double Y = std::max({1.0, r.yBound.lpNorm<Eigen::Infinity>(), yIn.lpNorm<Eigen::Infinity>()});
  for (int i = 0; i < p.Aeq.rows(); ++i) {
    const double scale = std::max({1.0, std::abs(p.beq[i]), p.Aeq.row(i).cwiseAbs().dot(z.cwiseAbs())});
    k.primal = std::max(k.primal, std::abs(p.Aeq.row(i).dot(z) - p.beq[i]) / scale);
  }
  for (int i = 0; i < nin; ++i) {
    const double scale = std::max({1.0, std::abs(p.bin[i]), Ain.row(i).cwiseAbs().dot(z.cwiseAbs())});
    const double slack = p.bin[i] - Ain.row(i).dot(z);
    k.primal = std::max(k.primal, -slack / scale);
    k.dual = std::max(k.dual, -yIn[i] / Y);
    k.complementarity = std::max(k.complementarity, std::abs(yIn[i]) * std::abs(slack) / (Y * scale));
  }
  for (int j = 0; j < z.size(); ++j) {
    const double lo = p.lb[j], hi = p.ub[j], y = r.yBound[j];
    if (lo > -kInf) k.primal = std::max(k.primal, (lo - z[j]) / std::max(1.0, std::abs(lo)));
    if (hi < kInf) k.primal = std::max(k.primal, (z[j] - hi) / std::max(1.0, std::abs(hi)));
    if (y > 0) {  // belongs to the upper bound
      if (hi == kInf) k.dual = std::max(k.dual, y / Y);
      else k.complementarity = std::max(k.complementarity, y * std::abs(hi - z[j]) / (Y * std::max(1.0, std::abs(hi))));
    } else if (y < 0) {  // belongs to the lower bound
      if (lo == -kInf) k.dual = std::max(k.dual, -y / Y);
      else k.complementarity = std::max(k.complementarity, -y * std::abs(z[j] - lo) / (Y * std::max(1.0, std::abs(lo))));
    }
  }
  return k;
}

// Problems shaped like the reactive controller's (paper, eq. (25)): z = [qdd (n); a (m + p)],
// H = blockdiag(2 (1 + beta) I, 2 alpha W_a), equalities [M  -B] z = -(C + G) with M SPD, bounds
// f_min <= f <= f_max on the cable forces and |tau| <= tau_max on the joint efforts, qdd free,
// and up to ninMax hard rows h^T qdd <= b_h that come and go. Everything varies smoothly with
// the step k (1 kHz), so consecutive problems are close, as in the control loop.
struct ControllerShape {
  const char* name;
  int n, m, p, ninMax;
  int nv() const { return n + m + p; }
};
inline constexpr ControllerShape kBMArm{"BMArm", 4, 6, 0, 0};
inline constexpr ControllerShape kSpiderArm{"SpiderArm", 12, 8, 6, 3};

class ControllerSequence {
 public:
  ControllerSequence(const ControllerShape& shape, uint64_t seed, double alpha = 1e-6, double beta = 0.01)
      : s_(shape), rng_(seed), alpha_(alpha), beta_(beta) {
    const int n = s_.n, na = s_.m + s_.p;
    const MatrixXd A = rng_.normalMatrix(n, n);
    M0_ = A * A.transpose() * 0.1 + MatrixXd::Identity(n, n);
    M1_ = rng_.normalMatrix(n, n) * 0.05;
    M1_ = 0.5 * (M1_ + M1_.transpose());
    B0_ = rng_.normalMatrix(n, na) * 0.2;
    B1_ = rng_.normalMatrix(n, na) * 0.02;
    w0_ = rng_.normalVector(n) * 5;
    w1_ = rng_.normalVector(n) * 2;
    ref0_ = rng_.normalVector(n) * 2;
    ref1_ = rng_.normalVector(n) * 2;
    h_ = rng_.normalMatrix(std::max(1, s_.ninMax), n);
    Wa_ = VectorXd::Ones(na) + rng_.normalVector(na).cwiseAbs() * 0.5;
    phase_ = rng_.uniform(0, 6.28);
  }
  const ControllerShape& shape() const { return s_; }

  // Fills p (sized nv, n equalities, ninMax capacity) with the problem of step k.
  void fill(int k, Problem& p) const {
    const int n = s_.n, m = s_.m, na = s_.m + s_.p;
    const double t = 1e-3 * k + phase_;
    const double sn = std::sin(t), cs = std::cos(0.7 * t);
    p.H.setZero();
    p.H.diagonal().head(n).setConstant(2 * (1 + beta_));
    p.H.diagonal().tail(na) = 2 * alpha_ * Wa_;
    const MatrixXd M = M0_ + sn * M1_;
    const MatrixXd B = B0_ + cs * B1_;
    p.Aeq.leftCols(n) = M;
    p.Aeq.rightCols(na) = -B;
    p.beq = -(w0_ + sn * w1_);
    const VectorXd qddRef = ref0_ * std::sin(2 * t) + ref1_ * cs;
    p.c.setZero();
    p.c.head(n) = -2 * (1 + beta_) * qddRef;
    for (int j = 0; j < na; ++j) {
      if (j < m) p.lb[n + j] = 1.0, p.ub[n + j] = 60.0;
      else p.lb[n + j] = -20.0, p.ub[n + j] = 20.0;
    }
    // Hard rows: active near the reference, feasible at z0 = [qdd0; a0] with a0 mid-box.
    p.nin = s_.ninMax == 0 ? 0 : int(std::floor((s_.ninMax + 1) * 0.5 * (1 + std::sin(0.9 * t)) - 1e-9));
    if (p.nin > 0) {
      VectorXd a0(na);
      for (int j = 0; j < na; ++j) a0[j] = 0.5 * (p.lb[n + j] + p.ub[n + j]);
      const VectorXd qdd0 = M.ldlt().solve(B * a0 + p.beq);
      for (int i = 0; i < p.nin; ++i) {
        p.Ain.row(i).setZero();
        p.Ain.row(i).head(n) = h_.row(i);
        p.bin[i] = std::max(h_.row(i).dot(qdd0), h_.row(i).dot(qddRef) - 0.5);
      }
    }
  }

 private:
  ControllerShape s_;
  Rng rng_;
  double alpha_, beta_;
  MatrixXd M0_, M1_, B0_, B1_, h_;
  VectorXd w0_, w1_, ref0_, ref1_, Wa_;
  double phase_;
};

inline Problem makeControllerProblem(const ControllerShape& s) {
  return Problem(s.nv(), s.n, s.ninMax);
}

inline double objectiveOf(const Problem& p, const VectorXd& z) { return 0.5 * z.dot(p.H * z) + p.c.dot(z); }

}  // namespace trispace::qp::test
