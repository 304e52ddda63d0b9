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

Simulation::Simulation(std::shared_ptr<const Model> model, std::shared_ptr<const Trajectory> trajectory,
                       const ControllerSettings& controller, const PlantSettings& plant, const SensingSettings& sensing,
                       const RunSettings& run)
    : model_(std::move(model)),
      trajectory_(std::move(trajectory)),
      controller_(*model_, controller),
      plant_(*model_, plant),
      sensing_(sensing),
      sensor_(*model_, sensing),
      estimator_(*model_, sensing),
      run_(run),
      truthData_(*model_),
      ref_(model_->r),
      out_(*model_),
      eTrue_(VecX::Zero(model_->r)),
      lengths_(VecX::Zero(model_->m)),
      active_(VecX::Zero(model_->p)),
      metrics_(*model_, controller_.interference() != nullptr) {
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
}

RunResult Simulation::run(const VecX& theta, std::uint64_t seed, bool keepLog, const ProgressCallback& progress) {
  const int pairs = controller_.interference() ? static_cast<int>(controller_.interference()->pairDistances().size()) : 0;
  RunLog log(model_->r, model_->n, model_->m + model_->p, pairs);
  RunResult result = run(theta, seed, keepLog ? &log : nullptr, progress);
  if (keepLog) result.log = std::move(log);
  return result;
}

RunResult Simulation::run(const VecX& theta, std::uint64_t seed, RunRecorder* recorder,
                          const ProgressCallback& progress) {
  const auto wallStart = std::chrono::steady_clock::now();
  const Model& model = *model_;
  const double Ts = 1.0 / run_.frequency;
  const SensingSettings& sensing = sensing_;
  const VecX* pairDistances = controller_.interference() ? &controller_.interference()->pairDistances() : nullptr;

  RunResult result;
  if (recorder) recorder->begin(steps_);
  controller_.reset();
  plant_.reset(run_.q0, run_.qdot0);
  sensor_.reset(seed);
  estimator_.reset(run_.q0, run_.qdot0);
  metrics_.reset();
  int consecutiveFailures = 0;
  int done = 0;
  const int progressEvery = std::max(1, steps_ / 100);
  std::string failure;
  StepRecord rec;
  rec.xd = &ref_.x;
  rec.x = &truthData_.x;
  rec.e = &eTrue_;
  rec.q = &plant_.q();
  rec.qdot = &plant_.qdot();
  rec.qEst = &estimator_.q();
  rec.qdotEst = &estimator_.qdot();
  rec.qdd = &out_.qdd;
  rec.a = &out_.a;
  rec.pairDistances = pairDistances;

  for (int k = 0; k < steps_; ++k) {
    const double t = k * Ts;
    // Sensing and estimation (the first step starts from the known initial state).
    if (k > 0) {
      if (sensing.perfect) {
        estimator_.setExact(plant_.q(), plant_.qdot());
      } else {
        sensor_.measure(plant_.q(), lengths_, active_);
        if (!estimator_.estimate(lengths_, active_, Ts))
          failure = "state estimation: forward kinematics from the cable lengths did not converge";
      }
    }
    trajectory_->evaluate(t, ref_.x, ref_.xd, ref_.xdd);
    controller_.step(estimator_.q(), estimator_.qdot(), ref_, theta, Ts, out_);

    // The true error, at the plant's true pose.
    linkPoses(model, truthData_, plant_.q());
    operationalPose(model, truthData_);
    operationalError(model, truthData_, ref_.x, eTrue_);
    const double dmin = pairDistances ? out_.minDistance : kNaN;
    metrics_.add(eTrue_, out_.a, out_.manipulability, dmin, out_.status, out_.stepTimeUs);
    if (recorder) {
      rec.k = k;
      rec.t = t;
      rec.K = out_.manipulability;
      rec.dmin = dmin;
      rec.status = out_.status;
      rec.stepTimeUs = out_.stepTimeUs;
      recorder->record(rec);
    }
    done = k + 1;

    // Failure detection.
    consecutiveFailures = out_.status == StepStatus::Ok ? 0 : consecutiveFailures + 1;
    if (failure.empty()) failure = runFailure(run_.failure, plant_.q(), plant_.qdot(), eTrue_, consecutiveFailures, out_.status);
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
  if (recorder) recorder->end(done);

  result.success = failure.empty();
  result.failureReason = failure;
  if (result.success) result.failureTime = kNaN;
  result.metrics = metrics_.finish();
  result.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return result;
}

std::string runFailure(const FailureSettings& settings, const VecX& q, const VecX& qdot, const VecX& e,
                       int consecutiveQpFailures, StepStatus status) {
  if (!q.allFinite() || !qdot.allFinite()) return "the state became non-finite";
  const double errorNorm = e.norm();
  if (!(errorNorm <= settings.maxError)) {
    std::ostringstream s;
    s << "tracking error " << errorNorm << " passed the bound " << settings.maxError;
    return s.str();
  }
  if (consecutiveQpFailures >= settings.maxQpFailures)
    return "the QP failed for " + std::to_string(consecutiveQpFailures) + " consecutive steps (" +
           stepStatusName(status) + ")";
  return {};
}

}  // namespace trispace
