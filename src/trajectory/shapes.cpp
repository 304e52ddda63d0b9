#include "trispace/trajectory/shapes.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "checks.hpp"

namespace trispace {
namespace {

constexpr double kPi = std::numbers::pi;
// Loose enough for axes typed with four decimals (0.7071), tight enough to catch a wrong axis.
constexpr double kAxisTolerance = 1e-3;

// The frame with u, v checked to be orthonormal to kAxisTolerance and then made exactly so.
ShapeFrame checkedFrame(const ShapeFrame& f, const char* what) {
  if (!f.centre.allFinite() || !f.u.allFinite() || !f.v.allFinite())
    detail::configError(what, ": frame centre and axes u, v must be finite");
  const double nu = f.u.norm(), nv = f.v.norm(), uv = f.u.dot(f.v);
  if (std::abs(nu - 1.0) > kAxisTolerance || std::abs(nv - 1.0) > kAxisTolerance ||
      std::abs(uv) > kAxisTolerance)
    detail::configError(what, ": frame axes u and v must be orthonormal (to ", kAxisTolerance,
                        "), got |u| = ", nu, ", |v| = ", nv, ", u.v = ", uv);
  ShapeFrame out = f;
  out.u = f.u / nu;
  out.v = (f.v - out.u.dot(f.v) * out.u).normalized();
  return out;
}

}  // namespace

Eigen::Matrix3d ShapeFrame::axes() const {
  Eigen::Matrix3d m;
  m << u, v, w();
  return m;
}

ShapeFrame ShapeFrame::fromNormal(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
                                  const Eigen::Vector3d& uHint) {
  if (!(normal.allFinite() && normal.norm() > 0.0))
    detail::configError("ShapeFrame::fromNormal: the normal must be a finite non-zero vector");
  const Eigen::Vector3d w = normal.normalized();
  Eigen::Vector3d u = uHint - uHint.dot(w) * w;
  if (!(u.norm() > 1e-3 * uHint.norm())) {  // hint (almost) along the normal
    const Eigen::Vector3d other = std::abs(w.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    u = other - other.dot(w) * w;
  }
  u.normalize();
  return {centre, u, w.cross(u)};
}

ShapeFrame ShapeFrame::fromRotation(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation) {
  return {centre, rotation.col(0), rotation.col(1)};
}

// --- Star ----------------------------------------------------------------------------------

namespace {
StarParams checkedStar(StarParams p) {
  p.frame = checkedFrame(p.frame, "Star");
  detail::requirePositive("Star", "radius", p.radius, "m");
  detail::requireFinite("Star", "firstVertexAngle", p.firstVertexAngle, "rad");
  detail::requirePositive("Star", "duration", p.duration, "s");
  detail::requireAtLeast("Star", "laps", p.laps, 1);
  return p;
}

Eigen::Matrix<double, 3, 5> starVertices(const StarParams& p) {
  const ShapeFrame& f = p.frame;
  Eigen::Matrix<double, 3, 5> v;
  for (int i = 0; i < 5; ++i) {
    const double a = p.firstVertexAngle + 2.0 * kPi * i / 5.0;
    v.col(i) = f.centre + p.radius * (std::cos(a) * f.u + std::sin(a) * f.v);
  }
  return v;
}

// Polygons rest at every vertex: the quintic spline through the vertices with zero velocity and
// acceleration there makes each edge a straight minimum-jerk move.
QuinticSpline starPath(const StarParams& p) {
  const Eigen::Matrix<double, 3, 5> vertices = starVertices(p);
  const int edges = 5 * p.laps;
  Eigen::MatrixXd points(3, edges + 1);
  for (int j = 0; j <= edges; ++j) points.col(j) = vertices.col((2 * j) % 5);  // pentagram order
  return QuinticSpline::fromSegmentDurations(std::vector<double>(edges, p.duration / edges), points);
}
}  // namespace

Star::Star(const StarParams& params) : params_(checkedStar(params)), path_(starPath(params_)) {}

void Star::evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                    Eigen::Ref<Eigen::VectorXd> xdd) const noexcept {
  path_.evaluate(t, x, xd, xdd);
}

Eigen::Matrix<double, 3, 5> Star::vertices() const { return starVertices(params_); }

// --- Rectangle -----------------------------------------------------------------------------

namespace {
RectangleParams checkedRectangle(RectangleParams p) {
  p.frame = checkedFrame(p.frame, "Rectangle");
  detail::requirePositive("Rectangle", "width", p.width, "m");
  detail::requirePositive("Rectangle", "height", p.height, "m");
  detail::requirePositive("Rectangle", "duration", p.duration, "s");
  detail::requireAtLeast("Rectangle", "laps", p.laps, 1);
  return p;
}

Eigen::Matrix<double, 3, 4> rectangleCorners(const RectangleParams& p) {
  const ShapeFrame& f = p.frame;
  const Eigen::Vector3d a = 0.5 * p.width * f.u, b = 0.5 * p.height * f.v;
  Eigen::Matrix<double, 3, 4> c;
  c << f.centre - a - b, f.centre + a - b, f.centre + a + b, f.centre - a + b;
  return c;
}

QuinticSpline rectanglePath(const RectangleParams& p) {
  const Eigen::Matrix<double, 3, 4> corners = rectangleCorners(p);
  const double lapTime = p.duration / p.laps, perimeter = 2.0 * (p.width + p.height);
  const double alongU = lapTime * p.width / perimeter, alongV = lapTime * p.height / perimeter;
  const int edges = 4 * p.laps;
  Eigen::MatrixXd points(3, edges + 1);
  std::vector<double> durations(edges);
  for (int j = 0; j <= edges; ++j) points.col(j) = corners.col(j % 4);
  for (int j = 0; j < edges; ++j) durations[j] = j % 2 == 0 ? alongU : alongV;
  return QuinticSpline::fromSegmentDurations(durations, points);
}
}  // namespace

Rectangle::Rectangle(const RectangleParams& params)
    : params_(checkedRectangle(params)), path_(rectanglePath(params_)) {}

void Rectangle::evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                         Eigen::Ref<Eigen::VectorXd> xdd) const noexcept {
  path_.evaluate(t, x, xd, xdd);
}

