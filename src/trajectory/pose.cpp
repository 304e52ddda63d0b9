#include "trispace/trajectory/pose.hpp"

#include <algorithm>
#include <utility>

#include "checks.hpp"

namespace trispace {
namespace {

std::shared_ptr<const Trajectory> checkedPart(std::shared_ptr<const Trajectory> part, const char* name) {
  if (!part) detail::configError("PoseTrajectory: the ", name, " trajectory is null");
  if (part->dim() != 3)
    detail::configError("PoseTrajectory: the ", name, " trajectory must have dim 3, got ", part->dim());
  return part;
}

}  // namespace

PoseTrajectory::PoseTrajectory(std::shared_ptr<const Trajectory> position, const Eigen::Vector3d& eulerXYZ)
    : position_(checkedPart(std::move(position), "position")),
      orientation_(std::make_shared<ConstantTrajectory>(eulerXYZ, position_->duration())) {}

PoseTrajectory::PoseTrajectory(std::shared_ptr<const Trajectory> position,
                               std::shared_ptr<const Trajectory> eulerXYZ)
    : position_(checkedPart(std::move(position), "position")),
      orientation_(checkedPart(std::move(eulerXYZ), "orientation (XYZ Euler angles)")) {}

double PoseTrajectory::duration() const {
  return std::max(position_->duration(), orientation_->duration());
}

void PoseTrajectory::evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                              Eigen::Ref<Eigen::VectorXd> xdd) const noexcept {
  position_->evaluate(t, x.head<3>(), xd.head<3>(), xdd.head<3>());
  orientation_->evaluate(t, x.tail<3>(), xd.tail<3>(), xdd.tail<3>());
}

}  // namespace trispace
