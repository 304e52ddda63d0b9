// The qp tests' generators and KKT checker (qp_test_support.hpp), and the box-only reduction
// (qp_reduced.hpp): compiled once for test_qp and bench_qp.
#include "qp_test_support.hpp"

#include <Eigen/Dense>

#include "qp_reduced.hpp"

namespace trispace::qp::test {

MatrixXd randomHessian(Rng& rng, int n, double cond, bool diagonal) {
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

Generated generateProblem(Rng& rng, const GeneratorOptions& o) {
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

Kkt kktResiduals(const Problem& p, const Result& r) {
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

ControllerSequence::ControllerSequence(const ControllerShape& shape, uint64_t seed, double alpha, double beta)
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

void ControllerSequence::fill(int k, Problem& p) const {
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

double objectiveOf(const Problem& p, const VectorXd& z) { return 0.5 * z.dot(p.H * z) + p.c.dot(z); }

bool BoxReducedQp::make(const Problem& p) {
  const int neq = static_cast<int>(p.Aeq.rows()), nv = static_cast<int>(p.H.rows()), nr = nv - neq;
  if (p.nin > 0) return false;
  if (neq == 0) {
    reduced = p;
    T_ = Eigen::MatrixXd::Identity(nv, nv);
    t0_ = Eigen::VectorXd::Zero(nv);
    return true;
  }
  for (int j = 0; j < neq; ++j)
    if (std::isfinite(p.lb[j]) || std::isfinite(p.ub[j])) return false;
  lu_.compute(p.Aeq.leftCols(neq));
  if (lu_.rcond() < 1e-12) return false;
  T_.resize(nv, nr);
  T_.topRows(neq) = -lu_.solve(p.Aeq.rightCols(nr));
  T_.bottomRows(nr).setIdentity();
  t0_ = Eigen::VectorXd::Zero(nv);
  t0_.head(neq) = lu_.solve(p.beq);
  reduced = Problem(nr, 0, 0);
  reduced.H = T_.transpose() * p.H * T_;
  reduced.H = 0.5 * (reduced.H + reduced.H.transpose());
  reduced.c = T_.transpose() * (p.H * t0_ + p.c);
  reduced.lb = p.lb.tail(nr);
  reduced.ub = p.ub.tail(nr);
  return true;
}

Eigen::VectorXd BoxReducedQp::full(const Eigen::VectorXd& y) const { return T_ * y + t0_; }

}  // namespace trispace::qp::test
