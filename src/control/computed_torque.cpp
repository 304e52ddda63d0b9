#include "trispace/control/computed_torque.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "trispace/dynamics/dynamics.hpp"

namespace trispace {

namespace {

VecX jointGain(const VecX& v, int n, double value, const char* name) {
  if (v.size() == 0) return VecX::Constant(n, value);
  if (v.size() != n || !v.allFinite() || (v.array() <= 0.0).any())
    throw ConfigError(std::string("controller.computed_torque.") + name + ": expected " + std::to_string(n) +
                      " positive finite values");
  return v;
}

StepStatus stepStatusOf(DistributionStatus s) {
  switch (s) {
    case DistributionStatus::Optimal: return StepStatus::Ok;
    case DistributionStatus::Infeasible:
    case DistributionStatus::OutOfBounds: return StepStatus::QpInfeasible;
    case DistributionStatus::MaxIterations: return StepStatus::QpMaxIterations;
    case DistributionStatus::RankDeficient: return StepStatus::NumericalFailure;
    case DistributionStatus::InvalidInput: return StepStatus::QpFailed;
  }
  return StepStatus::QpFailed;
}

}  // namespace

// Second-order inverse kinematics at the reference state: qddRef_ = J+ b(qRef_, qdRef_) with
// the null-space term.
void ComputedTorqueController::inverseKinematicsAcceleration(const Reference& ref) noexcept {
  linkPoses(model_, ikData_, qRef_);
  linkVelocities(model_, ikData_, qdRef_);
  operationalPose(model_, ikData_);
  operationalJacobian(model_, ikData_);
  operationalBias(model_, ikData_);
  operationalPdLaw(model_, ikData_, ref, settings_.kp, settings_.kd, eIk_, edotIk_, y_);
  pinv_.factor(ikData_.Jtask, wqInv_);
  pinv_.apply(y_, qddRef_);
  nullSpaceStep(ikData_, qddRef_);
}

ComputedTorqueController::ComputedTorqueController(const Model& model, const ControllerSettings& settings)
    : model_(model),
      settings_(withSharedDefaults(model, settings)),
      joint_(settings.type == ControllerType::ComputedTorqueJoint),
      data_(model),
      ikData_(model),
      pinv_(model.r, model.n, settings.pinvEpsilon, settings.pinvDamping),
      manipulability_(model, true),
      distribution_(makeTensionDistribution(settings.computedTorque.distribution, model)),
      qRef_(VecX::Zero(model.n)),
      qdRef_(VecX::Zero(model.n)),
      qddRef_(VecX::Zero(model.n)),
      qddD_(VecX::Zero(model.n)),
      wrench_(VecX::Zero(model.n)),
      b_(VecX::Zero(model.r)),
      eIk_(VecX::Zero(model.r)),
      edotIk_(VecX::Zero(model.r)),
      y_(VecX::Zero(model.r)),
      v_(VecX::Zero(model.n)),
      a_(VecX::Zero(model.m + model.p)),
      lastFeasible_(restingActuation(model)),
      refAhead_(model.r) {
  if (settings.type != ControllerType::ComputedTorqueJoint && settings.type != ControllerType::ComputedTorqueOperational)
    throw ConfigError("controller: ComputedTorqueController needs a computed-torque control.type");
  ComputedTorqueSettings& ct = settings_.computedTorque;
  if (!(ct.nullSpaceKp >= 0.0) || !(ct.nullSpaceKd >= 0.0) || !std::isfinite(ct.nullSpaceKp) ||
      !std::isfinite(ct.nullSpaceKd))
    throw ConfigError("controller.computed_torque.null_space: kp and kd must be finite and >= 0");
  ct.jointKp = jointGain(ct.jointKp, model.n, 200.0, "joint_kp");
  ct.jointKd = jointGain(ct.jointKd, model.n, 28.0, "joint_kd");
  wqInv_ = settings_.wq.cwiseInverse();
}

void ComputedTorqueController::reset() {
  started_ = false;
  distribution_->reset();
  manipulability_.resetWarmStart();
  lastFeasible_ = restingActuation(model_);
  lastDistribution_ = DistributionStatus::Optimal;
}

void ComputedTorqueController::nullSpaceStep(const Data& d, VecX& qdd) noexcept {
  // qdd += (I - J+ J) v, v = -kd qdot - kp (q - q_initial), with J+ factorised at d.
  const ComputedTorqueSettings& ct = settings_.computedTorque;
  v_.noalias() = -ct.nullSpaceKd * d.qdot;
  v_.noalias() -= ct.nullSpaceKp * (d.q - model_.qInitial);
  qdd += v_;
  pinv_.subtractRangePart(d.Jtask, v_, qdd);
}

void ComputedTorqueController::fallback(StepStatus status, bool modelValid, StepOutput& out) noexcept {
  fallbackActuation(model_, data_, lastFeasible_, status, modelValid, out);
}

StepStatus ComputedTorqueController::step(const VecX& q, const VecX& qdot, const Reference& ref, const VecX& theta,
                                          double Ts, StepOutput& out) noexcept {
  (void)theta;  // the baselines have no learnable parameters
  const auto start = std::chrono::steady_clock::now();
  const Model& model = model_;
  const int na = model.m + model.p;
  auto finish = [&](StepStatus status) { return finishStep(start, status, out); };
  if (!beginStep(model, out)) return finish(StepStatus::InvalidInput);
  if (!validStepInputs(model, q, qdot, ref, Ts)) {
    fallback(StepStatus::InvalidInput, false, out);
    return finish(StepStatus::InvalidInput);
  }
  if (!updateModelChecked(model, data_, q, qdot)) {
    fallback(StepStatus::InvalidInput, false, out);
    return finish(StepStatus::InvalidInput);
  }
  out.x = data_.x;
  operationalPdLaw(model, data_, ref, settings_.kp, settings_.kd, out.e, out.edot, b_);

  if (joint_) {
    // Second-order inverse kinematics at the reference state, then the joint PD around it.
    if (!started_) {
      qRef_ = q;
      qdRef_ = qdot;
      started_ = true;
    }
    inverseKinematicsAcceleration(ref);
    const ComputedTorqueSettings& ct = settings_.computedTorque;
    qddD_ = qddRef_;
    qddD_ += ct.jointKd.cwiseProduct(qdRef_ - qdot);
    qddD_ += ct.jointKp.cwiseProduct(qRef_ - q);
    // The reference moves on over one period by semi-implicit Euler, in substeps short enough for
    // the operational PD it follows (kd h <= 1 and sqrt(kp) h <= 1): over a whole period, the
    // hardware helix's gains (kd 282, kp 20000 at 100 Hz: kd Ts = 2.8) make it diverge. Within
    // the period the reference is extrapolated to second order.
    const double rate = std::max(settings_.kd.maxCoeff(), std::sqrt(settings_.kp.maxCoeff())) * Ts;
    const int substeps = std::clamp(static_cast<int>(std::ceil(rate)), 1, 64);
    const double h = Ts / substeps;
    for (int s = 0; s < substeps; ++s) {
      if (s > 0) {
        const double t = s * h;
        refAhead_.x = ref.x + t * ref.xd + (0.5 * t * t) * ref.xdd;
        refAhead_.xd = ref.xd + t * ref.xdd;
        refAhead_.xdd = ref.xdd;
        inverseKinematicsAcceleration(refAhead_);
      }
      qdRef_ += h * qddRef_;
      qRef_ += h * qdRef_;
    }
  } else {
    // Resolved acceleration: J qdd_d = b at the estimate, the null space stabilised.
    pinv_.factor(data_.Jtask, wqInv_);
    pinv_.apply(b_, qddD_);
    nullSpaceStep(data_, qddD_);
  }
  // The generalized force the actuation must produce: B a = M qdd_d + C + G.
  wrench_.noalias() = data_.M * qddD_;
  wrench_ += data_.C;
  wrench_ += data_.G;
  out.manipulability = settings_.monitorManipulability ? manipulability_.evaluate(model, data_, false)
                                                       : std::numeric_limits<double>::quiet_NaN();
  out.minDistance = std::numeric_limits<double>::quiet_NaN();
  if (!pinv_.ok() || !qddD_.allFinite() || !wrench_.allFinite() || !data_.B.allFinite() ||
      (joint_ && (!qRef_.allFinite() || !qdRef_.allFinite()))) {
    if (joint_) started_ = false;  // start the reference again from the next estimate
    fallback(StepStatus::NumericalFailure, true, out);
    return finish(StepStatus::NumericalFailure);
  }
  lastDistribution_ = distribution_->solve(data_.B, wrench_, a_);
  if (lastDistribution_ == DistributionStatus::Optimal) {
    out.a = a_;
    lastFeasible_ = a_;
    forwardDynamics(model, data_, out.a, out.qdd);
    out.status = StepStatus::Ok;
    for (int i = 0; i < na; ++i)
      if (out.a[i] <= model.aMin[i] || out.a[i] >= model.aMax[i]) ++out.activeBounds;
  } else {
    fallback(stepStatusOf(lastDistribution_), true, out);
  }
  out.gt = (out.qdd - qddD_).squaredNorm();
  out.gf = out.a.dot(settings_.wa.cwiseProduct(out.a));
  out.ga = 0.0;
  return finish(out.status);
}

}  // namespace trispace
