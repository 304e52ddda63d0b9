#include "trispace/sim/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "trispace/dynamics/dynamics.hpp"

namespace trispace {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double percentile(VecX& sorted, double p) {
  if (sorted.size() == 0) return kNaN;
  const double pos = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<Eigen::Index>(std::floor(pos));
  const auto hi = std::min<Eigen::Index>(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

int stepsFor(const Trajectory& trajectory, const RunSettings& run) {
  const double duration = run.duration > 0.0 ? run.duration : trajectory.duration();
  const double steps = duration * run.frequency;
  if (!(steps <= 1e8)) {
    std::ostringstream what;  // %g: 1e300 s is not three hundred digits
    what << "simulation: " << duration << " s at " << run.frequency << " Hz is more than 1e8 control steps";
    throw ConfigError(what.str());
  }
  return std::max(1, static_cast<int>(std::llround(steps)));
}

}  // namespace

void RunLog::resize(int steps, int r, int n, int na, int pairs) {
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

Simulation::Simulation(std::shared_ptr<const Model> model, std::shared_ptr<const Trajectory> trajectory,
                       const ControllerSettings& controller, const PlantSettings& plant, const SensingSettings& sensing,
                       const RunSettings& run)
    : model_(std::move(model)),
      trajectory_(std::move(trajectory)),
      controller_(*model_, controller),
      plant_(*model_, plant),
      estimator_(*model_, sensing),
      run_(run),
      truthData_(*model_),
      ref_(model_->r),
      out_(*model_),
      eTrue_(VecX::Zero(model_->r)),
      sqErr_(VecX::Zero(model_->r)) {
  if (!trajectory_) throw ConfigError("simulation: no trajectory");
  if (trajectory_->dim() != model_->r)
    throw ConfigError("simulation: the trajectory has " + std::to_string(trajectory_->dim()) +
                      " dimensions but the model's operational space has r = " + std::to_string(model_->r));
  if (!(run_.frequency > 0.0) || !std::isfinite(run_.frequency))
    throw ConfigError("simulation: the control frequency must be positive");
  if (run_.q0.size() == 0) run_.q0 = model_->qInitial;
  if (run_.qdot0.size() == 0) run_.qdot0 = VecX::Zero(model_->n);
  if (run_.q0.size() != model_->n || run_.qdot0.size() != model_->n)
    throw ConfigError("simulation: the initial state needs n = " + std::to_string(model_->n) + " values");
  steps_ = stepsFor(*trajectory_, run_);
  stepTimes_.setZero(steps_);
}

RunResult Simulation::run(const VecX& theta, std::uint64_t seed, bool keepLog, const ProgressCallback& progress) {
  const auto wallStart = std::chrono::steady_clock::now();
  const Model& model = *model_;
  const int n = model.n, m = model.m, na = model.m + model.p;
  const double Ts = 1.0 / run_.frequency;
  const int pairs = controller_.interference() ? static_cast<int>(controller_.interference()->pairDistances().size()) : 0;

  RunResult result;
  RunLog& log = result.log;
  if (keepLog) log.resize(steps_, model.r, n, na, pairs);

  controller_.reset();
  plant_.reset(run_.q0, run_.qdot0);
  estimator_.reset(run_.q0, run_.qdot0, seed);
  sqErr_.setZero();
  RunMetrics& mt = result.metrics;
  double forceNormSum = 0.0, directNormSum = 0.0, pc2 = 0.0, pd2 = 0.0;
  mt.minManipulability = std::numeric_limits<double>::infinity();
  mt.minDistance = pairs > 0 ? std::numeric_limits<double>::infinity() : kNaN;
  int consecutiveFailures = 0;
  int done = 0;
  const int progressEvery = std::max(1, steps_ / 100);
  std::string failure;

  for (int k = 0; k < steps_; ++k) {
    const double t = k * Ts;
    // Sensing and estimation (the first step starts from the known initial state).
    if (k > 0 && !estimator_.update(plant_.q(), plant_.qdot(), Ts)) {
      failure = "state estimation: forward kinematics from the cable lengths did not converge";
    }
    trajectory_->evaluate(t, ref_.x, ref_.xd, ref_.xdd);
    controller_.step(estimator_.q(), estimator_.qdot(), ref_, theta, Ts, out_);

    // The true error, at the plant's true pose.
    linkPoses(model, truthData_, plant_.q());
    operationalPose(model, truthData_);
    operationalError(model, truthData_, ref_.x, eTrue_);
    sqErr_ += eTrue_.cwiseAbs2();
    const double forceNorm = out_.a.head(m).norm();
    const double directNorm = out_.a.tail(model.p).norm();
    forceNormSum += forceNorm;
    directNormSum += directNorm;
    pc2 += forceNorm * forceNorm;
    pd2 += directNorm * directNorm;
    if (std::isfinite(out_.manipulability)) mt.minManipulability = std::min(mt.minManipulability, out_.manipulability);
    if (pairs > 0 && std::isfinite(out_.minDistance)) mt.minDistance = std::min(mt.minDistance, out_.minDistance);
    stepTimes_[k] = out_.stepTimeUs;
    if (out_.status != StepStatus::Ok) ++mt.qpFailures;

    if (keepLog) {
      log.t[k] = t;
      log.xd.row(k) = ref_.x.transpose();
      log.x.row(k) = truthData_.x.transpose();
      log.e.row(k) = eTrue_.transpose();
      log.q.row(k) = plant_.q().transpose();
      log.qdot.row(k) = plant_.qdot().transpose();
      log.qEst.row(k) = estimator_.q().transpose();
      log.qdd.row(k) = out_.qdd.transpose();
      log.a.row(k) = out_.a.transpose();
      log.K[k] = out_.manipulability;
      log.dmin[k] = pairs > 0 ? out_.minDistance : kNaN;
      if (pairs > 0) log.pairDistance.row(k) = controller_.interference()->pairDistances().transpose();
      log.status[k] = out_.status;
      log.stepTimeUs[k] = out_.stepTimeUs;
    }
    done = k + 1;

    // Failure detection.
    consecutiveFailures = out_.status == StepStatus::Ok ? 0 : consecutiveFailures + 1;
    const double errorNorm = eTrue_.norm();
    if (failure.empty()) {
      if (!plant_.q().allFinite() || !plant_.qdot().allFinite()) {
        failure = "the state became non-finite";
      } else if (!(errorNorm <= run_.failure.maxError)) {
        std::ostringstream s;
        s << "tracking error " << errorNorm << " passed the bound " << run_.failure.maxError;
        failure = s.str();
      } else if (consecutiveFailures >= run_.failure.maxQpFailures) {
        failure = "the QP failed for " + std::to_string(consecutiveFailures) + " consecutive steps (" +
                  stepStatusName(out_.status) + ")";
      }
    }
    if (failure.empty() && k + 1 < steps_ && !plant_.step(out_.a, Ts, estimator_.q(), estimator_.qdot())) {
      failure = plant_.settings().mode == ActuationMode::Length
                    ? "plant: the commanded cable lengths could not be reached, or the state became non-finite"
                    : "plant: the state became non-finite";
    }
    if (!failure.empty()) {
      result.failureTime = t;
      break;
    }
    if (progress && (k % progressEvery == 0)) progress(k, steps_);
  }
  if (progress) progress(done, steps_);

  result.success = failure.empty();
  result.failureReason = failure;
  if (result.success) result.failureTime = kNaN;
  if (keepLog && done < steps_) log.truncate(done);

  mt.steps = done;
  mt.rmse = (sqErr_ / std::max(1, done)).cwiseSqrt();
  mt.avgCableForceNorm = forceNormSum / std::max(1, done);
  mt.avgDirectNorm = model.p > 0 ? directNormSum / std::max(1, done) : kNaN;
  mt.PE = std::sqrt(sqErr_.sum());
  mt.PC = std::sqrt(pc2);
  mt.PD = std::sqrt(pd2);
  if (!std::isfinite(mt.minManipulability)) mt.minManipulability = kNaN;
  VecX times = stepTimes_.head(done);
  std::sort(times.data(), times.data() + times.size());
  mt.stepMeanUs = done > 0 ? times.mean() : kNaN;
  mt.stepP50Us = percentile(times, 0.5);
  mt.stepP99Us = percentile(times, 0.99);
  mt.stepMaxUs = done > 0 ? times[done - 1] : kNaN;
  result.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return result;
}

}  // namespace trispace
