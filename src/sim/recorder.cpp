#include "trispace/sim/recorder.hpp"

#include <algorithm>
#include <cmath>

namespace trispace {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kHistLow = 0.01;   // us
constexpr double kHistRatio = 1.005;
const double kLogRatio = std::log(kHistRatio);
constexpr int kHistBins = 4618;     // up to 0.01 * 1.005^4618 = 1e8 us

}  // namespace

void RunLog::resize(int steps, int r, int n, int na, int pairs) {
  r_ = r;
  n_ = n;
  na_ = na;
  pairs_ = pairs;
  rows = steps;
  t.setZero(steps);
  xd.setZero(steps, r);
  x.setZero(steps, r);
  e.setZero(steps, r);
  q.setZero(steps, n);
  qdot.setZero(steps, n);
  qEst.setZero(steps, n);
  qdd.setZero(steps, n);
  a.setZero(steps, na);
  K.setZero(steps);
  dmin.setZero(steps);
  pairDistance.setZero(steps, pairs);
  status.assign(steps, StepStatus::Ok);
  stepTimeUs.setZero(steps);
}

void RunLog::truncate(int steps) {
  rows = steps;
  t.conservativeResize(steps);
  xd.conservativeResize(steps, Eigen::NoChange);
  x.conservativeResize(steps, Eigen::NoChange);
  e.conservativeResize(steps, Eigen::NoChange);
  q.conservativeResize(steps, Eigen::NoChange);
  qdot.conservativeResize(steps, Eigen::NoChange);
  qEst.conservativeResize(steps, Eigen::NoChange);
  qdd.conservativeResize(steps, Eigen::NoChange);
  a.conservativeResize(steps, Eigen::NoChange);
  K.conservativeResize(steps);
  dmin.conservativeResize(steps);
  pairDistance.conservativeResize(steps, Eigen::NoChange);
  status.resize(steps);
  stepTimeUs.conservativeResize(steps);
}

void RunLog::begin(int plannedSteps) { resize(plannedSteps, r_, n_, na_, pairs_); }

void RunLog::record(const StepRecord& s) {
  const int k = s.k;
  if (k >= rows) return;  // an open-ended run longer than planned keeps its first rows
  t[k] = s.t;
  xd.row(k) = s.xd->transpose();
  x.row(k) = s.x->transpose();
  e.row(k) = s.e->transpose();
  q.row(k) = s.q->transpose();
  qdot.row(k) = s.qdot->transpose();
  qEst.row(k) = s.qEst->transpose();
  qdd.row(k) = s.qdd->transpose();
  a.row(k) = s.a->transpose();
  K[k] = s.K;
  dmin[k] = s.dmin;
  if (s.pairDistances && pairDistance.cols() > 0) pairDistance.row(k) = s.pairDistances->transpose();
  status[k] = s.status;
  stepTimeUs[k] = s.stepTimeUs;
}

void RunLog::end(int steps) {
  if (steps < rows) truncate(steps);
}

LatencyHistogram::LatencyHistogram() : bins_(kHistBins, 0) {}

void LatencyHistogram::clear() {
  std::fill(bins_.begin(), bins_.end(), 0);
  count_ = below_ = 0;
  sum_ = max_ = 0.0;
}

void LatencyHistogram::add(double us) noexcept {
  if (!std::isfinite(us)) return;
  ++count_;
  sum_ += us;
  max_ = count_ == 1 ? us : std::max(max_, us);
  if (us < kHistLow) {
    ++below_;
    return;
  }
  const int bin = std::min(kHistBins - 1, static_cast<int>(std::log(us / kHistLow) / kLogRatio));
  ++bins_[bin];
}

double LatencyHistogram::mean() const { return count_ > 0 ? sum_ / static_cast<double>(count_) : kNaN; }
double LatencyHistogram::max() const { return count_ > 0 ? max_ : kNaN; }

double LatencyHistogram::percentile(double p) const {
  if (count_ == 0) return kNaN;
  // The sample of rank p (count - 1), located inside its bin by linear interpolation.
  const double rank = std::clamp(p, 0.0, 1.0) * static_cast<double>(count_ - 1);
  if (rank < static_cast<double>(below_)) return kHistLow;
  double seen = static_cast<double>(below_);
  for (int b = 0; b < kHistBins; ++b) {
    const double inBin = static_cast<double>(bins_[b]);
    if (inBin > 0 && rank < seen + inBin) {
      const double lo = kHistLow * std::exp(b * kLogRatio), hi = lo * kHistRatio;
      return std::min(max_, lo + (hi - lo) * (rank - seen + 0.5) / inBin);
    }
    seen += inBin;
  }
  return max_;
}

MetricsAccumulator::MetricsAccumulator(const Model& model, bool hasPairs)
    : m_(model.m), p_(model.p), hasPairs_(hasPairs), sqErr_(VecX::Zero(model.r)) {
  reset();
}

void MetricsAccumulator::reset() {
  sqErr_.setZero();
  forceNormSum_ = directNormSum_ = pc2_ = pd2_ = 0.0;
  minK_ = std::numeric_limits<double>::infinity();
  minD_ = std::numeric_limits<double>::infinity();
  steps_ = 0;
  statusCounts_.fill(0);
  stepTimes_.clear();
}

void MetricsAccumulator::add(const VecX& e, const VecX& a, double K, double dmin, StepStatus status,
                             double stepTimeUs) noexcept {
  sqErr_ += e.cwiseAbs2();
  const double forceNorm = a.head(m_).norm();
  const double directNorm = a.tail(p_).norm();
  forceNormSum_ += forceNorm;
  directNormSum_ += directNorm;
  pc2_ += forceNorm * forceNorm;
  pd2_ += directNorm * directNorm;
  if (std::isfinite(K)) minK_ = std::min(minK_, K);
  if (hasPairs_ && std::isfinite(dmin)) minD_ = std::min(minD_, dmin);
  const int s = static_cast<int>(status);
  if (s >= 0 && s < kStepStatusCount) ++statusCounts_[static_cast<size_t>(s)];
  stepTimes_.add(stepTimeUs);
  ++steps_;
}

RunMetrics MetricsAccumulator::finish() const {
  RunMetrics mt;
  const int done = std::max(1, steps_);
  mt.steps = steps_;
  mt.statusCounts = statusCounts_;
  mt.qpFailures = steps_ - statusCounts_[static_cast<size_t>(StepStatus::Ok)];
  mt.rmse = (sqErr_ / done).cwiseSqrt();
  mt.avgCableForceNorm = forceNormSum_ / done;
  mt.avgDirectNorm = p_ > 0 ? directNormSum_ / done : kNaN;
  mt.PE = std::sqrt(sqErr_.sum());
  mt.PC = std::sqrt(pc2_);
  mt.PD = std::sqrt(pd2_);
  mt.minManipulability = std::isfinite(minK_) ? minK_ : kNaN;
  mt.minDistance = hasPairs_ ? (std::isfinite(minD_) ? minD_ : std::numeric_limits<double>::infinity()) : kNaN;
  mt.stepMeanUs = stepTimes_.mean();
  mt.stepP50Us = stepTimes_.percentile(0.5);
  mt.stepP99Us = stepTimes_.percentile(0.99);
  mt.stepMaxUs = stepTimes_.max();
  return mt;
}

}  // namespace trispace
