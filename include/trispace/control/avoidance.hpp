#pragma once
// Avoidance of undesirable situations (paper Section V-B). Each term is a small object that, at
// the controller's current model state, yields
//   h(q) and dh/dq                       (the measure and its gradient),
//   a weight w(q) >= 0                   (its share of the avoiding acceleration, eq 36),
//   whether it is inside its hard region (then it adds one hard row, eqs 28-30).
// The controller turns these into qdd_A = sum_i w_i (k1_i dh_i/dq^T - qdot_p) / Ts (eq 32)
// and rows  -Ts dh/dq qdd <= dh/dq qdot_p - rate.  Nothing here allocates or throws.

#include <memory>
#include <string>
#include <vector>

#include "trispace/control/geometry.hpp"
#include "trispace/control/manipulability.hpp"

namespace trispace {

// What a term yields at one state.
struct AvoidanceState {
  double h = 0.0;
  VecX gradient;          // dh/dq (n)
  double weight = 0.0;    // w_i(q) of eq (36)
  bool hardActive = false;
};

// Parameters every term shares.
struct AvoidanceCommon {
  bool enabled = false;
  double k1 = 0.1;            // eq (32): strength of the position-level avoidance
  bool hard = false;          // add the hard row (eqs 28-30) inside the hard region
  double hardRate = 1e-3;     // epsilon of eq (28): minimum increase of h required there
};

class AvoidanceTerm {
 public:
  explicit AvoidanceTerm(const Model& model, AvoidanceCommon common);
  virtual ~AvoidanceTerm() = default;
  virtual const char* name() const noexcept = 0;
  // Evaluates at the Data of the last updateModel. noexcept, allocation-free.
  virtual void evaluate(const Model& model, const Data& data) noexcept = 0;
  // Forget what the term carries from step to step (a new run).
  virtual void reset() noexcept {}
  const AvoidanceState& state() const { return state_; }
  const AvoidanceCommon& common() const { return common_; }

 protected:
  AvoidanceCommon common_;
  AvoidanceState state_;
};

// Loss of manipulability, h = K(q) (eqs 33-34). Weight 1 (always prioritised, eq 37). Hard
// region: K <= hardMin + hardMargin.
struct ManipulabilitySettings {
  AvoidanceCommon common;
  double weight = 1.0;
  double hardMin = 0.02;
  double hardMargin = 0.03;
};

class ManipulabilityTerm final : public AvoidanceTerm {
 public:
  ManipulabilityTerm(const Model& model, const ManipulabilitySettings& settings);
  const char* name() const noexcept override { return "manipulability"; }
  void evaluate(const Model& model, const Data& data) noexcept override;
  void reset() noexcept override { measure_.resetWarmStart(); }

 private:
  ManipulabilitySettings settings_;
  Manipulability measure_;
};

// One element of an interference pair: a cable (all its straight segments) or a link segment
// (from the joint to the end location).
struct SegmentOwner {
  enum class Kind { Cable, Link } kind = Kind::Link;
  int index = 0;  // cable index (0-based) or link number (1-based)
};

// Cable-link (or link-link) interference, h = delta_min(q), the smallest distance over the
// listed pairs (paper V-B3b). Weight w = 1 / (1 + exp(lambda_w (delta_min - buffer))) (eq 37).
// Hard region: delta_min <= hardLimit + hardMargin.
struct InterferenceSettings {
  AvoidanceCommon common;
  std::vector<std::pair<SegmentOwner, SegmentOwner>> pairs;
  double buffer = 0.2;       // epsilon of eq (37), m
  double lambdaW = 100.0;    // steepness of the weight, 1/m
  double hardLimit = 0.1;    // m
  double hardMargin = 0.02;  // m
};

class InterferenceTerm final : public AvoidanceTerm {
 public:
  InterferenceTerm(const Model& model, const InterferenceSettings& settings);
  const char* name() const noexcept override { return "interference"; }
  void evaluate(const Model& model, const Data& data) noexcept override;
  // Every pair's current distance (same order as settings.pairs), for logs and plots.
  const VecX& pairDistances() const { return pairDistance_; }
  const InterferenceSettings& settings() const { return settings_; }

 private:
  struct Closest {
    SegmentDistance d;
    int segFirst = 0, segSecond = 0;  // which segment of each owner
  };
  Closest closest(const Model& model, const Data& data, const SegmentOwner& a, const SegmentOwner& b) const noexcept;
  void pointOnOwnerJacobian(const Model& model, const Data& data, const SegmentOwner& owner, int segment,
                            double param, const Vec3& point, Eigen::Ref<MatX> out) noexcept;
  InterferenceSettings settings_;
  VecX pairDistance_;
  MatX jacA_, jacB_, scratch_;
};

// Joint limits (eq 35, with buffers and the sign that pushes away from the limit):
//   h(q) = -1/2 sum_i max(0, q_i - (q_max,i - b_i))^2 + max(0, (q_min,i + b_i) - q_i)^2
// so that increasing h moves every joint out of its buffer b_i. Weight 1 while any joint is in
// its buffer, else 0. Hard region: a joint within hardMargin of its limit.
struct JointLimitSettings {
  AvoidanceCommon common;
  double bufferFraction = 0.1;  // b_i = fraction of the range (finite limits only)
  double weight = 1.0;
  double hardMargin = 0.01;     // rad or m
};

class JointLimitTerm final : public AvoidanceTerm {
 public:
  JointLimitTerm(const Model& model, const JointLimitSettings& settings);
  const char* name() const noexcept override { return "joint_limits"; }
  void evaluate(const Model& model, const Data& data) noexcept override;

 private:
  JointLimitSettings settings_;
  VecX buffer_;
};

}  // namespace trispace
