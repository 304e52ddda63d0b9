#pragma once
// Pose references (dim 6) x = [p; e]: a position trajectory p (dim 3) and XYZ Euler angles e
// (R = Rx(a) Ry(b) Rz(c), as in the reference models), either constant or a trajectory of the
// angles (usually a QuinticSpline). xd = [pdot; edot] and xdd = [pddot; eddot] are Euler-angle
// rates, not angular velocity: omega = eulerXYZRateMatrix(e) * edot (model/spatial.hpp).

#include <memory>

#include <Eigen/Core>

#include "trispace/trajectory/trajectory.hpp"

namespace trispace {

class PoseTrajectory final : public Trajectory {
 public:
  // Constant orientation eulerXYZ (rad). Throws ConfigError if position is null or not dim 3.
  PoseTrajectory(std::shared_ptr<const Trajectory> position, const Eigen::Vector3d& eulerXYZ);
  // Orientation from a dim-3 trajectory of XYZ Euler angles. Throws ConfigError if either is
  // null or not dim 3.
  PoseTrajectory(std::shared_ptr<const Trajectory> position,
                 std::shared_ptr<const Trajectory> eulerXYZ);

  int dim() const override { return 6; }
  // The longer of the two parts; each part holds its end value after its own duration.
  double duration() const override;
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const noexcept override;

  const Trajectory& position() const { return *position_; }
  const Trajectory& orientation() const { return *orientation_; }

 private:
  std::shared_ptr<const Trajectory> position_, orientation_;
};

}  // namespace trispace
