#pragma once
// Excitation trajectories for dynamic identification (docs/trajectories.md, "Joint Fourier
// series"; docs/calibration.md, "Excitation trajectory"): a finite Fourier series per joint
// (Swevers, Ganseman, Tukel, De Schutter & Van Brussel 1997),
//
//   q_j(t) = q0_j + sum_{l=1..H} a_jl / (w_f l) sin(w_f l t) - b_jl / (w_f l) cos(w_f l t),
//
// periodic with period 2 pi / w_f and smooth (analytic derivatives of every order), and its map
// to the operational space the controller tracks: the pose of the joint trajectory by forward
// kinematics, with its first and second derivatives (x, J qdot, J qdd + Jdot qdot), sampled on a
// fine grid and interpolated by a quintic spline through those exact values.

#include <memory>

#include <Eigen/Core>

#include "trispace/model/model.hpp"
#include "trispace/trajectory/spline.hpp"
#include "trispace/trajectory/trajectory.hpp"

namespace trispace {

struct FourierCoefficients {
  double period = 10.0;   // s, 2 pi / w_f
  Eigen::VectorXd q0;     // n: the offsets (not q(0): q(0) = q0 - sum_l b_jl / (w_f l))
  Eigen::MatrixXd a, b;   // n x H: the sine and cosine coefficients of the velocity (rad/s)
};

// Sets the first harmonic so that the series starts (and, being periodic, ends every period) at
// rest: qdot(0) = sum_l a_jl = 0 and qdd(0) = w_f sum_l l b_jl = 0, for every joint; the other
// harmonics are free. Then sets q0 so that q(0) = start.
void fourierRestAtStart(FourierCoefficients& c, const Eigen::VectorXd& start);

// The joint-space series over `periods` periods (dim n, duration periods * period). Throws
// ConfigError when the sizes disagree, a value is not finite, the period is not positive, or the
// series does not start at rest (|qdot(0)| or |qdd(0)| above 1e-9 of the coefficients' scale):
// a reference that starts moving would step the controller's target.
class JointFourier final : public Trajectory {
 public:
  JointFourier(FourierCoefficients coefficients, int periods = 1);

  int dim() const override { return static_cast<int>(c_.q0.size()); }
  double duration() const override { return periods_ * c_.period; }
  // Within [0, duration] the series; outside it, its value at the nearer end, at rest.
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const noexcept override;

  const FourierCoefficients& coefficients() const { return c_; }
  int periods() const { return periods_; }

 private:
  FourierCoefficients c_;
  int periods_;
};

// The operational reference of a joint trajectory (dim model.r): knots every knotStep seconds
// (the last at the duration) at which x, xdot and xddot are exact (forward kinematics, J qd,
// J qdd + Jdot qd), a quintic spline between them. Throws ConfigError when the joint trajectory's
// dim is not model.n, knotStep is not positive, or the knots would be more than 1e7.
QuinticSpline operationalReference(const Model& model, const Trajectory& joint, double knotStep);

}  // namespace trispace
