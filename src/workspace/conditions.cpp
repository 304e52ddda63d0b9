#include "trispace/workspace/conditions.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "trispace/control/geometry.hpp"
#include "trispace/dynamics/dynamics.hpp"

namespace trispace {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

PointEvaluator::PointEvaluator(const Model& model, const WorkspaceSettings& settings)
    : model_(model),
      settings_(settings),
      data_(model),
      g_(model.n),
      mid_((model.aMin + model.aMax) / 2),
      half_((model.aMax - model.aMin) / 2),
      spatialForce_(6),
      margin_(model.m + model.p + 1, model.n, 2 * (model.m + model.p)),
      closure_(model.m + 1, static_cast<int>(model.passiveDofs.size()), model.m),
      manipulability_(model) {
  for (const auto& w : settings_.wrenches)
    if (w.link < 1 || w.link > model.numLinks())
      throw std::invalid_argument("external wrench on link " + std::to_string(w.link) + ": the model has links 1.." +
                                  std::to_string(model.numLinks()));
  // Margin LP: minimise s subject to B diag(half) v = g - B mid, |v_i| <= s.
  const int k = model.m + model.p;
  qp::Problem& pm = margin_.problem();
  pm.Ain.setZero();
  for (int i = 0; i < k; ++i) {
    pm.Ain(2 * i, i) = 1.0;
    pm.Ain(2 * i + 1, i) = -1.0;
    pm.Ain(2 * i, k) = pm.Ain(2 * i + 1, k) = -1.0;
  }
  pm.bin.setZero();
  pm.lb[k] = 0.0;
  margin_.cost.setZero();
  margin_.cost[k] = 1.0;
  // Closure LP: maximise t subject to L_M^T f = 0, t <= f_i, 0 <= f, t <= 1.
  qp::Problem& pc = closure_.problem();
  pc.Ain.setZero();
  for (int i = 0; i < model.m; ++i) {
    pc.Ain(i, i) = -1.0;
    pc.Ain(i, model.m) = 1.0;
  }
  pc.bin.setZero();
  pc.lb.setZero();
  pc.ub.setOnes();
  pc.beq.setZero();
  closure_.cost.setZero();
  closure_.cost[model.m] = -1.0;

  for (size_t s = 0; s < model.opSpaces.size() && opLink_ == 0; ++s)
    if (model.opSpaces[s].kind != OpSpaceKind::Orientation) {
      opLink_ = model.opSpaces[s].link;
      opOffset_ = model.opSpaces[s].offset;
    }
  if (opLink_ == 0) {
    opLink_ = model.numLinks();
    opOffset_ = model.links.back().end;
  }
  for (int c = 0; c < model.m; ++c) {
    const auto& att = model.cables[c].attachments;
    for (size_t j = 0; j + 1 < att.size(); ++j)
      segments_.push_back({c, static_cast<int>(j), att[j].link, att[j + 1].link});
  }
  for (int k1 = 1; k1 <= model.numLinks(); ++k1)
    if (model.links[k1 - 1].end.norm() > 0.0) links_.push_back(k1);
}

PointEvaluator::~PointEvaluator() = default;

void PointEvaluator::updateTerms(const Eigen::Ref<const VecX>& q) noexcept {
  updateCableKinematics(model_, data_, q);
  compositeInertias(model_, data_);
  gravityTerms(model_, data_);
  actuationMatrix(model_, data_);
}

double PointEvaluator::capacityMargin() noexcept {
  // g = G - sum_k J_k^T w_k, with J_k^T w_k = S^T [n_O; f] over the dofs that move link k.
  g_ = data_.G;
  for (const auto& w : settings_.wrenches) {
    const Vec3 p = pointWorld(data_, w.link, w.point);
    spatialForce_.head<3>() = w.moment + p.cross(w.force);
    spatialForce_.tail<3>() = w.force;
    for (int i : model_.linkSupport[w.link - 1]) g_[i] -= data_.S.col(i).dot(spatialForce_);
  }
  const int k = model_.m + model_.p;
  qp::Problem& pm = margin_.problem();
  for (int i = 0; i < k; ++i) pm.Aeq.col(i) = data_.B.col(i) * half_[i];
  pm.beq = g_;
  pm.beq.noalias() -= data_.B * mid_;
  const qp::Status status = margin_.solve();
  if (status != qp::Status::Optimal) return -kInf;
  return 1.0 - margin_.z()[k];
}

double PointEvaluator::tensionFactor() noexcept {
  const auto& dofs = model_.passiveDofs;
  if (dofs.empty()) return kNaN;
  qp::Problem& pc = closure_.problem();
  for (size_t j = 0; j < dofs.size(); ++j) pc.Aeq.row(static_cast<Eigen::Index>(j)).head(model_.m) = data_.L.col(dofs[j]).transpose();
  if (closure_.solve() != qp::Status::Optimal) return 0.0;
  return std::max(0.0, closure_.z()[model_.m]);
}

double PointEvaluator::minDistance() const noexcept {
  double best = kInf;
  const auto& pts = data_.attachmentWorld;
  const auto& first = data_.cableFirstAttachment;
  auto ends = [&](const CableSegment& s, Vec3& a, Vec3& b) {
    a = pts[first[s.cable] + s.attachment];
    b = pts[first[s.cable] + s.attachment + 1];
  };
  Vec3 a0, a1, b0, b1;
  for (size_t i = 0; i < segments_.size(); ++i) {
    ends(segments_[i], a0, a1);
    for (size_t j = i + 1; j < segments_.size(); ++j) {
      if (segments_[j].cable == segments_[i].cable) continue;
      ends(segments_[j], b0, b1);
      // Cables that share an attachment point meet there by design.
      if ((a0 - b0).norm() < 1e-9 || (a0 - b1).norm() < 1e-9 || (a1 - b0).norm() < 1e-9 || (a1 - b1).norm() < 1e-9)
        continue;
      best = std::min(best, segmentDistance(a0, a1, b0, b1).distance);
    }
    for (int link : links_) {
      if (segments_[i].linkA == link || segments_[i].linkB == link) continue;
      const int k = link - 1;
      const Vec3 e = data_.R[k] * model_.links[k].end + data_.o[k];
      best = std::min(best, segmentDistance(a0, a1, data_.o[k], e).distance);
    }
  }
  return best;
}

void PointEvaluator::evaluate(const Eigen::Ref<const VecX>& q, PointResult& out) noexcept {
  updateTerms(q);
  const Vec3 p = pointWorld(data_, opLink_, opOffset_);
  for (int i = 0; i < 3; ++i) out.position[i] = p[i];
  const unsigned c = settings_.conditions;
  out.capacityMargin = out.tensionFactor = out.minDistance = out.manipulability = out.conditionNumber = kNaN;
  out.staticFeasible = out.wrenchClosure = out.interferenceFree = 0;
  if (c & kStatic) {
    out.capacityMargin = capacityMargin();
    out.staticFeasible = out.capacityMargin >= -settings_.tolerance;
  }
  if (c & (kWrenchClosure | kDexterity)) {
    out.manipulability = manipulability_.evaluate(model_, data_, false);
    const double ratio = manipulability_.conditionRatio();
    out.conditionNumber = ratio > 0.0 ? 1.0 / ratio : kInf;
    if (!(c & kDexterity)) out.manipulability = out.conditionNumber = kNaN;
  }
  if (c & kWrenchClosure) {
    const double ratio = manipulability_.conditionRatio();
    out.tensionFactor = model_.passiveDofs.empty() ? kNaN : ratio > 0.0 ? tensionFactor() : 0.0;
    out.wrenchClosure = out.tensionFactor > settings_.tolerance;
  }
  if (c & kInterference) {
    out.minDistance = minDistance();
    out.interferenceFree = out.minDistance > settings_.interferenceThreshold;
  }
}

}  // namespace trispace
