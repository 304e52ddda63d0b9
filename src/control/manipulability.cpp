#include "trispace/control/manipulability.hpp"

#include "trispace/model/linalg.hpp"

#include <algorithm>
#include <cmath>

namespace trispace {

Manipulability::Manipulability(const Model& model, bool warmStart)
    : dofs_(model.passiveDofs),
      m_(model.m),
      nm_(static_cast<int>(dofs_.size())),
      gradient_(VecX::Zero(model.n)),
      hessian_(model),
      LM_(model.m, nm_),
      weights_(MatX::Zero(model.m, model.n)),
      gram_(nm_, nm_),
      warmStart_(warmStart),
      eigWork_(nm_, nm_),
      eigVectors_(nm_, nm_),
      eigTmp_(nm_, nm_),
      eigValues_(nm_),
      gramLlt_(nm_),
      ones_(VecX::Ones(model.m)),
      w_(nm_),
      nullVec_(model.m),
      nhat_(model.m),
      uMin_(model.m),
      uMax_(model.m),
      vMin_(nm_),
      vMax_(nm_),
      tmpN_(nm_),
      aVec_(model.m),
      cVec_(model.m) {}

double Manipulability::evaluate(const Model& model, const Data& data, bool withGradient) noexcept {
  gradient_.setZero();
  value_ = 0.0;
  ratio_ = 0.0;
  if (nm_ == 0 || m_ <= nm_) return value_;  // no actuation redundancy: K is not defined
  for (int j = 0; j < nm_; ++j) LM_.col(j) = data.L.col(dofs_[j]);
  gram_.noalias() = LM_.transpose().lazyProduct(LM_);
  eigWork_ = gram_;
  if (haveVectors_)
    symmetricEigenWarm(eigWork_, eigValues_, eigVectors_, eigTmp_);
  else
    symmetricEigen(eigWork_, eigValues_, eigVectors_);
  haveVectors_ = warmStart_;
  const double lmin = eigValues_[0], lmax = eigValues_[nm_ - 1];
  if (!(lmax > 0.0) || !(lmin > 1e-24 * lmax)) return value_;  // rank deficient: K = 0
  const double smin = std::sqrt(lmin), smax = std::sqrt(lmax);
  ratio_ = smin / smax;
  vMin_ = eigVectors_.col(0);
  vMax_ = eigVectors_.col(nm_ - 1);
  uMin_.noalias() = LM_ * vMin_;
  uMin_ /= smin;
  uMax_.noalias() = LM_ * vMax_;
  uMax_ /= smax;

  // n = (I - L L^+) 1 = 1 - L w with w = (L^T L)^-1 L^T 1.
  gramLlt_.compute(gram_);
  // Near rank deficiency the Cholesky factor can fail where the eigenvalues did not: K is then 0
  // as above, rather than a NaN gradient from a failed solve.
  if (gramLlt_.info() != Eigen::Success) return value_;
  w_.noalias() = LM_.transpose() * ones_;
  gramLlt_.solveInPlace(w_);
  nullVec_ = ones_;
  nullVec_.noalias() -= LM_ * w_;
  const double nnorm = nullVec_.norm();
  if (!(nnorm > 1e-12 * std::sqrt(static_cast<double>(m_)))) return value_;
  nhat_ = nullVec_ / nnorm;
  Eigen::Index jmin = 0;
  const double eta = nhat_.minCoeff(&jmin);
  const double root = std::sqrt(static_cast<double>(m_) + 1.0);
  const double g = root * eta / std::sqrt(eta * eta + 1.0);
  value_ = ratio_ * g;
  if (!withGradient) return value_;

  // dK/dq_k is linear in dL_M/dq_k, so it is one contraction of the cable-length Hessians:
  //   dsigma = u^T dL v for simple singular values;
  //   dn = -(I - P) dL w - L (L^T L)^-1 dL^T n, P = L (L^T L)^-1 L^T, and deta = c^T dn with
  //   c = (e_jmin - nhat_jmin nhat) / |n|, so deta = -a^T dL w - n^T dL b with
  //   b = (L^T L)^-1 L^T c and a = (I - P) c = c - L b;
  //   dK = g (dsmin smax - smin dsmax) / smax^2 + ratio dg deta.
  // The weights W of dL in that sum (dK = <W, dL>) are formed once, and the Hessians are
  // contracted with them without forming the n matrices dL/dq_k.
  const double dg = root / std::pow(eta * eta + 1.0, 1.5);
  cVec_ = -nhat_[jmin] * nhat_;
  cVec_[jmin] += 1.0;
  cVec_ /= nnorm;
  tmpN_.noalias() = LM_.transpose() * cVec_;
  gramLlt_.solveInPlace(tmpN_);  // b
  aVec_ = cVec_;
  aVec_.noalias() -= LM_ * tmpN_;
  const double cMin = g / smax, cMax = -g * smin / (smax * smax), cEta = -ratio_ * dg;
  weights_.setZero();
  for (int j = 0; j < nm_; ++j)
    weights_.col(dofs_[j]) = (cMin * vMin_[j]) * uMin_ + (cMax * vMax_[j]) * uMax_ +
                             cEta * (w_[j] * aVec_ + tmpN_[j] * nullVec_);
  cableJacobianContraction(model, data, hessian_, weights_, gradient_, &dofs_);
  return value_;
}

}  // namespace trispace
