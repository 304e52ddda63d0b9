#include "trispace/control/tension_distribution.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "trispace/model/linalg.hpp"

namespace trispace {

namespace {

constexpr DistributionMethod kMethods[] = {DistributionMethod::MinTwoNorm,      DistributionMethod::MinOneNorm,
                                           DistributionMethod::MinInfinityNorm, DistributionMethod::ClosedForm,
                                           DistributionMethod::ImprovedClosedForm, DistributionMethod::Puncture};

DistributionStatus fromQp(qp::Status s) {
  switch (s) {
    case qp::Status::Optimal: return DistributionStatus::Optimal;
    case qp::Status::Infeasible: return DistributionStatus::Infeasible;
    case qp::Status::MaxIterations: return DistributionStatus::MaxIterations;
    case qp::Status::InvalidInput: return DistributionStatus::InvalidInput;
  }
  return DistributionStatus::InvalidInput;
}

// Whether a is within [lo, hi] to round-off (relative 1e-9).
bool withinBounds(const VecX& a, const VecX& lo, const VecX& hi) {
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (a[i] < lo[i] - 1e-9 * std::max(1.0, std::abs(lo[i])) || a[i] > hi[i] + 1e-9 * std::max(1.0, std::abs(hi[i])))
      return false;
  return true;
}

// min ||a||_2 over W a = w and the bounds: the QP 1/2 a^T a, warm-started along a trajectory.
class MinTwoNorm final : public TensionDistribution {
 public:
  MinTwoNorm(int rows, const VecX& lo, const VecX& hi)
      : TensionDistribution(rows, lo, hi),
        solver_(cols_, rows, 0),
        problem_(solver_.makeProblem()),
        result_(solver_.makeResult()) {
    problem_.H.setIdentity();
    problem_.lb = aMin_;
    problem_.ub = aMax_;
  }
  DistributionMethod method() const noexcept override { return DistributionMethod::MinTwoNorm; }
  void reset() noexcept override { warm_ = false; }
  DistributionStatus solve(const MatX& W, const VecX& w, VecX& a) noexcept override {
    if (!validInput(W, w, a)) return DistributionStatus::InvalidInput;
    problem_.Aeq = W;
    problem_.beq = w;
    const qp::Status s = solver_.solve(problem_, result_, warm_);
    warm_ = s == qp::Status::Optimal;
    a = result_.z;
    if (warm_) a = a.cwiseMax(aMin_).cwiseMin(aMax_);
    return fromQp(s);
  }

 private:
  qp::Solver solver_;
  qp::Problem problem_;
  qp::Result result_;
  bool warm_ = false;
};

// The two LPs, over z = [y; t] with y = a / s: the scale s = max(1, |bounds|) puts y in [-1, 1],
// where LinearProgram's regularisation eps = 1e-7 is exact (qp/linear_program.hpp).
class NormLp : public TensionDistribution {
 protected:
  NormLp(int rows, const VecX& lo, const VecX& hi, int extra, int inequalities)
      : TensionDistribution(rows, lo, hi),
        scale_(std::max({1.0, lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()})),
        lp_(cols_ + extra, rows, inequalities) {
    qp::Problem& p = lp_.problem();
    p.lb.head(cols_) = aMin_ / scale_;
    p.ub.head(cols_) = aMax_ / scale_;
    p.Aeq.setZero();
    p.Ain.setZero();
    p.bin.setZero();
    lp_.cost.setZero();
  }

 public:
  DistributionStatus solve(const MatX& W, const VecX& w, VecX& a) noexcept override {
    if (!validInput(W, w, a)) return DistributionStatus::InvalidInput;
    qp::Problem& p = lp_.problem();
    p.Aeq.leftCols(cols_) = W;
    p.beq = w / scale_;
    const qp::Status s = lp_.solve();
    a = scale_ * lp_.z().head(cols_);
    if (s == qp::Status::Optimal) a = a.cwiseMax(aMin_).cwiseMin(aMax_);
    return fromQp(s);
  }

 protected:
  double scale_;
  LinearProgram lp_;
};

// min sum |a_i|: an entry of fixed sign costs +-y_i; one whose bounds straddle 0 gets t_j >= |y_i|
// (two rows) and costs t_j.
class MinOneNorm final : public NormLp {
 public:
  MinOneNorm(int rows, const VecX& lo, const VecX& hi)
      : NormLp(rows, lo, hi, straddling(lo, hi), 2 * straddling(lo, hi)) {
    qp::Problem& p = lp_.problem();
    int j = 0;
    for (int i = 0; i < cols_; ++i) {
      if (aMin_[i] >= 0.0) {
        lp_.cost[i] = 1.0;
      } else if (aMax_[i] <= 0.0) {
        lp_.cost[i] = -1.0;
      } else {
        const int t = cols_ + j;
        lp_.cost[t] = 1.0;
        p.lb[t] = 0.0;
        p.ub[t] = std::max(-aMin_[i], aMax_[i]) / scale_;
        p.Ain(2 * j, i) = 1.0;
        p.Ain(2 * j, t) = -1.0;
        p.Ain(2 * j + 1, i) = -1.0;
        p.Ain(2 * j + 1, t) = -1.0;
        ++j;
      }
    }
  }
  DistributionMethod method() const noexcept override { return DistributionMethod::MinOneNorm; }

