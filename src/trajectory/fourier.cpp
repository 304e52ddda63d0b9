#include "trispace/trajectory/fourier.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "trispace/base/errors.hpp"
#include "trispace/kinematics/kinematics.hpp"
#include "trispace/model/data.hpp"

namespace trispace {

namespace {

double omega(const FourierCoefficients& c) { return 2.0 * std::numbers::pi / c.period; }

}  // namespace

void fourierRestAtStart(FourierCoefficients& c, const Eigen::VectorXd& start) {
  const Eigen::Index H = c.a.cols();
  if (H < 1 || c.b.cols() != H || c.a.rows() != start.size() || c.b.rows() != start.size())
    throw ConfigError("fourier series: a and b must both be n x H with H >= 1 and n = " + std::to_string(start.size()));
  const double w = omega(c);
  c.q0 = start;
  for (Eigen::Index j = 0; j < start.size(); ++j) {
    c.a(j, 0) = -c.a.row(j).tail(H - 1).sum();
    double lb = 0.0;
    for (Eigen::Index l = 1; l < H; ++l) lb += static_cast<double>(l + 1) * c.b(j, l);
    c.b(j, 0) = -lb;
    // q(0) = q0 - sum_l b_jl / (w l)
    for (Eigen::Index l = 0; l < H; ++l) c.q0[j] += c.b(j, l) / (w * static_cast<double>(l + 1));
  }
}

JointFourier::JointFourier(FourierCoefficients coefficients, int periods) : c_(std::move(coefficients)), periods_(periods) {
  const Eigen::Index n = c_.q0.size(), H = c_.a.cols();
  if (n < 1) throw ConfigError("fourier series: q0 is empty");
  if (H < 1 || c_.a.rows() != n || c_.b.rows() != n || c_.b.cols() != H)
    throw ConfigError("fourier series: a and b must both be " + std::to_string(n) + " x H (H >= 1 harmonics), got " +
                      std::to_string(c_.a.rows()) + " x " + std::to_string(c_.a.cols()) + " and " +
                      std::to_string(c_.b.rows()) + " x " + std::to_string(c_.b.cols()));
  if (!(c_.period > 0.0) || !std::isfinite(c_.period))
    throw ConfigError("fourier series: the period must be positive, got " + std::to_string(c_.period));
  if (periods_ < 1) throw ConfigError("fourier series: periods must be at least 1, got " + std::to_string(periods_));
  if (!c_.q0.allFinite() || !c_.a.allFinite() || !c_.b.allFinite())
    throw ConfigError("fourier series: q0, a and b must be finite");
  const double w = omega(c_);
  const double scale = std::max({1.0, c_.a.cwiseAbs().maxCoeff(), c_.b.cwiseAbs().maxCoeff()});
  for (Eigen::Index j = 0; j < n; ++j) {
    const double v0 = c_.a.row(j).sum();
    double a0 = 0.0;
    for (Eigen::Index l = 0; l < H; ++l) a0 += static_cast<double>(l + 1) * c_.b(j, l);
    if (std::abs(v0) > 1e-9 * scale || std::abs(a0) > 1e-9 * scale * H)
      throw ConfigError("fourier series: joint " + std::to_string(j) +
                        " does not start at rest (qdot(0) = sum_l a_jl = " + std::to_string(v0) +
                        ", qdd(0) = w_f sum_l l b_jl = " + std::to_string(w * a0) +
                        "); a reference must start at rest (trispace excite writes such coefficients)");
  }
}

void JointFourier::evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                            Eigen::Ref<Eigen::VectorXd> qdd) const noexcept {
  const bool outside = !(t > 0.0) || t >= duration();  // NaN: the start
  const double tt = !(t > 0.0) ? 0.0 : (t >= duration() ? duration() : t);
  const double w = omega(c_);
  q = c_.q0;
  qd.setZero();
  qdd.setZero();
  for (Eigen::Index l = 0; l < c_.a.cols(); ++l) {
    const double wl = w * static_cast<double>(l + 1), s = std::sin(wl * tt), co = std::cos(wl * tt);
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      const double a = c_.a(j, l), b = c_.b(j, l);
      q[j] += (a * s - b * co) / wl;
      qd[j] += a * co + b * s;
      qdd[j] += wl * (b * co - a * s);
    }
  }
  if (outside) {
    qd.setZero();
    qdd.setZero();
  }
}

QuinticSpline operationalReference(const Model& model, const Trajectory& joint, double knotStep) {
  if (joint.dim() != model.n)
    throw ConfigError("operational reference: the joint trajectory has dim " + std::to_string(joint.dim()) +
                      " but the model has n = " + std::to_string(model.n));
  if (!(knotStep > 0.0)) throw ConfigError("operational reference: the knot step must be positive");
  const double T = joint.duration();
  // A bound on the knots (a file's duration and knot step alone could ask for 1e12 of them).
  constexpr double kMaxKnots = 1e7;
  if (!(T / knotStep < kMaxKnots))
    throw ConfigError("operational reference: " + std::to_string(T) + " s at a knot step of " + std::to_string(knotStep) +
                      " s makes more than 1e7 knots; take a longer knot step or fewer periods");
  const int knots = std::max(2, static_cast<int>(std::ceil(T / knotStep - 1e-9)) + 1);
  std::vector<double> times(static_cast<size_t>(knots));
  Eigen::MatrixXd x(model.r, knots), xd(model.r, knots), xdd(model.r, knots);
  Data data(model);
  Eigen::VectorXd q(model.n), qd(model.n), qdd(model.n);
  for (int k = 0; k < knots; ++k) {
    const double t = k + 1 == knots ? T : k * T / (knots - 1);
    times[static_cast<size_t>(k)] = t;
    joint.evaluate(t, q, qd, qdd);
    linkPoses(model, data, q);
    linkVelocities(model, data, qd);
    operationalPose(model, data);
    operationalJacobian(model, data);
    operationalBias(model, data);
    x.col(k) = data.x;
    xd.col(k) = data.J * qd;
    xdd.col(k) = data.J * qdd + data.Jdot_qdot;
  }
  return QuinticSpline(std::move(times), std::move(x), std::move(xd), std::move(xdd));
}

}  // namespace trispace
