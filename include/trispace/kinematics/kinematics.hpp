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

// How a cable leaves a base pulley (Pulley, model.hpp) for its next point B, all world frame.
// A is the entry point and e the entry direction. The pulley's centre is C = A + r n, n the unit
// direction from the swivel axis (A, e) towards B; with (u, w) = ((B - A).n - r, (B - A).e) the
// coordinates of B - C in the pulley plane, D = |(u, w)| and psi = atan2(w, u):
//   free length   l_t = sqrt(D^2 - r^2),   wrap angle  beta = pi - acos(r / D) - psi  (in [0, 2 pi))
//   length        l = r beta + l_t,        dl/dB = t = sin(beta) n + cos(beta) e
// (the arc's and the swivel's first-order changes cancel: the force on B is along the tangent).
struct PulleyWrap {
  Vec3 departure;         // T = B - l_t t: where the cable leaves the pulley
  Vec3 tangent;           // t, unit, from T towards B
  Vec3 normal;            // n
  Vec3 binormal;          // b = e x n: the axis the pulley turns about
  double wrap = 0.0;      // beta, rad
  double arc = 0.0;       // r beta, m
  double free = 0.0;      // l_t, m
  double swivel = 0.0;    // rho = |(B - A) - ((B - A).e) e|: B's distance from the swivel axis
  // d t / dB = d^2 l / dB^2 = (I - t t^T - b b^T) / l_t + sin(beta) / rho b b^T (symmetric).
  Mat3 tangentJacobian() const;
};
PulleyWrap pulleyWrap(const Pulley& pulley, const Vec3& entryPoint, const Vec3& b);

// World position of a point given in the frame of link number `link` (0 = base).
Vec3 pointWorld(const Data& data, int link, const Vec3& local);

// Linear-velocity Jacobian (3 x n) of a point fixed on link `link` (1-based), world position p.
// Writes into out (resized by the caller to 3 x n); columns of dofs that do not move it are 0.
void pointJacobian(const Model& model, const Data& data, int link, const Vec3& p, Eigen::Ref<MatX> out);

}  // namespace trispace
