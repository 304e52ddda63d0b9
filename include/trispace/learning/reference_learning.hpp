#pragma once
// Reference learning between trials (issue 26, beyond the paper): the classic iterative-learning
// update of a correction u added to the operational reference,
//
//   u_{k+1} = Q (u_k + L shift_lead(e_k)),   e_k = x_d - x (trial k, as the controller knows x),
//
// with Q a zero-phase low-pass (a 2nd-order Butterworth run forward then backward) and L a gain
// per operational row with an optional lead of whole samples. With x ~ P (x_d + u) + d (the
// closed loop from reference to pose, d the repeatable disturbance), e_{k+1} = Q (I - L P) e_k + ...,
// so the error converges monotonically in the trial index when |Q(w)| |1 - L e^{i w lead Ts} P(w)| < 1
// at every frequency (the frequency-domain form of ||Q (I - L P)|| < 1; docs/learning.md).
// estimateConvergence estimates P(w) per row from two trials' changes in u and e and checks it.
// None of this is on the control path: the result is a table (trajectory/reference_correction.hpp).

#include <Eigen/Core>

#include "trispace/learning/settings.hpp"

namespace trispace {

// The causal 2nd-order Butterworth low-pass (bilinear transform, pre-warped to cutoffHz at
// rateHz), started in its steady state at the first sample. Throws ConfigError when the cutoff is
// not in (0, rateHz / 2).
Eigen::VectorXd butterworthLowPass(const Eigen::VectorXd& in, double cutoffHz, double rateHz);
// The same run forward and then backward in time (zero phase, magnitude squared), each end padded
// with its end value over a few time constants so the ends do not ring.
Eigen::VectorXd zeroPhaseLowPass(const Eigen::VectorXd& in, double cutoffHz, double rateHz);
// |Q(f)| of zeroPhaseLowPass at f (Hz): 1 / (1 + (tan(pi f / rate) / tan(pi fc / rate))^4).
double zeroPhaseLowPassGain(double f, double cutoffHz, double rateHz);

// u_{k+1} = Q (u_k + L shift_lead(e_k)), row by row (r x N each; the lead shifts e earlier by
// `lead` samples, the last value held). Throws ConfigError on mismatched sizes.
Eigen::MatrixXd nextReferenceCorrection(const Eigen::MatrixXd& u, const Eigen::MatrixXd& e,
                                        const ReferenceLearningSettings& s, double rateHz);

// The monotonic-convergence check from pairs of trials: du = u_{k+1} - u_k, de = e_{k+1} - e_k (r x N).
// Per row, P(f) = -S_{de du}(f) / S_{du du}(f), the cross spectra (Hann-windowed DFTs, smoothed over 5
// bins) summed over every pair added so far (an average over trials, as Welch's over segments: the
// non-repeatable part of de, which a single pair takes for the plant's answer, averages out), at
// the bins up to twice the Q cutoff where S_{du du} has at least 1e-2 of its peak; the factor is
// max_f |Q(f)| |1 - L e^{i 2 pi f lead Ts} P(f)|.
struct ConvergenceCheck {
  Eigen::VectorXd factor;     // per row: the largest contraction factor over the band (NaN: no band)
  Eigen::VectorXd worstHz;    // where it is largest
  Eigen::VectorXd gainAtDc;   // |P| at the first bin of the band: the loop's low-frequency gain
  double bandHz = 0.0;        // the band's upper edge
  int pairs = 0;              // trial pairs the estimate is from
  bool monotonic = false;     // every row's factor below 1
};

class ConvergenceEstimator {
 public:
  ConvergenceEstimator(const ReferenceLearningSettings& s, double rateHz) : s_(s), rate_(rateHz) {}
  // Adds one pair's changes (every pair the same size). Throws ConfigError on mismatched sizes.
  void add(const Eigen::MatrixXd& du, const Eigen::MatrixXd& de);
  ConvergenceCheck check() const;
  void clear() { pairs_ = 0; }

 private:
  ReferenceLearningSettings s_;
  double rate_;
  int pairs_ = 0, bins_ = 0;
  Eigen::Index samples_ = 0;
  Eigen::MatrixXd Suu_;   // r x (bins + 1)
  Eigen::MatrixXcd Seu_;  // r x (bins + 1)
};

// One pair's check (ConvergenceEstimator with one add).
ConvergenceCheck estimateConvergence(const Eigen::MatrixXd& du, const Eigen::MatrixXd& de,
                                     const ReferenceLearningSettings& s, double rateHz);

}  // namespace trispace
