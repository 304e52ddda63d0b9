#pragma once
// Workspace analysis: conditions and metrics at one joint configuration q, as pure functions of
// (Model, q) evaluated by a PointEvaluator that owns every buffer (one per thread; evaluate()
// allocates nothing and never throws). Definitions and references: docs/workspace.md.
//
//   static           exists a in [a_min, a_max] with B(q) a = G(q) - sum_k J_k^T w_k
//                    (gravity and the optional external wrenches w_k), with its capacity margin
//                      margin = 1 - min_{B a = g} max_i |a_i - mid_i| / half_i
//                    (mid, half: centre and half-range of actuator i): 1 with every actuator at the
//                    middle of its range, 0 on the boundary of the feasible set, negative by the
//                    fraction of the half-ranges the bounds would have to grow. static <=> margin >= 0.
//   wrench closure   the cables span the torques of the dofs they drive (L_M, the columns of L for
//                    the passive dofs) with strictly positive forces: rank L_M = n_M and some f > 0
//                    has L_M^T f = 0. Tension factor TF = max_{f in null(L_M^T), f != 0} min f / max f
//                    (0 without closure, 1 when equal forces are internal).
//   interference     the smallest distance between two cable segments (of different cables, not
//                    meeting at a shared attachment point) and between a cable segment and a link
//                    segment (joint to end; the links a segment is attached to are left out);
//                    interference-free when it is above the threshold.
//   dexterity        K(q) (eqs 33-34, control/manipulability.hpp) and the condition number
//                    sigma_max / sigma_min of L_M.

#include <cstdint>
#include <memory>
#include <vector>

#include "trispace/control/manipulability.hpp"
#include "trispace/model/data.hpp"
#include "trispace/qp/linear_program.hpp"

namespace trispace {

// A wrench applied to a link: force and moment (world frame) at a point given in the link frame.
struct ExternalWrench {
  int link = 1;  // 1-based
  Vec3 point = Vec3::Zero();
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
};

// Which conditions to evaluate (bits of WorkspaceSettings::conditions).
enum WorkspaceCondition : unsigned {
  kStatic = 1u << 0,
  kWrenchClosure = 1u << 1,
  kInterference = 1u << 2,
  kDexterity = 1u << 3,
  kAllConditions = kStatic | kWrenchClosure | kInterference | kDexterity,
};

struct WorkspaceSettings {
  unsigned conditions = kAllConditions;
  std::vector<ExternalWrench> wrenches;
  double interferenceThreshold = 0.01;  // m
  // Numerical slack of the LP conditions: static when margin >= -tolerance, closure when TF > tolerance.
  double tolerance = 1e-9;
};

// Conditions and metrics at one point; NaN (and false) for conditions not evaluated. A plain
// struct of fixed size, so ranks exchange it as bytes.
struct PointResult {
  double position[3] = {0, 0, 0};  // the operational point (first position-carrying space), world
  double capacityMargin = 0, tensionFactor = 0, minDistance = 0, manipulability = 0, conditionNumber = 0;
  std::uint8_t staticFeasible = 0, wrenchClosure = 0, interferenceFree = 0, pad = 0;
};

class PointEvaluator {
 public:
  // Throws std::invalid_argument for a wrench on a link the model does not have.
  PointEvaluator(const Model& model, const WorkspaceSettings& settings);
  ~PointEvaluator();

  void evaluate(const Eigen::Ref<const VecX>& q, PointResult& out) noexcept;

  // The parts, each after evaluate()'s model update (public for tests and benchmarks).
  const Data& data() const { return data_; }
  // The static margin (-inf when B a = g has no solution at all).
  double capacityMargin() noexcept;
  double tensionFactor() noexcept;
  double minDistance() const noexcept;

 private:
  void updateTerms(const Eigen::Ref<const VecX>& q) noexcept;

  const Model& model_;
  WorkspaceSettings settings_;
  Data data_;
  VecX g_, mid_, half_, spatialForce_;
  LinearProgram margin_;   // z = (v, s), a = mid + half .* v
  LinearProgram closure_;  // z = (f, t)
  Manipulability manipulability_;
  int opLink_ = 0;
  Vec3 opOffset_ = Vec3::Zero();
  // Interference pairs, fixed by the model: segment = (cable, first attachment index of it).
  struct CableSegment { int cable, attachment; int linkA, linkB; };
  std::vector<CableSegment> segments_;
  std::vector<int> links_;  // 1-based links with a segment of nonzero length
};

}  // namespace trispace
