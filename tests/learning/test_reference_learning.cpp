// Reference learning (learning/reference_learning.hpp): the Q-filter is zero-phase, the update
// drives a known plant's repeatable error down trial by trial, and the convergence check finds
// the plant's |Q (1 - L P)| from two trials' changes, monotonic or not.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>

#include "trispace/learning/reference_learning.hpp"
#include "trispace/trajectory/reference_correction.hpp"

namespace trispace {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRate = 100.0;

// The phase (rad) and gain of y against sin(2 pi f t), projected over whole periods in the middle.
std::pair<double, double> phaseAndGain(const Eigen::VectorXd& y, double f) {
  double a = 0.0, b = 0.0, n = 0.0;
  for (Eigen::Index j = 200; j < 800; ++j) {
    const double t = static_cast<double>(j) / kRate;
    a += y[j] * std::sin(2 * kPi * f * t);
    b += y[j] * std::cos(2 * kPi * f * t);
    n += 1.0;
  }
  return {std::atan2(b, a), 2.0 * std::hypot(a, b) / n};
}

Eigen::VectorXd sine(double f, int N = 1000) {
  Eigen::VectorXd x(N);
  for (int j = 0; j < N; ++j) x[j] = std::sin(2 * kPi * f * j / kRate);
  return x;
}

TEST(ReferenceLearning, QFilterIsZeroPhaseWithTheSquaredButterworthGain) {
  const double f = 0.5, fc = 2.0;
  const auto [phase, gain] = phaseAndGain(zeroPhaseLowPass(sine(f), fc, kRate), f);
  EXPECT_NEAR(phase, 0.0, 1e-3);
  EXPECT_NEAR(gain, zeroPhaseLowPassGain(f, fc, kRate), 2e-3);
  // The same measure on the one-directional filter sees its lag (about 0.36 rad here): the
  // assertion above fails for a filter run one way only.
  const auto [causalPhase, causalGain] = phaseAndGain(butterworthLowPass(sine(f), fc, kRate), f);
  EXPECT_LT(causalPhase, -0.3);
  EXPECT_NEAR(causalGain * causalGain, zeroPhaseLowPassGain(f, fc, kRate), 2e-3);
  // Above the cutoff it attenuates by the fourth power.
  EXPECT_LT(phaseAndGain(zeroPhaseLowPass(sine(10.0), fc, kRate), 10.0).second, 0.003);
  // The ends do not ring: a constant stays itself.
  const Eigen::VectorXd c = zeroPhaseLowPass(Eigen::VectorXd::Constant(300, 0.7), fc, kRate);
  EXPECT_LT((c.array() - 0.7).abs().maxCoeff(), 1e-12);
  EXPECT_THROW(zeroPhaseLowPass(sine(f), 60.0, kRate), ConfigError);
}

// A known closed loop: x = P(x_d + u) + d, P(z) = (1 - a) z^-2 / (1 - a z^-1) (a lag and two
// samples of delay), d a repeatable disturbance. Returns e = x_d - x.
Eigen::MatrixXd plantError(const Eigen::MatrixXd& xd, const Eigen::MatrixXd& u, const Eigen::MatrixXd& d, double a) {
  Eigen::MatrixXd e(xd.rows(), xd.cols());
  for (Eigen::Index row = 0; row < xd.rows(); ++row) {
    double y = xd(row, 0) + u(row, 0);
    for (Eigen::Index j = 0; j < xd.cols(); ++j) {
      const Eigen::Index in = std::max<Eigen::Index>(0, j - 2);
      y = a * y + (1 - a) * (xd(row, in) + u(row, in));
      e(row, j) = xd(row, j) - y - d(row, j);
    }
  }
  return e;
}

double analyticFactor(const ReferenceLearningSettings& s, double a, double fMax) {
  double worst = 0.0;
  for (double f = 0.05; f <= fMax; f += 0.01) {
    const std::complex<double> z = std::polar(1.0, 2 * kPi * f / kRate);
    const std::complex<double> P = (1 - a) / (z * z * (1.0 - a / z));
    const double c = zeroPhaseLowPassGain(f, s.qCutoffHz, kRate) *
                     std::abs(1.0 - s.gain[0] * std::polar(1.0, 2 * kPi * f * s.lead / kRate) * P);
    worst = std::max(worst, c);
  }
  return worst;
}

struct Task {
  Eigen::MatrixXd xd, d;
  Task() : xd(1, 1000), d(1, 1000) {
    for (int j = 0; j < 1000; ++j) {
      const double t = j / kRate;
      const double ramp = std::min(1.0, t);  // from rest, as a trial starts
      // Content across the band, so that a change of u excites every frequency the check reads.
      xd(0, j) = ramp * (0.05 * std::sin(2 * kPi * 0.5 * t) + 0.01 * std::sin(2 * kPi * 1.7 * t) +
                         0.005 * std::sin(2 * kPi * 2.9 * t + 1.0) + 0.003 * std::sin(2 * kPi * 4.3 * t));
      d(0, j) = 0.002 * ramp * std::cos(2 * kPi * 0.3 * t + 0.4);
    }
  }
};

TEST(ReferenceLearning, TheUpdateLowersARepeatableErrorTrialByTrial) {
  const Task task;
  const double a = 0.8;
  ReferenceLearningSettings s;
  s.enabled = true;
  s.gain = Eigen::VectorXd::Constant(1, 0.8);
  s.lead = 4;
  s.qCutoffHz = 8.0;  // above the task's content (to 4.3 Hz): what Q cuts is not learned
  ASSERT_LT(analyticFactor(s, a, 2 * s.qCutoffHz), 1.0);
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(1, 1000);
  double last = plantError(task.xd, u, task.d, a).norm();
  const double first = last;
  for (int k = 0; k < 10; ++k) {
    u = nextReferenceCorrection(u, plantError(task.xd, u, task.d, a), s, kRate);
    const double now = plantError(task.xd, u, task.d, a).norm();
    // Down every trial until what Q leaves (its small (I - Q) part) is all there is.
    EXPECT_LT(now, last * (1.0 + 1e-3)) << "trial " << k + 1;
    last = now;
  }
  EXPECT_LT(last, 0.1 * first);
  // The table the controller looks up returns the samples on the grid and interpolates between.
  const ReferenceCorrection table(u, 1.0 / kRate);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(1), xd = x, xdd = x;
  table.addTo(0.305, x, xd, xdd);
  EXPECT_NEAR(x[0], 0.5 * (u(0, 30) + u(0, 31)), 1e-9);
  EXPECT_NEAR(xd[0], (u(0, 31) - u(0, 29)) / 0.02 * 0.5 + (u(0, 32) - u(0, 30)) / 0.02 * 0.5, 1e-9);
}

TEST(ReferenceLearning, ConvergenceCheckFindsThePlantsContractionFromTwoTrials) {
  const Task task;
  const double a = 0.8;
  // Two monotonic settings (0.34, 0.71) and one whose lead is far too long (|Q (1 - L P)| 1.49 near 1.8 Hz).
  struct Case {
    double gain;
    int lead;
  };
  for (const Case& k : {Case{0.8, 3}, Case{1.5, 0}, Case{1.0, 25}}) {
    const double gain = k.gain;
    const int lead = k.lead;
    ReferenceLearningSettings s;
    s.enabled = true;
    s.gain = Eigen::VectorXd::Constant(1, gain);
    s.lead = lead;
    s.qCutoffHz = 3.0;
    const Eigen::MatrixXd u0 = Eigen::MatrixXd::Zero(1, 1000);
    const Eigen::MatrixXd e0 = plantError(task.xd, u0, task.d, a);
    const Eigen::MatrixXd u1 = nextReferenceCorrection(u0, e0, s, kRate);
    const Eigen::MatrixXd e1 = plantError(task.xd, u1, task.d, a);
    const ConvergenceCheck c = estimateConvergence(u1 - u0, e1 - e0, s, kRate);
    const double expected = analyticFactor(s, a, c.bandHz);
    std::cout << "gain " << gain << ", lead " << lead << ": estimated " << c.factor[0] << ", analytic " << expected
              << std::endl;
    EXPECT_NEAR(c.factor[0], expected, 0.2 * expected) << "gain " << gain << ", lead " << lead;
    EXPECT_NEAR(c.gainAtDc[0], 1.0, 0.05);
    EXPECT_EQ(c.monotonic, expected < 1.0) << "gain " << gain << ", lead " << lead;
  }
}

}  // namespace
}  // namespace trispace
