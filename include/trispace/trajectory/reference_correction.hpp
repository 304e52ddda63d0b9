#pragma once
// A correction u(t) added to the operational reference x_d(t) (issue 26, reference learning): a
// table of r x N samples on the control grid t_j = j Ts, with its first and second time
// derivatives differenced once when the table is set, so that the reference the controller tracks
// is {x_d + u, xdot_d + udot, xddot_d + uddot}. Looking it up allocates nothing and never throws.

#include <Eigen/Core>

namespace trispace {

class ReferenceCorrection {
 public:
  ReferenceCorrection() = default;
  // u: r rows, one column per control step (t_j = j Ts). Allocates (not on the control path).
  // Throws ConfigError when Ts is not positive or u is not finite.
  ReferenceCorrection(Eigen::MatrixXd u, double Ts);

  bool empty() const { return u_.cols() == 0; }
  int dim() const { return static_cast<int>(u_.rows()); }
  int samples() const { return static_cast<int>(u_.cols()); }
  double period() const { return Ts_; }
  const Eigen::MatrixXd& values() const { return u_; }

  // Adds u(t), udot(t), uddot(t) to x, xd, xdd (linear between samples; before the first sample
  // and after the last, the end value with zero rates). Allocation-free, never throws.
  void addTo(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
             Eigen::Ref<Eigen::VectorXd> xdd) const noexcept;

 private:
  Eigen::MatrixXd u_, ud_, udd_;
  double Ts_ = 0.0;
};

}  // namespace trispace
