#include "trispace/robots/sim/physics.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <random>

#include "trispace/dynamics/dynamics.hpp"

namespace trispace {

bool RobotMismatch::any() const {
  return massScale.size() > 0 || inertiaScale.size() > 0 || !comOffset.empty() || attachmentOffset > 0.0;
}

Model robotTruthModel(const Model& model, const PlantSettings& plant, const RobotMismatch& mismatch) {
  Model truth = perturbedModel(model, plant);
  for (int k = 0; k < truth.numLinks(); ++k) {
    Link& link = truth.links[k];
    if (mismatch.massScale.size()) link.mass *= mismatch.massScale[k];
    if (mismatch.inertiaScale.size()) link.inertia *= mismatch.inertiaScale[k];
    if (!mismatch.comOffset.empty()) link.com += mismatch.comOffset[k];
  }
  if (mismatch.attachmentOffset > 0.0) {
    std::mt19937_64 rng(mismatch.seed);
    std::uniform_real_distribution<double> u(-mismatch.attachmentOffset, mismatch.attachmentOffset);
    for (Cable& cable : truth.cables)
      for (Attachment& a : cable.attachments)
        for (int i = 0; i < 3; ++i) a.location[i] += u(rng);
  }
  // Masses stay positive and inertias positive definite (scales are positive), attachments are
  // plain points: the finalized tables stay valid.
  return truth;
}

LoadCellFilter::LoadCellFilter(int cables, int length)
    : first_(MatX::Zero(cables, std::max(length, 1))),
      second_(MatX::Zero(cables, std::max(length, 1))),
      sum1_(VecX::Zero(cables)),
      sum2_(VecX::Zero(cables)),
      mean1_(VecX::Zero(cables)),
      out_(VecX::Zero(cables)) {}

void LoadCellFilter::reset(const VecX& value) noexcept {
  const double n = static_cast<double>(first_.cols());
  for (Eigen::Index j = 0; j < first_.cols(); ++j) first_.col(j) = value, second_.col(j) = value;
  sum1_ = n * value;
  sum2_ = n * value;
  out_ = value;
  head_ = 0;
}

void LoadCellFilter::push(const VecX& stepMean) noexcept {
  const double n = static_cast<double>(first_.cols());
  sum1_ += stepMean - first_.col(head_);
  first_.col(head_) = stepMean;
  mean1_ = sum1_ / n;
  sum2_ += mean1_ - second_.col(head_);
  second_.col(head_) = mean1_;
  out_ = sum2_ / n;
  head_ = (head_ + 1) % static_cast<int>(first_.cols());
}

WinchDrives::WinchDrives(const RobotDrive& drive, int cables)
    : theta(VecX::Zero(cables)), omega(VecX::Zero(cables)), z(VecX::Zero(cables)), tau(VecX::Zero(cables)),
      w0(VecX::Zero(cables)), d_(drive) {}

void WinchDrives::reset(const VecX& w) noexcept {
  w0 = w;
  theta.setZero();
  omega.setZero();
  z.setZero();
  tau.setZero();
}

void WinchDrives::lengths(const VecX& th, const VecX& om, VecX& w, VecX& wdot) const noexcept {
  w = w0 - d_.drumRadius * th;
  wdot = -d_.drumRadius * om;
}

double WinchDrives::torque(int i, double th, double om, double zi, double wRef, double wRefRate,
                           double& dz) const noexcept {
  const double r = d_.drumRadius;
  const double thetaRef = (w0[i] - wRef) / r;
  const double omegaRef = d_.positionGain * (thetaRef - th) + (d_.velocityFeedforward ? -wRefRate / r : 0.0);
  const double e = omegaRef - om;
  const double demand = d_.velocityGain * e + d_.velocityIntegralGain * zi;
  const double limit = d_.torqueMax();
  // Anti-windup: the integral stops growing while the limit holds the torque in its direction.
  dz = (std::abs(demand) > limit && demand * e > 0.0) ? 0.0 : e;
  return std::clamp(demand, -limit, limit);
}

double WinchDrives::acceleration(double t, double T, double om) const noexcept {
  return (t - d_.drumRadius * T - d_.viscous * om - d_.coulomb * std::tanh(om / d_.velocityEpsilon)) / d_.inertia();
}

ElasticCableArm::ElasticCableArm(const Model& truth, const RobotSettings& settings)
    : truth_(truth),
      settings_(settings),
      T_(VecX::Zero(truth.m)),
      f_(VecX::Zero(truth.m)),
      a_(VecX::Zero(truth.m + truth.p)),
      rk4_(truth.n),
      ws_(truth.m),
      y_(2 * truth.n + 3 * truth.m),
      y0_(y_.size()),
      k_{VecX(y_.size()), VecX(y_.size()), VecX(y_.size()), VecX(y_.size())},
      ys_(y_.size()),
      qs_(truth.n),
      vs_(truth.n),
      qdd_(truth.n),
      wd_(truth.m),
      wdotd_(truth.m) {}

void ElasticCableArm::forces(const Data& data, const VecX& qdot, const VecX& w, const VecX& wdot, VecX& T,
                             VecX& f) const noexcept {
  const double k = settings_.cables.stiffness, c = settings_.cables.damping;
  for (int i = 0; i < truth_.m; ++i) {
    const double v = data.L.row(i).dot(qdot);
    T[i] = std::max(0.0, k * (data.l[i] - w[i]) + c * (v - wdot[i]));
    f[i] = settings_.friction.side == FrictionSide::Arm ? std::max(0.0, T[i] + routingFriction(settings_.friction, v))
                                                         : T[i];
  }
}

void ElasticCableArm::acceleration(Data& data, const VecX& q, const VecX& v, const VecX& w, const VecX& wdot,
                                   VecX& qdd) noexcept {
  updateDynamics(truth_, data, q, v);
  forces(data, v, w, wdot, T_, f_);
  a_.head(truth_.m) = f_;
  forwardDynamics(truth_, data, a_, qdd);
}

bool ElasticCableArm::step(Data& data, VecX& q, VecX& qdot, const VecX& w, const VecX& wdot, double h) noexcept {
  // The winches move linearly over the step: w(t) = w + wdot t.
  return rk4_(q, qdot, h, [&](double c, const VecX& qs, const VecX& vs, VecX& qdd) noexcept {
    if (c == 0.0) return acceleration(data, qs, vs, w, wdot, qdd);
    ws_ = w + c * h * wdot;
    acceleration(data, qs, vs, ws_, wdot, qdd);
  });
}

void ElasticCableArm::driven(Data& data, const WinchDrives& drives, const VecX& y, const VecX& wRef,
                             const VecX& wRefRate, double t, VecX& dy) noexcept {
  const int n = truth_.n, m = truth_.m;
  qs_ = y.segment(0, n);
  vs_ = y.segment(n, n);
  for (int i = 0; i < m; ++i) {
    wd_[i] = drives.w0[i] - drives.settings().drumRadius * y[2 * n + i];
    wdotd_[i] = -drives.settings().drumRadius * y[2 * n + m + i];
  }
  updateDynamics(truth_, data, qs_, vs_);
  forces(data, vs_, wd_, wdotd_, T_, f_);
  a_.head(m) = f_;
  forwardDynamics(truth_, data, a_, qdd_);
  dy.segment(0, n) = vs_;
  dy.segment(n, n) = qdd_;
  for (int i = 0; i < m; ++i) {
    const double th = y[2 * n + i], om = y[2 * n + m + i], zi = y[2 * n + 2 * m + i];
    double dz = 0.0;
    const double tau = drives.torque(i, th, om, zi, wRef[i] + t * wRefRate[i], wRefRate[i], dz);
    dy[2 * n + i] = om;
    dy[2 * n + m + i] = drives.acceleration(tau, drumLoad(settings_.friction, T_[i], wdotd_[i]), om);
    dy[2 * n + 2 * m + i] = dz;
  }
}

bool ElasticCableArm::step(Data& data, VecX& q, VecX& qdot, WinchDrives& drives, const VecX& wRef,
                           const VecX& wRefRate, double h) noexcept {
  const int n = truth_.n, m = truth_.m;
  y0_ << q, qdot, drives.theta, drives.omega, drives.z;
  driven(data, drives, y0_, wRef, wRefRate, 0.0, k_[0]);
  ys_ = y0_ + 0.5 * h * k_[0];
  driven(data, drives, ys_, wRef, wRefRate, 0.5 * h, k_[1]);
  ys_ = y0_ + 0.5 * h * k_[1];
  driven(data, drives, ys_, wRef, wRefRate, 0.5 * h, k_[2]);
  ys_ = y0_ + h * k_[2];
  driven(data, drives, ys_, wRef, wRefRate, h, k_[3]);
  y_ = y0_ + (h / 6.0) * (k_[0] + 2.0 * k_[1] + 2.0 * k_[2] + k_[3]);
  if (!y_.allFinite()) return false;
  q = y_.segment(0, n);
  qdot = y_.segment(n, n);
  drives.theta = y_.segment(2 * n, m);
  drives.omega = y_.segment(2 * n + m, m);
  drives.z = y_.segment(2 * n + 2 * m, m);
  // The torques at the new state (what the driver's current reads), against the reference at h.
  for (int i = 0; i < m; ++i) {
    double dz = 0.0;
    drives.tau[i] = drives.torque(i, drives.theta[i], drives.omega[i], drives.z[i], wRef[i] + h * wRefRate[i],
                                  wRefRate[i], dz);
  }
  return true;
}

double ElasticCableArm::stableRate(Data& data, const VecX& q) const {
  updateDynamics(truth_, data, q, VecX::Zero(truth_.n));
  // The cables' stiffness seen by the joints: K = L M^-1 L^T (per unit of cable stiffness).
  const MatX MinvLt = data.Mllt.solve(data.L.transpose());
  const MatX K = data.L * MinvLt;
  const double lambda = Eigen::SelfAdjointEigenSolver<MatX>(K, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  const RobotFriction& fr = settings_.friction;
  const double frictionSlope = fr.viscous + fr.coulomb / fr.velocityEpsilon;  // N s/m at rest
  const bool atArm = fr.side == FrictionSide::Arm;
  const double omega = std::sqrt(settings_.cables.stiffness * lambda);
  const double gamma = (settings_.cables.damping + (atArm ? frictionSlope : 0.0)) * lambda;
  // The pose changes the rates by a factor of a few over the workspace: a margin of 2.
  double rate = 2.0 * std::max(omega, gamma);
  const RobotDrive& d = settings_.winch.drive;
  if (d.enabled) {
    // The drum's own modes: the cable's stiffness on it, its loop and the Coulomb terms' slopes.
    const double J = d.inertia(), r = d.drumRadius;
    const double drumSpring = std::sqrt((settings_.cables.stiffness * r * r + d.velocityIntegralGain) / J);
    const double drumDamping = (d.velocityGain + d.viscous + d.coulomb / d.velocityEpsilon +
                                (settings_.cables.damping + (atArm ? 0.0 : frictionSlope)) * r * r) / J +
                               d.positionGain;
    rate = std::max(rate, 2.0 * std::max(drumSpring, drumDamping));
  }
  return rate;
}

}  // namespace trispace
