#include "trispace/kinematics/cable_hessian.hpp"

#include <algorithm>

#include "trispace/kinematics/kinematics.hpp"
#include "trispace/model/spatial.hpp"

namespace trispace {

namespace {

size_t maxAttachments(const Model& model) {
  size_t most = 2;
  for (const auto& cable : model.cables) most = std::max(most, cable.attachments.size());
  return most;
}

// Does dof k come before dof i on the path from the base (so that S_i depends on q_k)?
bool precedes(const Model& model, int k, int i) {
  if (model.dofRank[k] >= model.dofRank[i]) return false;
  const auto& support = model.linkSupport[model.dofLink[i]];
  return std::binary_search(support.begin(), support.end(), k);
}

}  // namespace

CableHessianWorkspace::CableHessianWorkspace(const Model& model)
    : dL(model.n, MatX::Zero(model.m, model.n)),
      pointJac(maxAttachments(model), MatX::Zero(3, model.n)),
      unitJac(maxAttachments(model), MatX::Zero(3, model.n)),
      unit(maxAttachments(model), Vec3::Zero()),
      length(maxAttachments(model), 0.0),
      pull(maxAttachments(model), Vec3::Zero()),
      segmentJac(MatX::Zero(3, model.n)) {}

void cableJacobianDerivatives(const Model& model, const Data& data, CableHessianWorkspace& ws) {
  for (auto& d : ws.dL) d.setZero();
  for (int c = 0; c < model.m; ++c) {
    const auto& points = model.cables[c].attachments;
    const int count = static_cast<int>(points.size());
    const int first = data.cableFirstAttachment[c];
    for (int s = 0; s < count; ++s)
      pointJacobian(model, data, points[s].link, data.attachmentWorld[first + s], ws.pointJac[s]);
    // Segment directions and their derivatives: du = (I - u u^T) (dP_end - dP_start) / length.
    for (int s = 0; s + 1 < count; ++s) {
      const Vec3 d = data.attachmentWorld[first + s + 1] - data.attachmentWorld[first + s];
      ws.length[s] = d.norm();
      if (ws.length[s] > 0.0) {
        ws.unit[s] = d / ws.length[s];
        // Over a pulley the start point (where the cable leaves it) moves too: the tangent's own
        // derivative (PulleyWrap::tangentJacobian) replaces the straight segment's.
        const Mat3 proj = s == 0 && model.cables[c].hasPulley
                              ? pulleyWrap(model.cables[c].pulley, points[0].location, data.attachmentWorld[first + 1])
                                    .tangentJacobian()
                              : Mat3((Mat3::Identity() - ws.unit[s] * ws.unit[s].transpose()) / ws.length[s]);
        ws.segmentJac = ws.pointJac[s + 1] - ws.pointJac[s];
        ws.unitJac[s].noalias() = proj * ws.segmentJac;
      } else {
        ws.unit[s].setZero();
        ws.unitJac[s].setZero();
      }
    }
    for (int s = 0; s < count; ++s) {
      ws.pull[s].setZero();
      if (s > 0) ws.pull[s] += ws.unit[s - 1];
      if (s + 1 < count) ws.pull[s] -= ws.unit[s];
    }
    // L(c, i) = sum_s pull_s . J_i(P_s); differentiate both factors.
    for (int s = 0; s < count; ++s) {
      if (points[s].link == 0) continue;
      const Vec3& p = data.attachmentWorld[first + s];
      const Vec3& pull = ws.pull[s];
      const auto& support = model.linkSupport[points[s].link - 1];
      for (int k = 0; k < model.n; ++k) {
        Vec3 dpull = Vec3::Zero();
        if (s > 0) dpull += ws.unitJac[s - 1].col(k);
        if (s + 1 < count) dpull -= ws.unitJac[s].col(k);
        const Vec3 jk = ws.pointJac[s].col(k);  // dP/dq_k (zero when k does not move P)
        for (int i : support) {
          double value = dpull.dot(ws.pointJac[s].col(i));
          // d/dq_k of (v_i + w_i x P): the axis moves when k precedes i, and P moves with k.
          value += pull.dot(data.S.col(i).head<3>().cross(jk));
          if (precedes(model, k, i)) {
            const Vec6 dS = crossMotion(data.S.col(k), data.S.col(i));
            value += pull.dot(dS.tail<3>() + dS.head<3>().cross(p));
          }
          ws.dL[k](c, i) += value;
        }
      }
    }
  }
}

}  // namespace trispace