Eigen::Matrix<double, 3, 4> Rectangle::corners() const { return rectangleCorners(params_); }

// --- Smooth shapes -------------------------------------------------------------------------

TimeScaledPath::TimeScaledPath(const ShapeFrame& frame, double duration, const char* shapeName)
    : frame_(checkedFrame(frame, shapeName)), axes_(frame_.axes()), duration_(duration) {
  detail::requirePositive(shapeName, "duration", duration, "s");
}

void TimeScaledPath::evaluate(double t, Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> xd,
                              Eigen::Ref<Eigen::VectorXd> xdd) const noexcept {
  const TimeScaling ts = quinticTimeScaling(t, duration_);
  Eigen::Vector3d q, dq, ddq;
  localPath(ts.s, q, dq, ddq);
  x = frame_.centre + axes_ * q;
  xd = axes_ * (dq * ts.sd);
  xdd = axes_ * (ddq * (ts.sd * ts.sd) + dq * ts.sdd);
}

Toroidal::Toroidal(const ToroidalParams& params)
    : TimeScaledPath(params.frame, params.duration, "Toroidal"), params_(params) {
  detail::requirePositive("Toroidal", "majorRadius", params.majorRadius, "m");
  detail::requirePositive("Toroidal", "minorRadius", params.minorRadius, "m");
  if (!(params.minorRadius < params.majorRadius))  // else the tube crosses the axis
    detail::configError("Toroidal: minorRadius must be less than majorRadius (a ring torus), got ",
                        params.minorRadius, " >= ", params.majorRadius);
  detail::requireAtLeast("Toroidal", "turns", params.turns, 1);
  detail::requireAtLeast("Toroidal", "laps", params.laps, 1);
  params_.frame = frame();
}

void Toroidal::localPath(double s, Eigen::Vector3d& q, Eigen::Vector3d& dq,
                         Eigen::Vector3d& ddq) const noexcept {
  const double a = 2.0 * kPi * params_.laps, b = a * params_.turns;  // dtheta/ds, dpsi/ds
  const double R = params_.majorRadius, r = params_.minorRadius;
  const double ct = std::cos(a * s), st = std::sin(a * s), cp = std::cos(b * s), sp = std::sin(b * s);
  // rho = R + r cos psi is the distance from the axis; the point is rho e(theta) + r sin psi w.
  const double rho = R + r * cp, drho = -r * sp * b, ddrho = -r * cp * b * b;
  q << rho * ct, rho * st, r * sp;
  dq << drho * ct - rho * a * st, drho * st + rho * a * ct, r * cp * b;
  ddq << (ddrho - rho * a * a) * ct - 2.0 * drho * a * st, (ddrho - rho * a * a) * st + 2.0 * drho * a * ct,
      -r * sp * b * b;
}

