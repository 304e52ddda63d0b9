#pragma once
// Second derivatives of the cable lengths: dL/dq_k for every dof k (the Hessians of l = s1(q)),
// analytic. The manipulability avoidance term needs them for the gradient of K(q).

#include <vector>

#include "trispace/model/data.hpp"

namespace trispace {

// Buffers for cableJacobianDerivatives, sized once from a Model.
struct CableHessianWorkspace {
  explicit CableHessianWorkspace(const Model& model);
  std::vector<MatX> dL;          // dL[k] = dL/dq_k (m x n)
  std::vector<MatX> pointJac;    // per attachment of one cable: 3 x n
  std::vector<MatX> unitJac;     // per segment of one cable: d(u)/dq, 3 x n
  std::vector<Vec3> unit;        // per segment: unit direction
  std::vector<double> length;    // per segment
  std::vector<Vec3> pull;        // per attachment: u_in - u_out
  MatX segmentJac;               // 3 x n scratch
};

// Fills ws.dL. Requires cableLengths (and so linkPoses) at the current q. Allocation-free.
void cableJacobianDerivatives(const Model& model, const Data& data, CableHessianWorkspace& ws);

}  // namespace trispace