 private:
  static int straddling(const VecX& lo, const VecX& hi) {
    return static_cast<int>(((lo.array() < 0.0) && (hi.array() > 0.0)).count());
  }
};

// min max |a_i|: one t >= |y_i| for every i (2 (m + p) rows), cost t.
class MinInfinityNorm final : public NormLp {
 public:
  MinInfinityNorm(int rows, const VecX& lo, const VecX& hi) : NormLp(rows, lo, hi, 1, 2 * static_cast<int>(lo.size())) {
    qp::Problem& p = lp_.problem();
    const int t = cols_;
    lp_.cost[t] = 1.0;
    p.lb[t] = 0.0;
    p.ub[t] = std::max(aMin_.cwiseAbs().maxCoeff(), aMax_.cwiseAbs().maxCoeff()) / scale_;
    for (int i = 0; i < cols_; ++i) {
      p.Ain(2 * i, i) = 1.0;
      p.Ain(2 * i, t) = -1.0;
      p.Ain(2 * i + 1, i) = -1.0;
      p.Ain(2 * i + 1, t) = -1.0;
    }
  }
  DistributionMethod method() const noexcept override { return DistributionMethod::MinInfinityNorm; }
};

// What the closed forms and the puncture method share: a = a0 + Ws^T (Ws Ws^T)^-1 (w - W a0),
// the point nearest a0 (2-norm) with W a = w, where Ws = W restricted to the free columns.
class PseudoInverseBase : public TensionDistribution {
 protected:
  PseudoInverseBase(int rows, const VecX& lo, const VecX& hi)
      : TensionDistribution(rows, lo, hi),
        mid_((lo + hi) / 2),
        free_(VecX::Ones(cols_)),
        a0_(VecX::Zero(cols_)),
        Ws_(MatX::Zero(rows, cols_)),
        WWt_(MatX::Zero(rows, rows)),
        r_(VecX::Zero(rows)),
        llt_(rows) {}

  // a = a0_ + Ws^T (Ws Ws^T)^-1 (w - W a0_), Ws = W diag(free_). False when Ws is (numerically)
  // rank deficient: a pivot of the Cholesky factor of Ws Ws^T below 1e-10 of the largest row norm.
  bool nearest(const MatX& W, const VecX& w, VecX& a) noexcept {
    Ws_.noalias() = W * free_.asDiagonal();
    WWt_.noalias() = Ws_ * Ws_.transpose();
    const double scale = WWt_.diagonal().maxCoeff();
    llt_.compute(WWt_);
    if (llt_.info() != Eigen::Success || !(scale > 0.0)) return false;
    const auto d = llt_.matrixLLT().diagonal();
    if (!(d.minCoeff() > 1e-10 * std::sqrt(scale))) return false;
    r_ = w;
    r_.noalias() -= W * a0_;
    llt_.solveInPlace(r_);
    a = a0_;
    a.noalias() += Ws_.transpose() * r_;
    return a.allFinite();
  }

