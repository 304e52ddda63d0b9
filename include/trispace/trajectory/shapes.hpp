#pragma once
// Parametric operational position references (dim 3), the shape families of the paper's Table II:
// star, rectangle, toroidal helix, spherical helix, rose (rhodonea) and cylindrical sine wave.
// Every shape starts and ends at rest: polygons rest at each vertex (a quintic per edge), smooth
// shapes follow their geometric path p(s), s in [0, 1], with the quintic time scaling s(t) of
// trajectory.hpp. Formulas, start points and defaults: docs/trajectories.md.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross

#include "trispace/trajectory/spline.hpp"
#include "trispace/trajectory/trajectory.hpp"

namespace trispace {

// Where a shape lies: its centre and two orthonormal axes u, v (the shape's plane, or the plane
// normal to its axis), with w = u x v (the plane's normal: torus, sphere or cylinder axis).
// Shapes accept axes orthonormal to 1e-3 (axes typed with four decimals, such as 0.7071) and
// re-orthonormalise them exactly; otherwise they throw ConfigError.
struct ShapeFrame {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // m, world frame
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();      // first in-plane axis (unit)
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();      // second in-plane axis (unit)

  Eigen::Vector3d w() const { return u.cross(v); }
  Eigen::Matrix3d axes() const;  // [u v w]

  // The frame whose plane has the given normal (w = normal / |normal|): u is the projection of
  // uHint onto the plane (world x by default, world y if x is almost normal to the plane).
  static ShapeFrame fromNormal(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
                               const Eigen::Vector3d& uHint = Eigen::Vector3d::UnitX());
  // u, v, w = the columns of a rotation matrix (for example eulerXYZToRotation(e)).
  static ShapeFrame fromRotation(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation);
};

// --- Polygons: straight edges, rest (zero velocity and acceleration) at every vertex. ---------

// A regular five-pointed star drawn through its five outer vertices in pentagram order (every
// second vertex: 0, 2, 4, 1, 3, back to 0); the edges cross at the inner vertices.
// Vertex i is centre + radius (cos(a_i) u + sin(a_i) v), a_i = firstVertexAngle + 2 pi i / 5.
// Starts at vertex 0. Each edge takes duration / (5 laps).
struct StarParams {
  ShapeFrame frame;
  double radius = 0.1;                          // m, centre to outer vertex
  double firstVertexAngle = 1.5707963267948966;  // rad from u towards v (pi/2: vertex 0 on +v)
  double duration = 5.0;                        // s, all laps
  int laps = 1;                                 // times round the star
};

class Star final : public Trajectory {
 public:
  explicit Star(const StarParams& params);  // throws ConfigError
  int dim() const override { return 3; }
  double duration() const override { return params_.duration; }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const noexcept override;

  const StarParams& params() const { return params_; }
  Eigen::Matrix<double, 3, 5> vertices() const;  // column i = vertex i (angular order, not visit order)
  const QuinticSpline& spline() const { return path_; }

 private:
  StarParams params_;
  QuinticSpline path_;
};

// A rectangle centred on the frame's centre, width along u and height along v, traversed
// counter-clockwise about w from the corner centre - width/2 u - height/2 v (first edge along +u).
// Edge durations are proportional to edge lengths, so every edge has the same peak speed.
struct RectangleParams {
  ShapeFrame frame;
  double width = 0.2;     // m, along u
  double height = 0.1;    // m, along v
  double duration = 8.0;  // s, all laps
  int laps = 1;
};

class Rectangle final : public Trajectory {
 public:
  explicit Rectangle(const RectangleParams& params);  // throws ConfigError
  int dim() const override { return 3; }
  double duration() const override { return params_.duration; }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const noexcept override;

  const RectangleParams& params() const { return params_; }
  Eigen::Matrix<double, 3, 4> corners() const;  // in visit order, column 0 = the start
  const QuinticSpline& spline() const { return path_; }

 private:
  RectangleParams params_;
  QuinticSpline path_;
};

// --- Smooth shapes: a geometric path followed with the quintic time scaling. --------------------

// A path q(s), s in [0, 1], in frame coordinates (along u, v, w), followed as
// x_d(t) = centre + [u v w] q(s(t)) with s(t) the quintic time scaling over duration(), so
// xdot_d = [u v w] q'(s) sdot and xddot_d = [u v w] (q''(s) sdot^2 + q'(s) sddot).
class TimeScaledPath : public Trajectory {
 public:
  int dim() const final { return 3; }
  double duration() const final { return duration_; }
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                Eigen::Ref<Eigen::VectorXd> xdd) const noexcept final;

  const ShapeFrame& frame() const { return frame_; }  // orthonormalised

