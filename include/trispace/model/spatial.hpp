#pragma once
// Small rotation and spatial-vector helpers shared by every area. Spatial motion vectors are
// [omega; v_O] and force vectors [n_O; f], both in world coordinates at the world origin
// (Featherstone's Plücker coordinates in a fixed frame).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

namespace trispace {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// Rotation by angle about the x (0), y (1) or z (2) axis.
inline Eigen::Matrix3d axisRotation(int axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix3d r;
  switch (axis) {
    case 0: r << 1, 0, 0, 0, c, -s, 0, s, c; break;
    case 1: r << c, 0, s, 0, 1, 0, -s, 0, c; break;
    default: r << c, -s, 0, s, c, 0, 0, 0, 1; break;
  }
  return r;
}

// R = Rx(a) Ry(b) Rz(c) (intrinsic XYZ Euler angles, as in the reference models).
inline Eigen::Matrix3d eulerXYZToRotation(const Eigen::Vector3d& e) {
  return axisRotation(0, e.x()) * axisRotation(1, e.y()) * axisRotation(2, e.z());
}

// The XYZ Euler angles of R, with b in [-pi/2, pi/2].
inline Eigen::Vector3d rotationToEulerXYZ(const Eigen::Matrix3d& r) {
  const double b = std::atan2(r(0, 2), std::hypot(r(0, 0), r(0, 1)));
  const double a = std::atan2(-r(1, 2), r(2, 2));
  const double c = std::atan2(-r(0, 1), r(0, 0));
  return {a, b, c};
}

// omega = E(a, b) * d/dt[a, b, c] for XYZ Euler angles (world-frame angular velocity).
inline Eigen::Matrix3d eulerXYZRateMatrix(const Eigen::Vector3d& e) {
  const double sa = std::sin(e.x()), ca = std::cos(e.x()), sb = std::sin(e.y()), cb = std::cos(e.y());
  Eigen::Matrix3d m;
  m << 1.0, 0.0, sb, 0.0, ca, -sa * cb, 0.0, sa, ca * cb;
  return m;
}

// d/dt E(a, b) for Euler rates ed.
inline Eigen::Matrix3d eulerXYZRateMatrixDot(const Eigen::Vector3d& e, const Eigen::Vector3d& ed) {
  const double sa = std::sin(e.x()), ca = std::cos(e.x()), sb = std::sin(e.y()), cb = std::cos(e.y());
  const double ad = ed.x(), bd = ed.y();
  Eigen::Matrix3d m;
  m << 0.0, 0.0, cb * bd, 0.0, -sa * ad, -ca * cb * ad + sa * sb * bd, 0.0, ca * ad, -sa * cb * ad - ca * sb * bd;
  return m;
}

using Vec6d = Eigen::Matrix<double, 6, 1>;

// Motion cross product v x m (derivative of a motion vector m fixed in a frame moving with v).
inline Vec6d crossMotion(const Vec6d& v, const Vec6d& m) {
  Vec6d out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}

// Force cross product v x* f.
inline Vec6d crossForce(const Vec6d& v, const Vec6d& f) {
  Vec6d out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

}  // namespace trispace
