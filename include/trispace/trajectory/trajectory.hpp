#pragma once
// Operational-space references x_d(t) with analytic first and second derivatives: the set
// X_d(t) = {x_d, xdot_d, xddot_d} that the PD law of the paper's eqs. (16)-(18) tracks.

#include <Eigen/Core>
#include <memory>

namespace trispace {

// A reference x_d(t) in R^r, evaluated at control rate.
//
// evaluate() writes x_d(t), xdot_d(t) and xddot_d(t) into vectors of size dim() the caller owns; it
// allocates nothing, never throws and is safe to call from several threads at once (no caches).
// Outside [0, duration()] a trajectory holds its end value with zero velocity and acceleration
// (see docs/trajectories.md); a NaN time gives the start value.
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual int dim() const = 0;          // r: 3 for a position, 6 for a pose [x y z a b c]
  virtual double duration() const = 0;  // T in seconds
  virtual void evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                        Eigen::Ref<Eigen::VectorXd> xdd) const noexcept = 0;
};

// x_d(t) = value for every t (zero velocity and acceleration): a hold, or a fixed orientation.
class ConstantTrajectory final : public Trajectory {
 public:
  // Throws ConfigError if value is empty or not finite, or duration is negative or not finite.
  ConstantTrajectory(Eigen::VectorXd value, double duration);

  int dim() const override { return static_cast<int>(value_.size()); }
  double duration() const override { return duration_; }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const noexcept override;

  const Eigen::VectorXd& value() const { return value_; }

 private:
  Eigen::VectorXd value_;
  double duration_;
};

// A closed trajectory run `times` times back to back (repeated tasks, the setting of iterative
// learning). The inner trajectory must end where it starts, at rest, so the repetition is as
// smooth as the trajectory itself; otherwise the constructor throws ConfigError.
class RepeatedTrajectory final : public Trajectory {
 public:
  RepeatedTrajectory(std::shared_ptr<const Trajectory> inner, int times);

  int dim() const override { return inner_->dim(); }
  double duration() const override { return times_ * inner_->duration(); }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const noexcept override;

 private:
  std::shared_ptr<const Trajectory> inner_;
  int times_;
};

// The quintic (minimum-jerk) time scaling s(t) = 10 tau^3 - 15 tau^4 + 6 tau^5, tau = t / T,
// with its time derivatives: s goes from 0 to 1 over [0, T] starting and ending at rest
// (sdot = sddot = 0 at both ends), and is held at 0 before and at 1 after.
struct TimeScaling {
  double s = 0.0;
  double sd = 0.0;   // ds/dt (1/s)
  double sdd = 0.0;  // d2s/dt2 (1/s^2)
};

inline TimeScaling quinticTimeScaling(double t, double duration) noexcept {
  const double tau = t / duration;
  if (!(tau > 0.0)) return {0.0, 0.0, 0.0};  // also NaN
  if (tau >= 1.0) return {1.0, 0.0, 0.0};
  const double tau2 = tau * tau, rest = 1.0 - tau;
  return {tau2 * tau * (10.0 + tau * (-15.0 + 6.0 * tau)), 30.0 * tau2 * rest * rest / duration,
          60.0 * tau * rest * (1.0 - 2.0 * tau) / (duration * duration)};
}

}  // namespace trispace
