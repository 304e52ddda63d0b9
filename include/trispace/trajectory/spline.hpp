#pragma once
// Quintic splines through waypoints: one fifth-order polynomial per segment and axis, fixed by the
// position, velocity and acceleration at both ends of the segment (so the spline is C2 and passes
// every waypoint with the velocity and acceleration given there). This is the reference model's
// (CASPR's) quintic_spline_trajectory.

#include <vector>

#include <Eigen/Core>

#include "trispace/trajectory/trajectory.hpp"

namespace trispace {

class QuinticSpline final : public Trajectory {
 public:
  // times: N >= 2 absolute times in seconds, strictly increasing, times[0] >= 0.
  // positions: d x N, column i is the waypoint at times[i] (d >= 1).
  // velocities, accelerations: d x N like positions, or empty for all zero.
  // Throws ConfigError naming the offending argument, index and value.
  QuinticSpline(std::vector<double> times, Eigen::MatrixXd positions,
                Eigen::MatrixXd velocities = Eigen::MatrixXd(),
                Eigen::MatrixXd accelerations = Eigen::MatrixXd());

  // The same from relative times (the reference model's time_definition="relative"): the first
  // waypoint is at t = 0 and durations[i] > 0 is the duration of the segment ending at waypoint
  // i + 1, so durations has N - 1 entries.
  static QuinticSpline fromSegmentDurations(const std::vector<double>& durations,
                                            Eigen::MatrixXd positions,
                                            Eigen::MatrixXd velocities = Eigen::MatrixXd(),
                                            Eigen::MatrixXd accelerations = Eigen::MatrixXd());

  int dim() const override { return static_cast<int>(positions_.rows()); }
  // The last waypoint's time. Before times[0] and after it the spline holds the first (last)
  // waypoint with zero velocity and acceleration, whatever the boundary velocity: a held position
  // that reported a velocity would contradict itself. At exactly times[0] and times[N-1] the
  // boundary velocity and acceleration given are returned.
  double duration() const override { return times_.back(); }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const noexcept override;

  int waypointCount() const { return static_cast<int>(times_.size()); }
  const std::vector<double>& times() const { return times_; }
  const Eigen::MatrixXd& positions() const { return positions_; }
  const Eigen::MatrixXd& velocities() const { return velocities_; }
  const Eigen::MatrixXd& accelerations() const { return accelerations_; }

 private:
  std::vector<double> times_;
  Eigen::MatrixXd positions_, velocities_, accelerations_;  // d x N each
  // Column k * d + i holds c_0..c_5 of segment k, axis i, in the normalised time u = (t - t_k) / h_k
  // in [0, 1] (better conditioned than powers of t - t_k for long or short segments).
  Eigen::Matrix<double, 6, Eigen::Dynamic> coefficients_;
};

}  // namespace trispace
