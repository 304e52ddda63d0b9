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

ElasticCableArm::ElasticCableArm(const Model& truth, const RobotSettings& settings)
    : truth_(truth),
      settings_(settings),
      T_(VecX::Zero(truth.m)),
      f_(VecX::Zero(truth.m)),
      a_(VecX::Zero(truth.m + truth.p)),
      rk4_(truth.n),
      ws_(truth.m) {}

void ElasticCableArm::forces(const Data& data, const VecX& qdot, const VecX& w, const VecX& wdot, VecX& T,
                             VecX& f) const noexcept {
  const double k = settings_.cables.stiffness, c = settings_.cables.damping;
  for (int i = 0; i < truth_.m; ++i) {
    const double v = data.L.row(i).dot(qdot);
    T[i] = std::max(0.0, k * (data.l[i] - w[i]) + c * (v - wdot[i]));
    f[i] = std::max(0.0, T[i] + routingFriction(settings_.friction, v));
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

int ElasticCableArm::stableSubsteps(Data& data, const VecX& q, double dt) const {
  updateDynamics(truth_, data, q, VecX::Zero(truth_.n));
  // The cables' stiffness seen by the joints: K = L M^-1 L^T (per unit of cable stiffness).
  const MatX MinvLt = data.Mllt.solve(data.L.transpose());
  const MatX K = data.L * MinvLt;
  const double lambda = Eigen::SelfAdjointEigenSolver<MatX>(K, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  const RobotFriction& fr = settings_.friction;
  const double omega = std::sqrt(settings_.cables.stiffness * lambda);
  const double gamma = (settings_.cables.damping + fr.viscous + fr.coulomb / fr.velocityEpsilon) * lambda;
  // The pose changes the rates by a factor of a few over the workspace: a margin of 2.
  const double rate = 2.0 * std::max(omega, gamma);
  return std::max(1, static_cast<int>(std::ceil(rate * dt)));
}

}  // namespace trispace
