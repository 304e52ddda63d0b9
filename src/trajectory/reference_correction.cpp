#include "trispace/trajectory/reference_correction.hpp"

#include <cmath>

#include "trispace/base/errors.hpp"

namespace trispace {

ReferenceCorrection::ReferenceCorrection(Eigen::MatrixXd u, double Ts) : u_(std::move(u)), Ts_(Ts) {
  if (!(Ts_ > 0.0) || !std::isfinite(Ts_)) throw ConfigError("reference correction: the period must be positive");
  if (!u_.allFinite()) throw ConfigError("reference correction: the table is not finite");
  const Eigen::Index N = u_.cols();
  ud_ = Eigen::MatrixXd::Zero(u_.rows(), N);
  udd_ = Eigen::MatrixXd::Zero(u_.rows(), N);
  // Central differences inside, one-sided at the ends (a held end has zero rate after it).
  for (Eigen::Index j = 0; j < N; ++j) {
    const Eigen::Index a = j > 0 ? j - 1 : j, b = j + 1 < N ? j + 1 : j;
    if (b > a) ud_.col(j) = (u_.col(b) - u_.col(a)) / (static_cast<double>(b - a) * Ts_);
    if (j > 0 && j + 1 < N) udd_.col(j) = (u_.col(j + 1) - 2.0 * u_.col(j) + u_.col(j - 1)) / (Ts_ * Ts_);
  }
}

void ReferenceCorrection::addTo(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                                Eigen::Ref<Eigen::VectorXd> xdd) const noexcept {
  const Eigen::Index N = u_.cols();
  if (N == 0 || x.size() != u_.rows()) return;
  const double s = t / Ts_;
  if (!(s > 0.0)) {  // also NaN
    x += u_.col(0);
    return;
  }
  if (s >= static_cast<double>(N - 1)) {
    x += u_.col(N - 1);
    return;
  }
  const Eigen::Index j = static_cast<Eigen::Index>(s);
  const double w = s - static_cast<double>(j);
  x += (1.0 - w) * u_.col(j) + w * u_.col(j + 1);
  xd += (1.0 - w) * ud_.col(j) + w * ud_.col(j + 1);
  xdd += (1.0 - w) * udd_.col(j) + w * udd_.col(j + 1);
}

}  // namespace trispace
