#pragma once
// Kinematics of multilink and hybrid cable robots: pure functions of (Model, Data, q, qdot).
// Each writes its results into the Data and allocates nothing.

#include <Eigen/Core>

#include "trispace/model/data.hpp"

namespace trispace {

using ConstVecRef = const Eigen::Ref<const VecX>&;

// Link poses (R, o) and the world motion axes S of every dof at q.
void linkPoses(const Model& model, Data& data, ConstVecRef q);

// Link spatial velocities V and bias accelerations (qdd = 0, no gravity) at (q, qdot).
// Requires linkPoses at the same q.
void linkVelocities(const Model& model, Data& data, ConstVecRef qdot);

// l = s1(q), eq (1), and the world attachment points. Requires linkPoses.
void cableLengths(const Model& model, Data& data);

// L = dl/dq, eq (2), analytic. Requires cableLengths.
void cableJacobian(const Model& model, Data& data);

// x = s2(q), eq (5). Requires linkPoses.
void operationalPose(const Model& model, Data& data);

// J = dx/dq, eq (6), and Jtask (angular-velocity rows). Requires operationalPose.
void operationalJacobian(const Model& model, Data& data);

// Jdot qdot, eq (7), and Jtaskdot qdot. Requires operationalJacobian and linkVelocities.
void operationalBias(const Model& model, Data& data);

// World position of a point given in the frame of link number `link` (0 = base).
Vec3 pointWorld(const Data& data, int link, const Vec3& local);

// Linear-velocity Jacobian (3 x n) of a point fixed on link `link` (1-based), world position p.
// Writes into out (resized by the caller to 3 x n); columns of dofs that do not move it are 0.
void pointJacobian(const Model& model, const Data& data, int link, const Vec3& p, Eigen::Ref<MatX> out);

}  // namespace trispace
