#include "trispace/learning/reference_learning.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "trispace/base/errors.hpp"

namespace trispace {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Biquad {
  double b0, b1, b2, a1, a2;
};

Biquad butterworth(double cutoffHz, double rateHz) {
  if (!(cutoffHz > 0.0) || !(cutoffHz < 0.5 * rateHz))
    throw ConfigError("the Q-filter's cutoff " + std::to_string(cutoffHz) + " Hz must be in (0, " +
                      std::to_string(0.5 * rateHz) + ") Hz (half the control rate)");
  const double K = std::tan(kPi * cutoffHz / rateHz), r2 = std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + r2 * K + K * K);
  const double b0 = K * K * norm;
  return {b0, 2.0 * b0, b0, 2.0 * (K * K - 1.0) * norm, (1.0 - r2 * K + K * K) * norm};
}

// Direct form II transposed, started as if the first input had been there forever (unit DC gain).
void runBiquad(const Biquad& f, std::vector<double>& x) {
  if (x.empty()) return;
  const double c = x.front();
  double z2 = (f.b2 - f.a2) * c, z1 = (f.b1 - f.a1) * c + z2;
  for (double& v : x) {
    const double in = v, y = f.b0 * in + z1;
    z1 = f.b1 * in - f.a1 * y + z2;
    z2 = f.b2 * in - f.a2 * y;
    v = y;
  }
}

}  // namespace

Eigen::VectorXd butterworthLowPass(const Eigen::VectorXd& in, double cutoffHz, double rateHz) {
  const Biquad f = butterworth(cutoffHz, rateHz);
  std::vector<double> x(in.data(), in.data() + in.size());
  runBiquad(f, x);
  return Eigen::Map<Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
}

Eigen::VectorXd zeroPhaseLowPass(const Eigen::VectorXd& in, double cutoffHz, double rateHz) {
  const Biquad f = butterworth(cutoffHz, rateHz);
  const Eigen::Index N = in.size();
  if (N == 0) return in;
  // Three time constants of the cutoff at either end, held at the end values.
  const Eigen::Index pad = static_cast<Eigen::Index>(std::ceil(3.0 * rateHz / (2.0 * kPi * cutoffHz))) + 1;
  std::vector<double> x(static_cast<size_t>(N + 2 * pad));
  for (Eigen::Index i = 0; i < pad; ++i) {
    x[static_cast<size_t>(i)] = in[0];
    x[static_cast<size_t>(N + pad + i)] = in[N - 1];
  }
  for (Eigen::Index i = 0; i < N; ++i) x[static_cast<size_t>(pad + i)] = in[i];
  runBiquad(f, x);
  std::reverse(x.begin(), x.end());
  runBiquad(f, x);
  std::reverse(x.begin(), x.end());
  Eigen::VectorXd out(N);
  for (Eigen::Index i = 0; i < N; ++i) out[i] = x[static_cast<size_t>(pad + i)];
  return out;
}

double zeroPhaseLowPassGain(double f, double cutoffHz, double rateHz) {
  const double ratio = std::tan(kPi * f / rateHz) / std::tan(kPi * cutoffHz / rateHz);
  return 1.0 / (1.0 + ratio * ratio * ratio * ratio);
}

Eigen::MatrixXd nextReferenceCorrection(const Eigen::MatrixXd& u, const Eigen::MatrixXd& e,
                                        const ReferenceLearningSettings& s, double rateHz) {
  if (u.rows() != e.rows() || u.cols() != e.cols() || s.gain.size() != u.rows())
    throw ConfigError("reference learning: the correction, the error and the gain differ in size");
  const Eigen::Index N = u.cols();
  Eigen::MatrixXd next(u.rows(), N);
  for (Eigen::Index row = 0; row < u.rows(); ++row) {
    Eigen::VectorXd v(N);
    for (Eigen::Index j = 0; j < N; ++j) {
      const Eigen::Index ahead = std::min<Eigen::Index>(N - 1, j + s.lead);
      v[j] = u(row, j) + s.gain[row] * e(row, ahead);
    }
    next.row(row) = zeroPhaseLowPass(v, s.qCutoffHz, rateHz).transpose();
  }
  return next;
}