SphericalHelix::SphericalHelix(const SphericalHelixParams& params)
    : TimeScaledPath(params.frame, params.duration, "SphericalHelix"), params_(params) {
  detail::requirePositive("SphericalHelix", "radius", params.radius, "m");
  detail::requireFinite("SphericalHelix", "turns", params.turns, "turns");
  const auto requirePolar = [](const char* name, double value) {
    if (!(value >= 0.0 && value <= kPi))
      detail::configError("SphericalHelix: ", name, " must be in [0, pi] (rad from +w), got ", value);
  };
  requirePolar("polarStart", params.polarStart);
  requirePolar("polarEnd", params.polarEnd);
  if (params.polarStart == params.polarEnd)
    detail::configError("SphericalHelix: polarStart and polarEnd must differ, both are ", params.polarStart);
  params_.frame = frame();
}

void SphericalHelix::localPath(double s, Eigen::Vector3d& q, Eigen::Vector3d& dq,
                               Eigen::Vector3d& ddq) const noexcept {
  const double a = params_.polarEnd - params_.polarStart, b = 2.0 * kPi * params_.turns;
  const double theta = params_.polarStart + a * s, phi = b * s, rho = params_.radius;
  const double ct = std::cos(theta), st = std::sin(theta), cp = std::cos(phi), sp = std::sin(phi);
  const double ab2 = a * a + b * b;
  q << rho * st * cp, rho * st * sp, rho * ct;
  dq << rho * (a * ct * cp - b * st * sp), rho * (a * ct * sp + b * st * cp), -rho * a * st;
  ddq << -rho * (ab2 * st * cp + 2.0 * a * b * ct * sp), -rho * (ab2 * st * sp - 2.0 * a * b * ct * cp),
      -rho * a * a * ct;
}

Rose::Rose(const RoseParams& params)
    : TimeScaledPath(params.frame, params.duration, "Rose"), params_(params) {
  detail::requirePositive("Rose", "amplitude", params.amplitude, "m");
  detail::requireAtLeast("Rose", "k", params.k, 1);
  detail::requireAtLeast("Rose", "laps", params.laps, 1);
  params_.frame = frame();
  phi0_ = kPi / (2.0 * params.k);
  range_ = (params.k % 2 == 1 ? kPi : 2.0 * kPi) * params.laps;
}

void Rose::localPath(double s, Eigen::Vector3d& q, Eigen::Vector3d& dq,
                     Eigen::Vector3d& ddq) const noexcept {
  const double k = params_.k, phi = phi0_ + range_ * s;
  const double c = std::cos(phi), sn = std::sin(phi);
  // r(phi) and its phi-derivatives; the point is r (cos phi, sin phi).
  const double r = params_.amplitude * std::cos(k * phi), dr = -params_.amplitude * k * std::sin(k * phi);
  const double ddr = -k * k * r;
  const double a = range_;  // dphi/ds
  q << r * c, r * sn, 0.0;
  dq << a * (dr * c - r * sn), a * (dr * sn + r * c), 0.0;
  ddq << a * a * (ddr * c - 2.0 * dr * sn - r * c), a * a * (ddr * sn + 2.0 * dr * c - r * sn), 0.0;
}

CylindricalSine::CylindricalSine(const CylindricalSineParams& params)
    : TimeScaledPath(params.frame, params.duration, "CylindricalSine"), params_(params) {
  detail::requirePositive("CylindricalSine", "radius", params.radius, "m");
  detail::requirePositive("CylindricalSine", "amplitude", params.amplitude, "m");
  detail::requireAtLeast("CylindricalSine", "waves", params.waves, 1);
  detail::requireAtLeast("CylindricalSine", "laps", params.laps, 1);
  params_.frame = frame();
}

void CylindricalSine::localPath(double s, Eigen::Vector3d& q, Eigen::Vector3d& dq,
                                Eigen::Vector3d& ddq) const noexcept {
  const double a = 2.0 * kPi * params_.laps, m = params_.waves;  // dphi/ds, waves per turn
  const double phi = a * s, rho = params_.radius, h = params_.amplitude;
  const double c = std::cos(phi), sn = std::sin(phi), cm = std::cos(m * phi), sm = std::sin(m * phi);
  q << rho * c, rho * sn, h * sm;
  dq << -a * rho * sn, a * rho * c, a * h * m * cm;
  ddq << -a * a * rho * c, -a * a * rho * sn, -a * a * h * m * m * sm;
}

}  // namespace trispace