 protected:
  // Validates frame and duration (throws ConfigError whose message starts with shapeName).
  TimeScaledPath(const ShapeFrame& frame, double duration, const char* shapeName);
  // The path and its first and second derivatives with respect to s, in frame coordinates.
  virtual void localPath(double s, Eigen::Vector3d& q, Eigen::Vector3d& dq,
                         Eigen::Vector3d& ddq) const noexcept = 0;

 private:
  ShapeFrame frame_;
  Eigen::Matrix3d axes_;
  double duration_;
};

// A helix wound on a torus whose axis is w: the tube angle psi advances `turns` times per lap of
// the ring angle theta. q = ((R + r cos psi) cos theta, (R + r cos psi) sin theta, r sin psi),
// theta = 2 pi laps s, psi = turns theta. Starts (and ends) at centre + (R + r) u.
struct ToroidalParams {
  ShapeFrame frame;
  double majorRadius = 0.1;  // m, R: torus centre to tube centre
  double minorRadius = 0.03;  // m, r: tube radius, < R (a ring torus)
  int turns = 8;              // windings round the tube per lap
  int laps = 1;               // laps round the torus axis
  double duration = 20.0;     // s
};

class Toroidal final : public TimeScaledPath {
 public:
  explicit Toroidal(const ToroidalParams& params);  // throws ConfigError
  const ToroidalParams& params() const { return params_; }

 private:
  void localPath(double s, Eigen::Vector3d& q, Eigen::Vector3d& dq,
                 Eigen::Vector3d& ddq) const noexcept override;
  ToroidalParams params_;
};

// A helix on a sphere about the polar axis w: polar angle theta from polarStart to polarEnd
// while the azimuth phi turns `turns` times. q = rho (sin theta cos phi, sin theta sin phi,
// cos theta), theta = polarStart + (polarEnd - polarStart) s, phi = 2 pi turns s.
// Starts at polar angle polarStart, azimuth 0 (the pole centre + rho w by default).
struct SphericalHelixParams {
  ShapeFrame frame;
  double radius = 0.1;                  // m
  double turns = 5.0;                   // azimuthal turns from start to end (any real)
  double polarStart = 0.0;              // rad in [0, pi], from +w
  double polarEnd = 3.141592653589793;  // rad in [0, pi], != polarStart
  double duration = 20.0;               // s
};

class SphericalHelix final : public TimeScaledPath {
 public:
  explicit SphericalHelix(const SphericalHelixParams& params);  // throws ConfigError
  const SphericalHelixParams& params() const { return params_; }

 private:
  void localPath(double s, Eigen::Vector3d& q, Eigen::Vector3d& dq,
                 Eigen::Vector3d& ddq) const noexcept override;
  SphericalHelixParams params_;
};

// A rose (rhodonea) r = A cos(k phi) in the (u, v) plane: k petals for odd k, 2k for even k;
// one lap is phi over pi (odd k) or 2 pi (even k). Starts at the centre (phi0 = pi / (2k), where
// r = 0), so the start is the rose's centre. Defaults: the SpiderArm flower (A = 0.45 m,
// T = 20 s) with k = 2, four petals along +-u and +-v.
struct RoseParams {
  ShapeFrame frame;
  double amplitude = 0.45;  // m, A: petal length
  int k = 2;                // angular frequency >= 1
  int laps = 1;             // times round the whole rose
  double duration = 20.0;   // s
};

class Rose final : public TimeScaledPath {
 public:
  explicit Rose(const RoseParams& params);  // throws ConfigError
  const RoseParams& params() const { return params_; }
  int petals() const { return params_.k % 2 == 1 ? params_.k : 2 * params_.k; }

 private:
  void localPath(double s, Eigen::Vector3d& q, Eigen::Vector3d& dq,
                 Eigen::Vector3d& ddq) const noexcept override;
  RoseParams params_;
  double phi0_, range_;  // start angle and total swept angle
};

// A sine wave wound round a cylinder of axis w through the centre: `waves` periods per turn.
// q = (rho cos phi, rho sin phi, h sin(waves phi)), phi = 2 pi laps s. Starts (and ends) at
// centre + rho u.
struct CylindricalSineParams {
  ShapeFrame frame;
  double radius = 0.1;     // m, rho
  double amplitude = 0.03;  // m, h: along w
  int waves = 4;           // sine periods per turn
  int laps = 1;            // turns round the axis
  double duration = 20.0;  // s
};

class CylindricalSine final : public TimeScaledPath {
 public:
  explicit CylindricalSine(const CylindricalSineParams& params);  // throws ConfigError
  const CylindricalSineParams& params() const { return params_; }

 private:
  void localPath(double s, Eigen::Vector3d& q, Eigen::Vector3d& dq,
                 Eigen::Vector3d& ddq) const noexcept override;
  CylindricalSineParams params_;
};

}  // namespace trispace
