#include "trispace/trajectory/trajectory.hpp"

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

}  // namespace trispace
