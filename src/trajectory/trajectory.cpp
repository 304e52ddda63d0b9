#include "trispace/trajectory/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "checks.hpp"

namespace trispace {

ConstantTrajectory::ConstantTrajectory(Eigen::VectorXd value, double duration)
    : value_(std::move(value)), duration_(duration) {
  if (value_.size() == 0) detail::configError("ConstantTrajectory: value must not be empty");
  if (!value_.allFinite()) detail::configError("ConstantTrajectory: value must be finite");
  if (!(std::isfinite(duration) && duration >= 0.0))
    detail::configError("ConstantTrajectory: duration must be >= 0 and finite (s), got ", duration);
}

void ConstantTrajectory::evaluate(double, Eigen::Ref<Eigen::VectorXd> x,
                                  Eigen::Ref<Eigen::VectorXd> xd,
                                  Eigen::Ref<Eigen::VectorXd> xdd) const noexcept {
  x = value_;
  xd.setZero();
  xdd.setZero();
}

RepeatedTrajectory::RepeatedTrajectory(std::shared_ptr<const Trajectory> inner, int times)
    : inner_(std::move(inner)), times_(times) {
  if (!inner_) throw ConfigError("repeat: no trajectory to repeat");
  if (times_ < 1) throw ConfigError("repeat: the number of repetitions must be at least 1");
  const int r = inner_->dim();
  Eigen::VectorXd x0(r), v0(r), a0(r), x1(r), v1(r), a1(r);
  inner_->evaluate(0.0, x0, v0, a0);
  inner_->evaluate(inner_->duration(), x1, v1, a1);
  const double scale = std::max(1.0, x0.cwiseAbs().maxCoeff());
  if ((x1 - x0).cwiseAbs().maxCoeff() > 1e-9 * scale || v0.cwiseAbs().maxCoeff() > 1e-12 ||
      v1.cwiseAbs().maxCoeff() > 1e-12 || a0.cwiseAbs().maxCoeff() > 1e-12 || a1.cwiseAbs().maxCoeff() > 1e-12)
    throw ConfigError("repeat: the trajectory must end where it starts, at rest, to be repeated");
}

void RepeatedTrajectory::evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                                  Eigen::Ref<Eigen::VectorXd> xdd) const noexcept {
  const double T = inner_->duration();
  double local = t;
  if (t > 0.0 && t < times_ * T) local = t - T * std::floor(t / T);
  else if (t >= times_ * T) local = T;
  inner_->evaluate(local, x, xd, xdd);
}

}  // namespace trispace
