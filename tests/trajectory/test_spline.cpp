#include "trispace/trajectory/spline.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "trajectory/support.hpp"

namespace trispace {
namespace {

using test::sample;

// A random spline: dimension 1..6, 2..8 waypoints, segments 0.2..2 s, positions in [-2, 2],
// boundary velocities in [-1, 1] and accelerations in [-3, 3] (or all zero).
QuinticSpline randomSpline(std::mt19937& rng, bool restAtWaypoints = false) {
  std::uniform_int_distribution<int> dims(1, 6), count(2, 8);
  std::uniform_real_distribution<double> seg(0.2, 2.0), unit(-1.0, 1.0);
  const int d = dims(rng), n = count(rng);
  std::vector<double> times(n);
  times[0] = 2.0 * std::abs(unit(rng));
  for (int i = 1; i < n; ++i) times[i] = times[i - 1] + seg(rng);
  Eigen::MatrixXd p(d, n), v(d, n), a(d, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < d; ++i) p(i, j) = 2.0 * unit(rng), v(i, j) = unit(rng), a(i, j) = 3.0 * unit(rng);
  if (restAtWaypoints) return QuinticSpline(times, p);
  return QuinticSpline(times, p, v, a);
}

TEST(QuinticSpline, PassesWaypointsWithTheirVelocitiesAndAccelerations) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const QuinticSpline spline = randomSpline(rng);
    for (int j = 0; j < spline.waypointCount(); ++j) {
      const auto s = sample(spline, spline.times()[j]);
      EXPECT_LT((s.x - spline.positions().col(j)).cwiseAbs().maxCoeff(), 1e-12) << "waypoint " << j;
      EXPECT_LT((s.xd - spline.velocities().col(j)).cwiseAbs().maxCoeff(), 1e-11) << "waypoint " << j;
      EXPECT_LT((s.xdd - spline.accelerations().col(j)).cwiseAbs().maxCoeff(), 1e-10) << "waypoint " << j;
    }
  }
}

// At an interior waypoint the value above comes from the segment starting there; the limit from
// the left checks the end of the segment before it, so together they show C2 continuity.
TEST(QuinticSpline, IsC2AtSegmentJoins) {
  std::mt19937 rng(12);
  constexpr double delta = 1e-9;  // s; the left-right difference is then ~ delta * |next derivative|
  for (int trial = 0; trial < 50; ++trial) {
    const QuinticSpline spline = randomSpline(rng);
    for (int j = 1; j < spline.waypointCount(); ++j) {
      const double t = spline.times()[j];
      const auto left = sample(spline, t - delta), at = sample(spline, t);
      EXPECT_LT((left.x - at.x).cwiseAbs().maxCoeff(), 1e-8) << "join " << j;
      EXPECT_LT((left.xd - at.xd).cwiseAbs().maxCoeff(), 1e-6) << "join " << j;
      EXPECT_LT((left.xdd - at.xdd).cwiseAbs().maxCoeff(), 1e-4) << "join " << j;
    }
  }
}

TEST(QuinticSpline, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 40; ++trial) {
    const QuinticSpline spline = randomSpline(rng, trial % 4 == 0);
    test::expectDerivativesMatchFiniteDifferences(
        spline, test::randomTimesAwayFrom(rng, spline.duration(), 200, spline.times()),
        "spline trial " + std::to_string(trial), test::shortestInterval(spline.times()));
  }
}

// Rest-to-rest segments are the minimum-jerk profile p0 + (p1 - p0) s(u): half way at mid time,
// peak speed 15/8 of the mean, and the same as quinticTimeScaling.
TEST(QuinticSpline, RestToRestSegmentIsMinimumJerk) {
  Eigen::MatrixXd p(2, 2);
  p << 1.0, 3.0, -1.0, -5.0;
  const QuinticSpline spline({1.0, 3.0}, p);
  const auto mid = sample(spline, 2.0);
  EXPECT_NEAR(mid.x(0), 2.0, 1e-14);
  EXPECT_NEAR(mid.x(1), -3.0, 1e-14);
  EXPECT_NEAR(mid.xd(0), 15.0 / 8.0 * (2.0 / 2.0), 1e-13);
  EXPECT_NEAR(mid.xdd(0), 0.0, 1e-13);
  for (const double t : {1.3, 1.9, 2.6}) {
    const TimeScaling ts = quinticTimeScaling(t - 1.0, 2.0);
    const auto s = sample(spline, t);
    EXPECT_NEAR(s.x(1), -1.0 - 4.0 * ts.s, 1e-13);
    EXPECT_NEAR(s.xd(1), -4.0 * ts.sd, 1e-13);
    EXPECT_NEAR(s.xdd(1), -4.0 * ts.sdd, 1e-12);
  }
}

