#include "trispace/trajectory/spline.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "checks.hpp"

namespace trispace {
namespace {

constexpr const char* kWhat = "QuinticSpline";

// velocities / accelerations: empty means zero; otherwise they must match positions.
Eigen::MatrixXd boundaryOrZero(Eigen::MatrixXd m, const Eigen::MatrixXd& positions,
                               const char* name) {
  if (m.size() == 0) return Eigen::MatrixXd::Zero(positions.rows(), positions.cols());
  if (m.rows() != positions.rows() || m.cols() != positions.cols())
    detail::configError(kWhat, ": ", name, " must be empty (all zero) or ", positions.rows(), " x ",
                        positions.cols(), " (dim x waypoints, like positions), got ", m.rows(),
                        " x ", m.cols());
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    if (!m.col(j).allFinite()) detail::configError(kWhat, ": ", name, " at waypoint ", j, " are not finite");
  return m;
}

}  // namespace

QuinticSpline::QuinticSpline(std::vector<double> times, Eigen::MatrixXd positions,
                             Eigen::MatrixXd velocities, Eigen::MatrixXd accelerations)
    : times_(std::move(times)), positions_(std::move(positions)) {
  const auto n = static_cast<Eigen::Index>(times_.size());
  if (n < 2) detail::configError(kWhat, ": needs at least 2 waypoints, got ", n);
  if (positions_.rows() < 1) detail::configError(kWhat, ": positions must have at least one row (the dimension)");
  if (positions_.cols() != n)
    detail::configError(kWhat, ": positions has ", positions_.cols(),
                        " columns (waypoints) but there are ", n, " times");
  if (!(std::isfinite(times_[0]) && times_[0] >= 0.0))
    detail::configError(kWhat, ": times[0] must be >= 0 and finite (s), got ", times_[0]);
  for (Eigen::Index i = 1; i < n; ++i)
    if (!(std::isfinite(times_[i]) && times_[i] > times_[i - 1]))
      detail::configError(kWhat, ": times must be strictly increasing, but times[", i, "] = ",
                          times_[i], " does not exceed times[", i - 1, "] = ", times_[i - 1]);
  for (Eigen::Index j = 0; j < n; ++j)
    if (!positions_.col(j).allFinite()) detail::configError(kWhat, ": positions at waypoint ", j, " are not finite");
  velocities_ = boundaryOrZero(std::move(velocities), positions_, "velocities");
  accelerations_ = boundaryOrZero(std::move(accelerations), positions_, "accelerations");

  // Per segment and axis, in u = (t - t_k) / h: the quintic with p, h v, h^2 a prescribed at
  // u = 0 and u = 1.
  const Eigen::Index d = positions_.rows();
  coefficients_.resize(6, (n - 1) * d);
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const double h = times_[k + 1] - times_[k];
    for (Eigen::Index i = 0; i < d; ++i) {
      const double p0 = positions_(i, k), p1 = positions_(i, k + 1);
      const double v0 = h * velocities_(i, k), v1 = h * velocities_(i, k + 1);
      const double a0 = h * h * accelerations_(i, k), a1 = h * h * accelerations_(i, k + 1);
      const double dp = p1 - p0;
      auto c = coefficients_.col(k * d + i);
      c(0) = p0;
      c(1) = v0;
      c(2) = 0.5 * a0;
      c(3) = 10.0 * dp - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
      c(4) = -15.0 * dp + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
      c(5) = 6.0 * dp - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1;
    }
  }
}

QuinticSpline QuinticSpline::fromSegmentDurations(const std::vector<double>& durations,
                                                  Eigen::MatrixXd positions,
                                                  Eigen::MatrixXd velocities,
                                                  Eigen::MatrixXd accelerations) {
  if (static_cast<Eigen::Index>(durations.size()) + 1 != positions.cols())
    detail::configError(kWhat, ": ", positions.cols(), " waypoints need ",
                        positions.cols() > 0 ? positions.cols() - 1 : 0,
                        " segment durations, got ", durations.size());
  std::vector<double> times(durations.size() + 1, 0.0);
  for (std::size_t i = 0; i < durations.size(); ++i) {
    if (!(std::isfinite(durations[i]) && durations[i] > 0.0))
      detail::configError(kWhat, ": segment duration ", i, " (ending at waypoint ", i + 1,
                          ") must be positive and finite (s), got ", durations[i]);
    times[i + 1] = times[i] + durations[i];
  }
  return QuinticSpline(std::move(times), std::move(positions), std::move(velocities),
                       std::move(accelerations));
}

void QuinticSpline::evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                             Eigen::Ref<Eigen::VectorXd> xdd) const noexcept {
  const Eigen::Index n = waypointCount();
  if (!(t >= times_.front()) || t > times_.back()) {  // hold (NaN holds the start)
    x = t > times_.back() ? positions_.col(n - 1) : positions_.col(0);
    xd.setZero();
    xdd.setZero();
    return;
  }
  // Segment k with times[k] <= t < times[k+1]; t = times[N-1] uses the last segment's end.
  const auto after = std::upper_bound(times_.begin(), times_.end(), t);
  const Eigen::Index k = std::min<Eigen::Index>(after - times_.begin() - 1, n - 2);
  const double h = times_[k + 1] - times_[k];
  const double u = (t - times_[k]) / h;
  const Eigen::Index d = dim();
  for (Eigen::Index i = 0; i < d; ++i) {
    const auto c = coefficients_.col(k * d + i);
    x(i) = c(0) + u * (c(1) + u * (c(2) + u * (c(3) + u * (c(4) + u * c(5)))));
    xd(i) = (c(1) + u * (2.0 * c(2) + u * (3.0 * c(3) + u * (4.0 * c(4) + u * 5.0 * c(5))))) / h;
    xdd(i) = (2.0 * c(2) + u * (6.0 * c(3) + u * (12.0 * c(4) + u * 20.0 * c(5)))) / (h * h);
  }
}

}  // namespace trispace
