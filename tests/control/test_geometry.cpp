// Segment-segment distance against dense sampling, on random pairs and on the hard cases:
// parallel, collinear, crossing, touching and zero-length segments.
#include <gtest/gtest.h>

#include <random>

#include "trispace/control/geometry.hpp"

namespace trispace {
namespace {

using V = Eigen::Vector3d;

double sampledDistance(const V& p0, const V& p1, const V& q0, const V& q1) {
  // Dense grid, then a local refinement around the best cell (the distance is convex in (s, t)).
  const int N = 400;
  double best = 1e300;
  int bi = 0, bj = 0;
  for (int i = 0; i <= N; ++i) {
    const V p = p0 + (p1 - p0) * (double(i) / N);
    for (int j = 0; j <= N; ++j) {
      const double d = (p - (q0 + (q1 - q0) * (double(j) / N))).norm();
      if (d < best) {
        best = d;
        bi = i;
        bj = j;
      }
    }
  }
  for (int i = -200; i <= 200; ++i) {
    const double s = std::clamp((bi + i / 100.0) / N, 0.0, 1.0);
    for (int j = -200; j <= 200; ++j) {
      const double t = std::clamp((bj + j / 100.0) / N, 0.0, 1.0);
      best = std::min(best, ((p0 + s * (p1 - p0)) - (q0 + t * (q1 - q0))).norm());
    }
  }
  return best;
}

void expectMatchesSampling(const V& p0, const V& p1, const V& q0, const V& q1, const char* what) {
  const SegmentDistance d = segmentDistance(p0, p1, q0, q1);
  const double sampled = sampledDistance(p0, p1, q0, q1);
  // The exact minimum can only be below the sampled one, and close to it.
  EXPECT_LE(d.distance, sampled + 1e-12) << what;
  EXPECT_NEAR(d.distance, sampled, 1e-6) << what;
  // The reported points lie on the segments and realise the distance.
  EXPECT_GE(d.s, 0.0);
  EXPECT_LE(d.s, 1.0);
  EXPECT_GE(d.t, 0.0);
  EXPECT_LE(d.t, 1.0);
  EXPECT_NEAR((d.onFirst - d.onSecond).norm(), d.distance, 1e-12) << what;
  EXPECT_LT((d.onFirst - (p0 + d.s * (p1 - p0))).norm(), 1e-12) << what;
  EXPECT_LT((d.onSecond - (q0 + d.t * (q1 - q0))).norm(), 1e-12) << what;
}

TEST(SegmentDistance, RandomPairs) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto r = [&] { return V(u(rng), u(rng), u(rng)); };
  for (int i = 0; i < 100; ++i) {
    const V p0 = r(), p1 = r(), q0 = r(), q1 = r();
    expectMatchesSampling(p0, p1, q0, q1, "random");
  }
}

TEST(SegmentDistance, ParallelAndCollinear) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 40; ++i) {
    const V dir = V(u(rng), u(rng), u(rng)).normalized();
    const V p0(u(rng), u(rng), u(rng));
    const V offset = i % 2 == 0 ? V(u(rng), u(rng), u(rng)) : V::Zero();  // odd: collinear
    const V q0 = p0 + offset + u(rng) * 2.0 * dir;
    expectMatchesSampling(p0, p0 + dir * (1 + u(rng)), q0, q0 + dir * (1.5 + u(rng)) * (i % 3 == 0 ? -1 : 1),
                          i % 2 == 0 ? "parallel" : "collinear");
  }
}

TEST(SegmentDistance, CrossingAndTouching) {
  // Crossing segments: distance zero at the crossing.
  SegmentDistance d = segmentDistance(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 0), V(0, 1, 0));
  EXPECT_NEAR(d.distance, 0.0, 1e-15);
  EXPECT_NEAR(d.s, 0.5, 1e-15);
  EXPECT_NEAR(d.t, 0.5, 1e-15);
  // Skew lines crossing at a known gap.
  d = segmentDistance(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 0.3), V(0, 1, 0.3));
  EXPECT_NEAR(d.distance, 0.3, 1e-15);
  // Touching at an endpoint.
  expectMatchesSampling(V(0, 0, 0), V(1, 0, 0), V(1, 0, 0), V(2, 1, 0), "touching");
  // A T-shape whose closest point is an endpoint of one segment and interior of the other.
  d = segmentDistance(V(-1, 0, 0), V(1, 0, 0), V(0.2, 0.5, 0), V(0.2, 2, 0));
  EXPECT_NEAR(d.distance, 0.5, 1e-15);
}

TEST(SegmentDistance, ZeroLengthSegments) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto r = [&] { return V(u(rng), u(rng), u(rng)); };
  for (int i = 0; i < 20; ++i) {
    const V p = r(), q0 = r(), q1 = r(), x = r();
    expectMatchesSampling(p, p, q0, q1, "point-segment");
    expectMatchesSampling(q0, q1, p, p, "segment-point");
    const SegmentDistance d = segmentDistance(p, p, x, x);
    EXPECT_NEAR(d.distance, (p - x).norm(), 1e-15) << "point-point";
  }
}

}  // namespace
}  // namespace trispace