void ConvergenceEstimator::add(const Eigen::MatrixXd& du, const Eigen::MatrixXd& de) {
  using C = std::complex<double>;
  const Eigen::Index r = du.rows(), N = du.cols();
  if (de.rows() != r || de.cols() != N || s_.gain.size() != r || (pairs_ > 0 && N != samples_))
    throw ConfigError("reference learning: the changes in u and e differ in size");
  if (pairs_ == 0) {
    samples_ = N;
    const double df = rate_ / static_cast<double>(N);
    bins_ = N < 8 ? 0 : static_cast<int>(std::floor(std::min(2.0 * s_.qCutoffHz, 0.45 * rate_) / df));
    Suu_ = Eigen::MatrixXd::Zero(r, bins_ + 1);
    Seu_ = Eigen::MatrixXcd::Zero(r, bins_ + 1);
  }
  ++pairs_;
  const int smooth = 2, top = bins_ + smooth;
  std::vector<C> U(static_cast<size_t>(top + 1)), E(static_cast<size_t>(top + 1));
  for (Eigen::Index row = 0; row < r && bins_ > 0; ++row) {
    for (int k = 0; k <= top; ++k) {  // Hann-windowed DFT of both at bins 0..top
      C su = 0.0, se = 0.0;
      for (Eigen::Index j = 0; j < N; ++j) {
        const double w = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(j) / static_cast<double>(N - 1));
        const C z = std::polar(w, -2.0 * kPi * k * static_cast<double>(j) / static_cast<double>(N));
        su += du(row, j) * z;
        se += de(row, j) * z;
      }
      U[static_cast<size_t>(k)] = su;
      E[static_cast<size_t>(k)] = se;
    }
    for (int k = 1; k <= bins_; ++k)
      for (int j = std::max(1, k - smooth); j <= k + smooth; ++j) {
        Suu_(row, k) += std::norm(U[static_cast<size_t>(j)]);
        Seu_(row, k) += E[static_cast<size_t>(j)] * std::conj(U[static_cast<size_t>(j)]);
      }
  }
}

ConvergenceCheck ConvergenceEstimator::check() const {
  using C = std::complex<double>;
  const Eigen::Index r = s_.gain.size();
  ConvergenceCheck out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.factor = Eigen::VectorXd::Constant(r, nan);
  out.worstHz = Eigen::VectorXd::Constant(r, nan);
  out.gainAtDc = Eigen::VectorXd::Constant(r, nan);
  out.pairs = pairs_;
  if (pairs_ == 0 || bins_ < 1) return out;
  const double df = rate_ / static_cast<double>(samples_);
  out.bandHz = bins_ * df;
  bool all = true;
  for (Eigen::Index row = 0; row < r; ++row) {
    const double peak = Suu_.row(row).maxCoeff();
    if (!(peak > 0.0)) {
      all = false;
      continue;
    }
    double worst = -1.0;
    for (int k = 1; k <= bins_; ++k) {
      if (Suu_(row, k) < 1e-2 * peak) continue;
      const double f = k * df;
      const C P = -Seu_(row, k) / Suu_(row, k);
      if (std::isnan(out.gainAtDc[row])) out.gainAtDc[row] = std::abs(P);
      const C lead = std::polar(1.0, 2.0 * kPi * f * s_.lead / rate_);
      const double c = zeroPhaseLowPassGain(f, s_.qCutoffHz, rate_) * std::abs(1.0 - s_.gain[row] * lead * P);
      if (c > worst) {
        worst = c;
        out.worstHz[row] = f;
      }
    }
    out.factor[row] = worst;
    all = all && worst < 1.0;
  }
  out.monotonic = all;
  return out;
}

ConvergenceCheck estimateConvergence(const Eigen::MatrixXd& du, const Eigen::MatrixXd& de,
                                     const ReferenceLearningSettings& s, double rateHz) {
  ConvergenceEstimator e(s, rateHz);
  e.add(du, de);
  return e.check();
}

}  // namespace trispace