  VecX mid_, free_, a0_;
  MatX Ws_, WWt_;
  VecX r_;
  Eigen::LLT<MatX> llt_;
};

// Pott 2009: a = a_m + W+ (w - W a_m), in bounds or not.
class ClosedForm final : public PseudoInverseBase {
 public:
  ClosedForm(int rows, const VecX& lo, const VecX& hi) : PseudoInverseBase(rows, lo, hi) {}
  DistributionMethod method() const noexcept override { return DistributionMethod::ClosedForm; }
  DistributionStatus solve(const MatX& W, const VecX& w, VecX& a) noexcept override {
    if (!validInput(W, w, a)) return DistributionStatus::InvalidInput;
    a0_ = mid_;
    if (!nearest(W, w, a)) return DistributionStatus::RankDeficient;
    if (!withinBounds(a, aMin_, aMax_)) return DistributionStatus::OutOfBounds;
    a = a.cwiseMax(aMin_).cwiseMin(aMax_);
    return DistributionStatus::Optimal;
  }
};

// Pott 2013: the closed form; while an entry leaves its bounds and redundancy is left, the entry
// of the largest violation is fixed at the bound it passed and the others are solved again.
class ImprovedClosedForm final : public PseudoInverseBase {
 public:
  ImprovedClosedForm(int rows, const VecX& lo, const VecX& hi) : PseudoInverseBase(rows, lo, hi) {}
  DistributionMethod method() const noexcept override { return DistributionMethod::ImprovedClosedForm; }
  DistributionStatus solve(const MatX& W, const VecX& w, VecX& a) noexcept override {
    if (!validInput(W, w, a)) return DistributionStatus::InvalidInput;
    free_.setOnes();
    a0_ = mid_;
    for (int freeCount = cols_;; --freeCount) {
      if (!nearest(W, w, a))
        return freeCount == cols_ ? DistributionStatus::RankDeficient : DistributionStatus::OutOfBounds;
      int worst = -1;
      double worstViolation = 0.0;
      for (int i = 0; i < cols_; ++i) {
        if (free_[i] == 0.0) continue;
        const double v = std::max(aMin_[i] - a[i], a[i] - aMax_[i]) / std::max(1.0, aMax_[i] - aMin_[i]);
        if (v > worstViolation) {
          worstViolation = v;
          worst = i;
        }
      }
      if (worst < 0 || worstViolation <= 1e-9) {
        a = a.cwiseMax(aMin_).cwiseMin(aMax_);
        return DistributionStatus::Optimal;
      }
      if (freeCount <= rows_) return DistributionStatus::OutOfBounds;  // no redundancy left
      free_[worst] = 0.0;
      a0_[worst] = a[worst] < aMin_[worst] ? aMin_[worst] : aMax_[worst];
    }
  }
};

// Mikelsons, Bruckmann, Hiller, Schramm 2008: with m + p = rank W + 2, the feasible actuations
// are a polygon in the null space of W, a = a_p + N lambda; the answer is its centroid (continuous
// in w, unlike the vertex an LP picks). N from the eigenvectors of W^T W of the two smallest
// values; the polygon by clipping a square that holds it with the 2 (m + p) half-planes.
class Puncture final : public PseudoInverseBase {
 public:
  Puncture(int rows, const VecX& lo, const VecX& hi)
      : PseudoInverseBase(rows, lo, hi),
        WtW_(MatX::Zero(cols_, cols_)),
        vectors_(MatX::Zero(cols_, cols_)),
        values_(VecX::Zero(cols_)),
        N_(MatX::Zero(cols_, 2)) {
    if (cols_ != rows + 2)
      throw ConfigError("the puncture method needs exactly two more actuators than rows of W (m + p = n + 2); got " +
                        std::to_string(cols_) + " actuators for " + std::to_string(rows) + " rows");
    const std::size_t capacity = 4 + 2 * static_cast<std::size_t>(cols_) + 2;
    for (auto* v : {&px_, &py_, &qx_, &qy_}) v->resize(capacity);
  }
  DistributionMethod method() const noexcept override { return DistributionMethod::Puncture; }
  DistributionStatus solve(const MatX& W, const VecX& w, VecX& a) noexcept override {
    if (!validInput(W, w, a)) return DistributionStatus::InvalidInput;
    a0_ = mid_;
    if (!nearest(W, w, a)) return DistributionStatus::RankDeficient;
    WtW_.noalias() = W.transpose() * W;
    symmetricEigen(WtW_, values_, vectors_);
    if (!(values_[2] > 1e-12 * values_[cols_ - 1])) return DistributionStatus::RankDeficient;
    N_ = vectors_.leftCols(2);
    // a_p = a (the closed form's point); every feasible lambda lies within R of 0.
    const double R = 0.5 * (aMax_ - aMin_).norm() + (a - mid_).norm() + 1.0;
    count_ = 4;
    const double sx[] = {-R, R, R, -R}, sy[] = {-R, -R, R, R};
    for (int k = 0; k < 4; ++k) px_[k] = sx[k], py_[k] = sy[k];
    for (int i = 0; i < cols_ && count_ > 0; ++i) {
      clip(N_(i, 0), N_(i, 1), aMax_[i] - a[i]);
      clip(-N_(i, 0), -N_(i, 1), a[i] - aMin_[i]);
    }
    if (count_ == 0) return DistributionStatus::Infeasible;
    // The centroid of the polygon; a degenerate one (a point or a segment) by its vertex mean.
    double area = 0.0, cx = 0.0, cy = 0.0, mx = 0.0, my = 0.0;
    for (int k = 0; k < count_; ++k) {
      const int l = (k + 1) % count_;
      const double cross = px_[k] * py_[l] - px_[l] * py_[k];
      area += cross;
      cx += (px_[k] + px_[l]) * cross;
      cy += (py_[k] + py_[l]) * cross;
      mx += px_[k];
      my += py_[k];
    }
    area *= 0.5;
    if (std::abs(area) > 1e-14 * R * R) {
      cx /= 6.0 * area;
      cy /= 6.0 * area;
    } else {
      cx = mx / count_;
      cy = my / count_;
    }
    a.noalias() += N_.col(0) * cx;
    a.noalias() += N_.col(1) * cy;
    if (!withinBounds(a, aMin_, aMax_)) return DistributionStatus::Infeasible;
    a = a.cwiseMax(aMin_).cwiseMin(aMax_);
    return DistributionStatus::Optimal;
  }

