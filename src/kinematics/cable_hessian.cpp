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

// Every non-zero entry of every dL/dq_k, each handed to visit(c, k, i, value) (an entry can come
// in several parts, one per attachment: the visitor adds them), for the columns ws.wanted marks.
template <class Visit>
void forEachHessianEntry(const Model& model, const Data& data, CableHessianWorkspace& ws, Visit&& visit) {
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
        ws.unitJac[s].noalias() = proj.lazyProduct(ws.segmentJac);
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
    // L(c, i) = sum_s pull_s . J_i(P_s), J_i(P) = v_i + w_i x P. Its derivative in q_k:
    //   dpull_s/dq_k . J_i(P_s) + pull_s . d J_i(P_s)/dq_k,
    // and by the Jacobi identity d J_i(P)/dq_k = w_k x J_i(P) when k precedes i (i's axis moves
    // with q_k), w_i x J_k(P) otherwise (only P moves). Each is one 3-vector dot product; only
    // the dofs that move the cable (data.cableDofs) can give non-zero entries.
    const std::vector<int>& dofs = data.cableDofs[c];
    for (int s = 0; s < count; ++s) {
      if (points[s].link == 0) continue;
      const Vec3& pull = ws.pull[s];
      const Eigen::Matrix3Xd& jp = ws.pointJac[s];
      ws.pullJac.setZero();
      if (s > 0) ws.pullJac += ws.unitJac[s - 1];
      if (s + 1 < count) ws.pullJac -= ws.unitJac[s];
      for (int k : dofs) ws.pullCrossAxis.col(k) = pull.cross(data.S.col(k).head<3>());
      const auto& support = model.linkSupport[points[s].link - 1];
      for (int k : dofs) {
        const Vec3 dpull = ws.pullJac.col(k);
        const Vec3 yk = ws.pullCrossAxis.col(k);
        const Vec3 jk = jp.col(k);  // dP/dq_k (zero when k does not move P)
        for (int i : support) {
          if (!ws.wanted[i]) continue;
          const Vec3 ji = jp.col(i);
          // pull . (w_k x J_i) = (pull x w_k) . J_i, and pull . (w_i x J_k) = (pull x w_i) . J_k
          const double turn = ws.precedes(k, i) ? yk.dot(ji) : ws.pullCrossAxis.col(i).dot(jk);
          visit(c, k, i, dpull.dot(ji) + turn);
        }
      }
    }
  }
}

void markColumns(CableHessianWorkspace& ws, const std::vector<int>* columns) {
  std::fill(ws.wanted.begin(), ws.wanted.end(), columns ? 0 : 1);
  if (columns)
    for (int i : *columns) ws.wanted[i] = 1;
}

}  // namespace

CableHessianWorkspace::CableHessianWorkspace(const Model& model)
    : pointJac(maxAttachments(model), Eigen::Matrix3Xd::Zero(3, model.n)),
      unitJac(maxAttachments(model), Eigen::Matrix3Xd::Zero(3, model.n)),
      unit(maxAttachments(model), Vec3::Zero()),
      length(maxAttachments(model), 0.0),
      pull(maxAttachments(model), Vec3::Zero()),
      segmentJac(Eigen::Matrix3Xd::Zero(3, model.n)),
      pullJac(Eigen::Matrix3Xd::Zero(3, model.n)),
      pullCrossAxis(Eigen::Matrix3Xd::Zero(3, model.n)),
      precedes(model.n, model.n),
      wanted(model.n, 0) {
  for (int k = 0; k < model.n; ++k)
    for (int i = 0; i < model.n; ++i) precedes(k, i) = trispace::precedes(model, k, i);
}

void cableJacobianDerivatives(const Model& model, const Data& data, CableHessianWorkspace& ws, std::vector<MatX>& dL,
                              const std::vector<int>* columns) {
  dL.resize(model.n);
  for (auto& d : dL) d.setZero(model.m, model.n);
  markColumns(ws, columns);
  forEachHessianEntry(model, data, ws, [&](int c, int k, int i, double v) { dL[k](c, i) += v; });
}

void cableJacobianContraction(const Model& model, const Data& data, CableHessianWorkspace& ws, const MatX& weights,
                              VecX& out, const std::vector<int>* columns) {
  out.setZero();
  markColumns(ws, columns);
  forEachHessianEntry(model, data, ws, [&](int c, int k, int i, double v) { out[k] += weights(c, i) * v; });
}

}  // namespace trispace
