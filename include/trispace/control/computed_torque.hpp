#pragma once
// The baselines of the paper's comparison (its refs [14], [31]; docs/baselines.md): computed-
// torque control followed by a tension distribution, the usual way cable robots are controlled.
//
// Joint space (ComputedTorqueJoint): the operational reference is turned into a joint reference
// by second-order inverse kinematics, integrated inside the controller from the first estimate,
//   qdd_ref = J+ b(q_ref, qdot_ref) + (I - J+ J)(-kd_ns qdot_ref - kp_ns (q_ref - q_initial)),
// with b the operational PD law of eq (18) at the reference state and J+ the damped weighted
// pseudo-inverse of the tri-space controller; then
//   qdd_d = qdd_ref + Kd (qdot_ref - qdot) + Kp (q_ref - q).
// Operational space (ComputedTorqueOperational): resolved acceleration at the estimate,
//   qdd_d = J+ b(q, qdot) + (I - J+ J)(-kd_ns qdot - kp_ns (q - q_initial)).
// Both then ask the generalized force w = M qdd_d + C + G of the actuation, B a = w, through the
// chosen tension distribution (control/tension_distribution.hpp) over a = [f; tau] within the
// model's bounds. All n rows of B a = w are imposed, the unactuated joints' (the MCDR's passive
// dofs, which only the cables drive) included: when the distribution succeeds, the model's
// acceleration is qdd_d exactly. When it fails (no actuation within bounds produces w) the last
// feasible actuation is kept, as the tri-space controller does, and the status says why:
// qp_infeasible (infeasible, or the closed forms out of bounds), qp_max_iterations, or
// numerical_failure (a rank-deficient B for the closed forms). theta is not used.

#include "trispace/control/controller.hpp"
#include "trispace/control/manipulability.hpp"
#include "trispace/model/data.hpp"

namespace trispace {

class ComputedTorqueController final : public Controller {
 public:
  // settings.type must be one of the computed-torque types. Throws ConfigError.
  ComputedTorqueController(const Model& model, const ControllerSettings& settings);

  StepStatus step(const VecX& q, const VecX& qdot, const Reference& ref, const VecX& theta, double Ts,
                  StepOutput& out) noexcept override;
  void reset() override;
  const Model& model() const override { return model_; }

  const TensionDistribution& distribution() const { return *distribution_; }
  DistributionStatus distributionStatus() const { return lastDistribution_; }
  // The desired joint acceleration qdd_d and generalized force w of the last step.
  const VecX& desiredAcceleration() const { return qddD_; }
  const VecX& wrench() const { return wrench_; }
  // Joint space: the inverse kinematics' reference state.
  const VecX& jointReference() const { return qRef_; }

 private:
  void nullSpaceStep(const Data& d, VecX& qdd) noexcept;
  void fallback(StepStatus status, bool modelValid, StepOutput& out) noexcept;

  const Model& model_;
  ControllerSettings settings_;
  bool joint_;
  Data data_, ikData_;
  DampedPseudoInverse pinv_;
  Manipulability manipulability_;
  std::unique_ptr<TensionDistribution> distribution_;
  DistributionStatus lastDistribution_ = DistributionStatus::Optimal;
  bool started_ = false;
  VecX qRef_, qdRef_, qddRef_, qddD_, wrench_, b_, eIk_, edotIk_, y_, v_, wqInv_, a_, lastFeasible_;
  Reference refAhead_;  // the reference within the period, for the inverse kinematics' substeps
  void inverseKinematicsAcceleration(const Reference& ref) noexcept;  // qddRef_ at (qRef_, qdRef_)
};

}  // namespace trispace
