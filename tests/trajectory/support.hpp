#pragma once
// Helpers shared by the trajectory tests: sampling, finite-difference checks, random frames.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "trispace/base/errors.hpp"
#include "trispace/trajectory/shapes.hpp"
#include "trispace/trajectory/trajectory.hpp"

namespace trispace::test {

struct Sample {
  Eigen::VectorXd x, xd, xdd;
};

inline Sample sample(const Trajectory& traj, double t) {
  Sample s{Eigen::VectorXd::Zero(traj.dim()), Eigen::VectorXd::Zero(traj.dim()),
           Eigen::VectorXd::Zero(traj.dim())};
  traj.evaluate(t, s.x, s.xd, s.xdd);
  return s;
}

// Central differences with step h = kFdStep * min(1 s, shortest time scale of the trajectory)
// err by about h^2/6 |x'''| (truncation) plus eps |x| / h (rounding). Relative to the
// trajectory's peak velocity (acceleration) that is ~ (h / tau)^2 for a time scale tau (a
// segment, or 1 / angular rate) plus ~ eps |x| / (h |xdot|): below ~1e-7 for the random
// parameters here (angular rates up to ~60 rad/s, positions up to ~5 m). A tolerance of 1e-6
// keeps that margin while any wrong term in a derivative gives an error of order 1.
constexpr double kFdStep = 1e-5;       // s
constexpr double kFdTolerance = 1e-6;  // relative to the trajectory's peak velocity / acceleration

// The largest |component| of xd and xdd over a dense grid of [0, T]: the scale that makes the
// finite-difference error relative, and stays meaningful where the derivative crosses zero.
struct Scales {
  double velocity = 0.0, acceleration = 0.0;
};
inline Scales peakScales(const Trajectory& traj) {
  Scales s;
  constexpr int kGrid = 4000;
  for (int i = 0; i <= kGrid; ++i) {
    const Sample v = sample(traj, traj.duration() * i / kGrid);
    s.velocity = std::max(s.velocity, v.xd.cwiseAbs().maxCoeff());
    s.acceleration = std::max(s.acceleration, v.xdd.cwiseAbs().maxCoeff());
  }
  return s;
}

// `count` uniform random times in (0, T) at least `margin` away from every knot (where the third
// derivative jumps, so central differences of the acceleration are not accurate there).
inline std::vector<double> randomTimesAwayFrom(std::mt19937& rng, double duration, int count,
                                               std::vector<double> knots, double margin = 1e-3) {
  knots.push_back(0.0);
  knots.push_back(duration);
  std::uniform_real_distribution<double> uniform(0.0, duration);
  std::vector<double> times;
  while (static_cast<int>(times.size()) < count) {
    const double t = uniform(rng);
    if (std::all_of(knots.begin(), knots.end(), [&](double k) { return std::abs(t - k) > margin; }))
      times.push_back(t);
  }
  return times;
}

// The shortest interval between consecutive knots (a spline's segment), for the step above.
inline double shortestInterval(const std::vector<double>& knots) {
  double shortest = 1.0;
  for (std::size_t i = 1; i < knots.size(); ++i) shortest = std::min(shortest, knots[i] - knots[i - 1]);
  return shortest;
}

// Checks xd against central differences of x and xdd against central differences of xd.
inline void expectDerivativesMatchFiniteDifferences(const Trajectory& traj,
                                                    const std::vector<double>& times,
                                                    const std::string& label, double timeScale = 1.0) {
  const double h = kFdStep * std::min(1.0, timeScale);
  const Scales scale = peakScales(traj);
  ASSERT_GT(scale.velocity, 0.0) << label << ": the trajectory does not move";
  double worstV = 0.0, worstA = 0.0, worstVt = 0.0, worstAt = 0.0;
  for (const double t : times) {
    const Sample s = sample(traj, t), before = sample(traj, t - h), after = sample(traj, t + h);
    const double ev = ((after.x - before.x) / (2.0 * h) - s.xd).cwiseAbs().maxCoeff() / scale.velocity;
    const double ea = ((after.xd - before.xd) / (2.0 * h) - s.xdd).cwiseAbs().maxCoeff() / scale.acceleration;
    if (ev > worstV) worstV = ev, worstVt = t;
    if (ea > worstA) worstA = ea, worstAt = t;
  }
  EXPECT_LT(worstV, kFdTolerance) << label << ": velocity vs finite differences, worst at t = " << worstVt;
  EXPECT_LT(worstA, kFdTolerance) << label << ": acceleration vs finite differences, worst at t = " << worstAt;
}

inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

inline ShapeFrame randomFrame(std::mt19937& rng) {
  std::uniform_real_distribution<double> centre(-2.0, 2.0);
  return ShapeFrame::fromRotation(Eigen::Vector3d(centre(rng), centre(rng), centre(rng)), randomRotation(rng));
}

// Coordinates of a world point along the frame's axes (u, v, w), relative to its centre.
inline Eigen::Vector3d local(const ShapeFrame& f, const Eigen::VectorXd& x) {
  return f.axes().transpose() * (x.head<3>() - f.centre);
}

// Expects `build` to throw ConfigError whose message contains every one of `parts`.
template <typename Build>
void expectConfigError(Build build, const std::vector<std::string>& parts) {
  try {
    build();
    ADD_FAILURE() << "expected a ConfigError mentioning \"" << parts.front() << "\"";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "message: " << what << "\nmissing: " << p;
  }
}

}  // namespace trispace::test
