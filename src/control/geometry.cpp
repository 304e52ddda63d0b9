#include "trispace/control/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace trispace {

namespace {

double clamp01(double v) { return std::min(1.0, std::max(0.0, v)); }

}  // namespace

SegmentDistance segmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                const Eigen::Vector3d& q1) noexcept {
  // Minimise |p0 + s d1 - q0 - t d2|^2 over the unit square (s, t).
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  // Degenerate lengths relative to the problem's scale.
  const double scale = std::max({a, e, r.squaredNorm(), 1e-300});
  const double tiny = 1e-28 * scale;
  double s = 0.0, t = 0.0;
  if (a <= tiny && e <= tiny) {
    s = t = 0.0;  // two points
  } else if (a <= tiny) {
    t = clamp01(f / e);  // a point and a segment
  } else {
    const double c = d1.dot(r);
    if (e <= tiny) {
      s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0; zero when parallel
      // Parallel (or nearly): any s works for the infinite lines; start from s = 0 and let the
      // clamping below find the closest pair of the finite segments.
      s = denom > 1e-14 * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
    }
  }
  SegmentDistance out;
  out.s = s;
  out.t = t;
  out.onFirst = p0 + s * d1;
  out.onSecond = q0 + t * d2;
  out.distance = (out.onFirst - out.onSecond).norm();
  return out;
}

}  // namespace trispace