// Before the first and after the last waypoint the spline holds it at rest, even when the boundary
// velocity is not zero (documented in spline.hpp); NaN holds the start.
TEST(QuinticSpline, HoldsOutsideItsTimeRange) {
  std::mt19937 rng(14);
  const QuinticSpline spline = randomSpline(rng);
  const int last = spline.waypointCount() - 1;
  for (const double t : {spline.times()[0] - 1.0, -5.0, std::numeric_limits<double>::quiet_NaN()}) {
    const auto s = sample(spline, t);
    EXPECT_EQ(s.x, Eigen::VectorXd(spline.positions().col(0))) << "t = " << t;
    EXPECT_TRUE(s.xd.isZero(0.0) && s.xdd.isZero(0.0)) << "t = " << t;
  }
  for (const double t : {spline.duration() + 1e-9, spline.duration() + 100.0}) {
    const auto s = sample(spline, t);
    EXPECT_EQ(s.x, Eigen::VectorXd(spline.positions().col(last))) << "t = " << t;
    EXPECT_TRUE(s.xd.isZero(0.0) && s.xdd.isZero(0.0)) << "t = " << t;
  }
}

TEST(QuinticSpline, FromSegmentDurationsMatchesAbsoluteTimes) {
  std::mt19937 rng(15);
  const QuinticSpline absolute = randomSpline(rng);
  std::vector<double> durations;
  for (int j = 1; j < absolute.waypointCount(); ++j) durations.push_back(absolute.times()[j] - absolute.times()[j - 1]);
  // Relative times start at 0, so compare against the absolute spline shifted by times[0].
  const QuinticSpline relative = QuinticSpline::fromSegmentDurations(
      durations, absolute.positions(), absolute.velocities(), absolute.accelerations());
  const double shift = absolute.times()[0];
  EXPECT_NEAR(relative.times()[0], 0.0, 0.0);
  EXPECT_NEAR(relative.duration(), absolute.duration() - shift, 1e-12);
  for (double t = 0.0; t <= relative.duration(); t += 0.01) {
    const auto r = sample(relative, t), a = sample(absolute, t + shift);
    EXPECT_LT((r.x - a.x).cwiseAbs().maxCoeff(), 1e-9) << "t = " << t;
    EXPECT_LT((r.xdd - a.xdd).cwiseAbs().maxCoeff(), 1e-6) << "t = " << t;
  }
}

TEST(QuinticSpline, RejectsBadInputWithUsefulMessages) {
  using test::expectConfigError;
  const Eigen::MatrixXd p3 = Eigen::MatrixXd::Zero(2, 3);
  expectConfigError([&] { QuinticSpline({0.0}, Eigen::MatrixXd::Zero(2, 1)); }, {"QuinticSpline", "at least 2 waypoints", "got 1"});
  expectConfigError([&] { QuinticSpline({0.0, 1.0}, p3); }, {"positions has 3 columns", "2 times"});
  expectConfigError([&] { QuinticSpline({0.0, 1.0, 1.0}, p3); }, {"strictly increasing", "times[2] = 1", "times[1] = 1"});
  expectConfigError([&] { QuinticSpline({0.0, 2.0, 1.0}, p3); }, {"strictly increasing", "times[2] = 1"});
  expectConfigError([&] { QuinticSpline({-1.0, 0.0, 1.0}, p3); }, {"times[0] must be >= 0", "-1"});
  expectConfigError([&] { QuinticSpline({0.0, 1.0, std::nan("")}, p3); }, {"strictly increasing", "times[2] = nan"});
  expectConfigError([&] { QuinticSpline({0.0, 1.0, 2.0}, p3, Eigen::MatrixXd::Zero(3, 3)); },
                    {"velocities must be empty", "2 x 3", "got 3 x 3"});
  expectConfigError([&] { QuinticSpline({0.0, 1.0, 2.0}, p3, Eigen::MatrixXd(), Eigen::MatrixXd::Zero(2, 2)); },
                    {"accelerations must be empty", "got 2 x 2"});
  Eigen::MatrixXd bad = p3;
  bad(1, 2) = std::numeric_limits<double>::infinity();
  expectConfigError([&] { QuinticSpline({0.0, 1.0, 2.0}, bad); }, {"positions at waypoint 2 are not finite"});
  expectConfigError([&] { QuinticSpline({0.0, 1.0, 2.0}, p3, bad); }, {"velocities at waypoint 2 are not finite"});
  expectConfigError([&] { QuinticSpline({0.0, 1.0}, Eigen::MatrixXd(0, 2)); }, {"at least one row"});
  expectConfigError([&] { QuinticSpline::fromSegmentDurations({1.0}, p3); }, {"3 waypoints need 2 segment durations, got 1"});
  expectConfigError([&] { QuinticSpline::fromSegmentDurations({1.0, 0.0}, p3); },
                    {"segment duration 1", "ending at waypoint 2", "positive", "got 0"});
}

}  // namespace
}  // namespace trispace