 private:
  // Sutherland-Hodgman: the convex polygon (px_, py_) cut by nx x + ny y <= b.
  void clip(double nx, double ny, double b) noexcept {
    const double tol = 1e-12 * std::max(1.0, std::abs(b));
    int out = 0;
    for (int k = 0; k < count_; ++k) {
      const int l = (k + 1) % count_;
      const double sk = nx * px_[k] + ny * py_[k] - b, sl = nx * px_[l] + ny * py_[l] - b;
      if (sk <= tol) qx_[out] = px_[k], qy_[out] = py_[k], ++out;
      if ((sk < -tol && sl > tol) || (sk > tol && sl < -tol)) {
        const double t = sk / (sk - sl);
        qx_[out] = px_[k] + t * (px_[l] - px_[k]);
        qy_[out] = py_[k] + t * (py_[l] - py_[k]);
        ++out;
      }
    }
    std::swap(px_, qx_);
    std::swap(py_, qy_);
    count_ = out;
  }

  MatX WtW_, vectors_;
  VecX values_;
  MatX N_;
  std::vector<double> px_, py_, qx_, qy_;  // sized once: a convex polygon cut by k lines has <= 4 + k vertices
  int count_ = 0;
};

}  // namespace

const char* distributionMethodName(DistributionMethod method) {
  switch (method) {
    case DistributionMethod::MinTwoNorm: return "min_2_norm";
    case DistributionMethod::MinOneNorm: return "min_1_norm";
    case DistributionMethod::MinInfinityNorm: return "min_inf_norm";
    case DistributionMethod::ClosedForm: return "closed_form";
    case DistributionMethod::ImprovedClosedForm: return "improved_closed_form";
    case DistributionMethod::Puncture: return "puncture";
  }
  return "unknown";
}

bool parseDistributionMethod(const std::string& name, DistributionMethod& method) {
  for (DistributionMethod m : kMethods)
    if (name == distributionMethodName(m)) {
      method = m;
      return true;
    }
  return false;
}

const char* distributionStatusName(DistributionStatus status) {
  switch (status) {
    case DistributionStatus::Optimal: return "optimal";
    case DistributionStatus::Infeasible: return "infeasible";
    case DistributionStatus::OutOfBounds: return "out_of_bounds";
    case DistributionStatus::RankDeficient: return "rank_deficient";
    case DistributionStatus::MaxIterations: return "max_iterations";
    case DistributionStatus::InvalidInput: return "invalid_input";
  }
  return "unknown";
}

TensionDistribution::TensionDistribution(int rows, const VecX& aMin, const VecX& aMax)
    : rows_(rows), cols_(static_cast<int>(aMin.size())), aMin_(aMin), aMax_(aMax) {
  if (rows < 1 || cols_ < 1 || aMax.size() != aMin.size())
    throw ConfigError("tension distribution: needs at least one row and one actuator, and bounds of equal size");
  if (!aMin.allFinite() || !aMax.allFinite() || (aMin.array() > aMax.array()).any())
    throw ConfigError("tension distribution: the actuation bounds must be finite with a_min <= a_max");
}

bool TensionDistribution::validInput(const MatX& W, const VecX& w, const VecX& a) const noexcept {
  return W.rows() == rows_ && W.cols() == cols_ && w.size() == rows_ && a.size() == cols_ && W.allFinite() &&
         w.allFinite();
}

std::unique_ptr<TensionDistribution> makeTensionDistribution(DistributionMethod method, int rows, const VecX& aMin,
                                                             const VecX& aMax) {
  switch (method) {
    case DistributionMethod::MinTwoNorm: return std::make_unique<MinTwoNorm>(rows, aMin, aMax);
    case DistributionMethod::MinOneNorm: return std::make_unique<MinOneNorm>(rows, aMin, aMax);
    case DistributionMethod::MinInfinityNorm: return std::make_unique<MinInfinityNorm>(rows, aMin, aMax);
    case DistributionMethod::ClosedForm: return std::make_unique<ClosedForm>(rows, aMin, aMax);
    case DistributionMethod::ImprovedClosedForm: return std::make_unique<ImprovedClosedForm>(rows, aMin, aMax);
    case DistributionMethod::Puncture: return std::make_unique<Puncture>(rows, aMin, aMax);
  }
  throw ConfigError("tension distribution: unknown method");
}

std::unique_ptr<TensionDistribution> makeTensionDistribution(DistributionMethod method, const Model& model) {
  return makeTensionDistribution(method, model.n, model.aMin, model.aMax);
}

}  // namespace trispace
