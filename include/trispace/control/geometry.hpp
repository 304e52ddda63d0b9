#pragma once
// Closest points between two segments, robust to parallel, crossing and zero-length segments
// (the distance measure of the cable-link interference term, after Lumelsky 1985).

#include <Eigen/Core>

namespace trispace {

struct SegmentDistance {
  double distance = 0.0;
  double s = 0.0, t = 0.0;  // parameters of the closest points: p0 + s (p1 - p0), q0 + t (q1 - q0)
  Eigen::Vector3d onFirst = Eigen::Vector3d::Zero();
  Eigen::Vector3d onSecond = Eigen::Vector3d::Zero();
};

// Distance between segments [p0, p1] and [q0, q1]. noexcept and allocation-free.
SegmentDistance segmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                const Eigen::Vector3d& q1) noexcept;

}  // namespace trispace
