#include "trispace/online/trials.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "trispace/dynamics/dynamics.hpp"
#include "trispace/kinematics/kinematics.hpp"
#include "trispace/learning/reference_learning.hpp"
#include "trispace/qp/qp.hpp"
#include "trispace/sim/estimation.hpp"

namespace trispace {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Clock = std::chrono::steady_clock;

// What the summary of a trial needs beyond the run's metrics, watched on the loop thread; every
// step is passed on to the trial's own recorder (its log).
class TrialMonitor final : public RunRecorder {
 public:
  explicit TrialMonitor(RunRecorder* inner) : inner_(inner) {}
  void begin(int planned) override {
    maxError_ = 0.0;
    minForce_ = std::numeric_limits<double>::infinity();
    maxForce_ = -std::numeric_limits<double>::infinity();
    if (inner_) inner_->begin(planned);
  }
  void record(const StepRecord& step) override {
    maxError_ = std::max(maxError_, step.e->norm());
    if (step.k >= 0 && step.k < qEst_.cols()) {  // sized before the trial: no allocation here
      qEst_.col(step.k) = *step.qEst;
      xd_.col(step.k) = *step.xd;
      if (step.mocap && step.mocap->size() == mocap_.rows()) {
        mocap_.col(step.k) = *step.mocap;
        hasMocap_[step.k] = 1;
      }
    }
    const int m = static_cast<int>(forces_);
    if (m > 0) {
      minForce_ = std::min(minForce_, step.a->head(m).minCoeff());
      maxForce_ = std::max(maxForce_, step.a->head(m).maxCoeff());
    }
    if (inner_) inner_->record(step);
  }
  void end(int steps) override {
    if (inner_) inner_->end(steps);
  }
  void flush() override {
    if (inner_) inner_->flush();
  }
  void setCables(int m) { forces_ = m; }
  // Keep what reference learning needs, per step: the estimate, the reference, the motion capture.
  void keepTrace(int n, int r, int steps) {
    qEst_ = MatX::Zero(n, steps);
    xd_ = MatX::Zero(r, steps);
    mocap_ = MatX::Zero(r, steps);
    hasMocap_.assign(static_cast<size_t>(steps), 0);
  }
  const MatX& qEst() const { return qEst_; }
  const MatX& xd() const { return xd_; }
  const MatX& mocap() const { return mocap_; }
  bool hasMocap(int k) const { return hasMocap_[static_cast<size_t>(k)] != 0; }
  double maxError() const { return maxError_; }
  double minForce() const { return minForce_; }
  double maxForce() const { return maxForce_; }

 private:
  RunRecorder* inner_;
  MatX qEst_, xd_, mocap_;
  std::vector<char> hasMocap_;
  int forces_ = 0;
  double maxError_ = 0.0, minForce_ = 0.0, maxForce_ = 0.0;
};

// A trial that did not end by the run's own outcome (lost feedback, a stop signal): the session
// stops there, so that a resumed session runs it again.
struct SessionInterrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A stop requested, or the robot failed (not the controller): not the trial's outcome to score.
bool interruptsSession(const OnlineResult& r) {
  return r.safeStop.triggered && (r.safeStop.robotFault || r.safeStop.reason.rfind("stopped by", 0) == 0);
}

bool sameTheta(const VecX& a, const VecX& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (a[i] == b[i]) continue;  // also -inf == -inf (beta = 0)
    if (!(std::abs(a[i] - b[i]) <= 1e-9 * (1.0 + std::abs(a[i])))) return false;
  }
  return true;
}

// Minimum jerk: s in [0, 1] -> (sigma, dsigma/ds, d2sigma/ds2).
void minimumJerk(double s, double& sigma, double& dsigma, double& ddsigma) {
  s = std::clamp(s, 0.0, 1.0);
  sigma = s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
  dsigma = 30.0 * s * s * (1.0 - s) * (1.0 - s);
  ddsigma = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s);
}

// The return move on a force-controlled robot (plant.mode: force), where lengths are not
// commands: joint-space computed torque around the same minimum-jerk path,
//   qdd_d = qdd_c + Kd (qdot_c - qdot) + Kp (q_c - q),   w = M qdd_d + C + G,
// with the joint baseline's gains (control.computed_torque.joint_kp, joint_kd; docs/baselines.md),
// the estimate from the trials' own estimator (the experiment's sensing) on the feedback. The
// actuation is the least-squares one within the bounds, min ||B a - w||^2 + eps ||a||^2 over
// a_min <= a <= a_max, which always has an answer: where no actuation gives w exactly (an HCDR far
// from its start) the path is followed as closely as the bounds allow, and the watchdog's checks
// and the final error say whether it got there. Every trial's controller is free to end anywhere
// (a failed one with its self-motion astray), hence a law on every joint rather than the
// experiment's own controller, which tracks the operational pose only.
class ForceReturnLaw {
 public:
  ForceReturnLaw(const Model& model, const ControllerSettings& settings)
      : model_(model),
        data_(model),
        kp_(settings.computedTorque.jointKp.size() == model.n ? settings.computedTorque.jointKp
                                                                : VecX::Constant(model.n, 200.0)),
        kd_(settings.computedTorque.jointKd.size() == model.n ? settings.computedTorque.jointKd
                                                                : VecX::Constant(model.n, 28.0)),
        solver_(model.m + model.p, 0, 0),
        problem_(solver_.makeProblem()),
        result_(solver_.makeResult()),
        qdd_(model.n),
        qddModel_(VecX::Zero(model.n)),
        w_(model.n),
        a_(model.aMin.cwiseMax(0.0).cwiseMin(model.aMax)) {
    problem_.lb = model.aMin;
    problem_.ub = model.aMax;
  }
  // The actuation for estimate (q, qdot) and path point (qc, qdc, qddc); false (a keeps the last
  // answer) when the model or the QP gave none.
  bool step(const VecX& q, const VecX& qdot, const VecX& qc, const VecX& qdc, const VecX& qddc) noexcept {
    updateDynamics(model_, data_, q, qdot);
    qdd_ = qddc;
    qdd_ += kd_.cwiseProduct(qdc - qdot);
    qdd_ += kp_.cwiseProduct(qc - q);
    w_.noalias() = data_.M * qdd_;
    w_ += data_.C;
    w_ += data_.G;
    if (!w_.allFinite() || !data_.B.allFinite()) return false;
    problem_.H.noalias() = data_.B.transpose() * data_.B;
    const double eps = 1e-9 * std::max(1.0, problem_.H.diagonal().maxCoeff());
    problem_.H.diagonal().array() += eps;
    problem_.c.noalias() = -data_.B.transpose() * w_;
    if (solver_.solve(problem_, result_, true) != qp::Status::Optimal || !result_.z.allFinite()) return false;
    a_ = result_.z;
    forwardDynamics(model_, data_, a_, qddModel_);
    return true;
  }
  const VecX& actuation() const { return a_; }
  // The model's acceleration under that actuation (the Kalman filter's process input).
  const VecX& acceleration() const { return qddModel_; }

 private:
  const Model& model_;
  Data data_;
  VecX kp_, kd_;
  qp::Solver solver_;
  qp::Problem problem_;
  qp::Result result_;
  VecX qdd_, qddModel_, w_, a_;
};

// The error reference learning learns from, x_d - x over the trial's first `steps` steps, with x
// what the controller is given: forward kinematics of its estimate, or the motion capture (the
// last frame held; before the first, the estimate's pose). Later steps (a shortened trial) are 0.
MatX learnedError(const Model& model, const TrialMonitor& m, int steps, ReferenceLearningSettings::Source source) {
  Data data(model);
  const Eigen::Index total = m.xd().cols();
  MatX e = MatX::Zero(model.r, total);
  VecX col(model.r);
  int lastFrame = -1;
  for (int k = 0; k < steps && k < total; ++k) {
    if (source == ReferenceLearningSettings::Source::Mocap && m.hasMocap(k)) lastFrame = k;
    if (lastFrame >= 0) {
      e.col(k) = m.xd().col(k) - m.mocap().col(lastFrame);
      continue;
    }
    linkPoses(model, data, m.qEst().col(k));
    operationalPose(model, data);
    operationalError(model, data, m.xd().col(k), col);
    e.col(k) = col;
  }
  return e;
}

}  // namespace

Evaluation trialEvaluation(const TrialRecord& t) {
  Evaluation e;
  e.index = t.index;
  e.iteration = t.iteration;
  e.theta = t.theta;
  e.success = t.success;
  e.failureReason = t.failureReason;
  e.PE = t.PE;
  e.PC = t.PC;
  e.PD = t.PD;
  e.metrics.steps = t.steps;
  e.metrics.PE = t.PE;
  e.metrics.PC = t.PC;
  e.metrics.PD = t.PD;
  e.plannedSteps = t.plannedSteps;
  e.wallTimeS = t.wallTimeS;
  return e;
}

LearningResult scoreTrials(const std::vector<TrialRecord>& trials, const LearningSettings& learning,
                           const VecX& theta0) {
  std::vector<Evaluation> evaluations;
  for (const TrialRecord& t : trials) evaluations.push_back(trialEvaluation(t));
  const int perIteration =
      learning.method == LearningSettings::Method::ParticleSwarm ? std::max(1, learning.particles) : 0;
  return scoreEvaluations(std::move(evaluations), learning, theta0, perIteration);
}

ReturnMove returnToStart(const RunSetup& setup, Robot& robot, const OnlineSettings& online, const VecX& q,
                         double duration, double settle) {
  const Model& model = *setup.model;
  const double Ts = 1.0 / setup.run.frequency;
  const bool realtime = online.realtime;
  const Seconds origin = realtime ? monotonicNow() : 0.0;
  robot.setClockOrigin(origin);
  auto now = [&](Seconds virtualTime) { return realtime ? monotonicNow() - origin : virtualTime; };
  auto advanceRobot = [&](Seconds to) {
    if (online.simulation) online.simulation->advanceTo(to);
  };
  Feedback fb(model), valid(model);
  const Watchdog watchdog(model, online.watchdog);
  // The newest of what arrived that the watchdog accepts: a NaN or impossible sample is no sign of life.
  FeedbackVerdict refused = FeedbackVerdict::Valid;  // the last refusal since the last valid sample
  auto takeValid = [&] {
    bool got = false;
    while (robot.next(fb)) {
      const FeedbackVerdict verdict = watchdog.check(fb);
      if (verdict == FeedbackVerdict::Valid) {
        valid = fb;
        got = true;
        refused = FeedbackVerdict::Valid;
      } else {
        refused = verdict;
      }
    }
    return got;
  };
  // Why no valid sample came: the robot was silent, or what it sent was refused (then which check).
  auto noValidFeedback = [&](const std::string& what) {
    if (refused == FeedbackVerdict::Valid) return what;
    std::string why = what + ": what the robot sends is refused (" + feedbackVerdictName(refused) + ")";
    if (refused == FeedbackVerdict::JointOutOfRange)
      why += "; the move back starts only within the joint range plus its margin (online.joint_margin): move it back by hand";
    return why;
  };
  ForwardKinematicsSolver fk(model, setup.sensing.fk);
  Data data(model);
  Command c(model);
  c.period = Ts;
  c.forces = model.fMin;  // pretension for winches that take a force feed-forward
  ReturnMove result;
  // The move is abandoned: the robot holds where it was last seen (or at the command), told more than once.
  auto abandon = [&](std::string why) {
    result.abandoned = std::move(why);
    result.time = now(0.0);
    c.hold = true;
    c.lengths = valid.lengths;
    c.activePositions = valid.active;
    c.rates.setZero();
    c.activeRates.setZero();
    for (int i = 0; i < 3; ++i) robot.send(c);
    return result;
  };
  advanceRobot(now(0.0));
  while (!takeValid()) {
    if (!realtime || now(0.0) > online.watchdog.startupTimeout) {  // nothing to hold at
      result.abandoned = noValidFeedback("no valid feedback from the robot within the start-up timeout");
      result.time = now(0.0);
      return result;
    }
    sleepUntil(monotonicNow() + 1e-3);
    advanceRobot(now(0.0));
  }
  // Warm-started at q: the trials end near where they begin, but a failed one may end far off,
  // where Levenberg-Marquardt needs more than one solve's iterations: it goes on from where it
  // stopped, up to 20 solves, and a residual that no longer falls from one solve to the next
  // (relative change below 1e-9) is taken as its minimum: the noisy, inconsistent lengths of a
  // real robot can leave a valley along which the iteration creeps without meeting its step test.
  VecX qStart = q;
  bool startConverged = false;
  double lastResidual = std::numeric_limits<double>::infinity();
  for (int attempt = 0; attempt < 20 && !startConverged && qStart.allFinite(); ++attempt) {
    const FkResult r = fk.solve(valid.lengths, valid.active, qStart);
    startConverged = r.converged || std::abs(lastResidual - r.residual) <= 1e-9 * r.residual;
    lastResidual = r.residual;
  }
  if (!startConverged || !qStart.allFinite()) return abandon("the start's forward kinematics did not converge");
  const double maxAge = online.watchdog.maxAgePeriods * Ts;
  Seconds lastArrival = now(0.0);
  VecX qc(model.n), qdc(model.n), qddc(model.n);
  const bool forceMode = setup.plant.mode == ActuationMode::Force;
  std::unique_ptr<ForceReturnLaw> law;
  // The trials' own estimator (the experiment's sensing: forward kinematics, then its finite
  // difference or Kalman filter), from the start's pose at rest.
  StateEstimator estimator(model, setup.sensing);
  estimator.reset(qStart, VecX::Zero(model.n));
  double sampleStamp = valid.sourceStamp;
  if (forceMode) law = std::make_unique<ForceReturnLaw>(model, setup.controller);
  const int steps = static_cast<int>(std::ceil((duration + settle) / Ts));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * Ts;
    if (realtime) sleepUntil(origin + t);
    const Seconds wake = now(t);
    advanceRobot(wake);
    if (online.stopSignal && online.stopSignal->load())
      return abandon(online.stopSignal->load() == 15 ? "stopped by SIGTERM" : "stopped by SIGINT");
    if (takeValid()) lastArrival = wake;
    if (wake - lastArrival > maxAge + 1e-9)  // the robot is gone: stop commanding it
      return abandon(noValidFeedback("no valid feedback for " + std::to_string(std::lround((wake - lastArrival) * 1e3)) + " ms"));
    c.stamp = wake;
    double sigma = 1.0, dsigma = 0.0, ddsigma = 0.0;
    if (forceMode) {
      // The path where the robot is now; the actuation acts from now until the next command.
      if (duration > 0.0) minimumJerk(t / duration, sigma, dsigma, ddsigma);
      qc = qStart + sigma * (q - qStart);
      qdc = (duration > 0.0 ? dsigma / duration : 0.0) * (q - qStart);
      qddc = (duration > 0.0 ? ddsigma / (duration * duration) : 0.0) * (q - qStart);
      if (valid.sourceStamp != sampleStamp) {  // a new sample: the estimate moves on
        const double dt = valid.sourceStamp - sampleStamp;
        sampleStamp = valid.sourceStamp;
        // A sample whose forward kinematics stopped at its iteration limit still moves the
        // estimate (Levenberg-Marquardt only takes steps that lower the residual): as in a trial,
        // where the runner fails the run on it, this move goes on, and the trial that follows
        // says whether the pose is one it can start from.
        estimator.estimate(valid.lengths, valid.active, std::isfinite(dt) && dt > 0.0 ? dt : Ts);
        if (!estimator.q().allFinite() || !estimator.qdot().allFinite())
          return abandon("the estimate from the feedback is not finite");
      }
      law->step(estimator.q(), estimator.qdot(), qc, qdc, qddc);  // on a failed step the last actuation stays
      estimator.setCommandedAcceleration(law->acceleration());
      c.forces = law->actuation().head(model.m);
      c.activeEfforts = law->actuation().tail(model.p);
      c.lengths = valid.lengths;  // where it is, for the robot's own checks (as the trials send)
      c.rates.setZero();
      c.activePositions = valid.active;
      c.activeRates.setZero();
      c.qEstimate = estimator.q();
    } else {
      // The lengths are for the end of this period.
      if (duration > 0.0) minimumJerk((t + Ts) / duration, sigma, dsigma, ddsigma);
      qc = qStart + sigma * (q - qStart);
      qdc = (duration > 0.0 ? dsigma / duration : 0.0) * (q - qStart);
      updateCableKinematics(model, data, qc);
      c.lengths = data.l;
      c.rates.noalias() = data.L * qdc;
      for (int j = 0; j < model.p; ++j) {
        c.activePositions[j] = qc[model.activeDofs[j]];
        c.activeRates[j] = qdc[model.activeDofs[j]];
      }
      c.qEstimate = qc;
    }
    c.feedbackSourceStamp = valid.sourceStamp;
    const SendStatus sent = robot.send(c);
    if (sent != SendStatus::Sent)
      return abandon(std::string("the robot did not take the command (") + sendStatusName(sent) +
                     (robot.faultDetail() ? std::string(": ") + robot.faultDetail() : std::string()) + ")");
  }
  result.time = now(0.0);
  if (forceMode) {  // the estimate the law drove to q (its forward kinematics may stop at its limit)
    result.errorNorm = (estimator.q() - q).norm();
    return result;
  }
  VecX qEnd = q;
  if (!fk.solve(valid.lengths, valid.active, qEnd).converged) {
    result.abandoned = "the end's forward kinematics did not converge";
    return result;
  }
  result.errorNorm = (qEnd - q).norm();
  return result;
}

TrialSessionResult runTrialSession(const RunSetup& given, const LearningSettings& learning, Robot& robot,
                                   const OnlineSettings& online, const TrialSettings& settings,
                                   const std::vector<TrialRecord>& previous, const TrialCallbacks& callbacks) {
  const RunSetup setup = withRunDefaults(given);
  const Model& model = *setup.model;
  TrialSessionResult out;
  OnlineRunner runner(setup, robot, online);
  const VecX& q0 = setup.run.q0;
  std::vector<TrialRecord>& trials = out.trials;
  bool ranOne = false;
  Scorer running(learning, true);
  // Reference learning: the correction the next trial tracks, and the last trial's u and e.
  const ReferenceLearningSettings& rl = learning.reference;
  const double rate = setup.run.frequency;
  if (rl.enabled && !previous.empty())
    throw ConfigError("--resume: a session with learning.reference cannot resume (its correction is not in trials.csv)");
  if (rl.enabled && rl.gain.size() != model.r)
    throw ConfigError("learning.reference.gain: expected " + std::to_string(model.r) + " values (one per operational row)");
  MatX u = MatX::Zero(model.r, runner.steps()), uLast, eLast;
  ReferenceCorrection table;
  ConvergenceEstimator convergence(rl, rate);
  VecX lastTheta;

  // One online trial with theta (or the record of it, resuming).
  auto trial = [&](const VecX& theta, int iteration) -> TrialRecord {
    const int index = static_cast<int>(trials.size());
    if (index < static_cast<int>(previous.size())) {
      const TrialRecord& done = previous[index];
      if (!sameTheta(done.theta, theta))
        throw ConfigError("--resume: trial " + std::to_string(index) +
                          " in trials.csv has another theta than the search asks for now (a different "
                          "experiment or learning section?)");
      trials.push_back(done);
      return done;
    }
    TrialRecord rec;
    rec.index = index;
    rec.iteration = iteration;
    rec.theta = theta;
    // Every trial, the first included, starts with the same move to the start and settle, so that
    // all of them begin alike (the first would otherwise start from where the robot settled).
    const ReturnMove back = returnToStart(setup, robot, online, q0, settings.returnDuration, settings.settleDuration);
    rec.returnErrorNorm = back.errorNorm;
    if (!back.done()) {
      char when[96];
      std::snprintf(when, sizeof when, "the move back to the start before trial %d was abandoned %.2f s into it: ",
                    index, back.time);
      throw SessionInterrupted(when + back.abandoned);
    }
    TrialMonitor monitor(callbacks.recorderFor ? callbacks.recorderFor(index) : nullptr);
    monitor.setCables(model.m);
    const bool mocapPE = learning.trackingError == LearningSettings::TrackingError::Mocap;
    if (mocapPE && !rl.enabled) monitor.keepTrace(model.n, model.r, runner.steps());
    if (rl.enabled) {
      if (rl.resetOnTheta && lastTheta.size() > 0 && !sameTheta(lastTheta, theta)) {
        u.setZero();
        uLast.resize(0, 0);
        convergence.clear();
      }
      lastTheta = theta;
      monitor.keepTrace(model.n, model.r, runner.steps());
      table = ReferenceCorrection(u, 1.0 / rate);
      runner.setReferenceCorrection(&table);
      rec.correction = u;
      rec.correctionMax = u.size() ? u.cwiseAbs().maxCoeff() : 0.0;
    }
    const OnlineResult r = runner.run(theta, &monitor);
    runner.setReferenceCorrection(nullptr);
    if (callbacks.trialDone) callbacks.trialDone(index);
    if (!ranOne) out.firstOnline = r;
    ranOne = true;
    if (interruptsSession(r)) throw SessionInterrupted(r.safeStop.reason);
    const auto scoreStart = Clock::now();
    rec.success = r.run.success;
    rec.failureReason = r.run.failureReason;
    rec.PE = r.run.metrics.PE;
    // P_E from the motion capture (learning.tracking_error: mocap): what a lab with a tracker
    // scores, where the encoders' estimate misses the attachment errors and the cables' stretch.
    if (mocapPE) rec.runPE = rec.PE;
    if (mocapPE) rec.PE = learnedError(model, monitor, r.run.metrics.steps, ReferenceLearningSettings::Source::Mocap).norm();
    rec.PC = r.run.metrics.PC;
    rec.PD = r.run.metrics.PD;
    rec.steps = r.run.metrics.steps;
    rec.plannedSteps = runner.steps();
    rec.maxErrorNorm = monitor.maxError();
    rec.minCableForce = monitor.minForce();
    rec.maxCableForce = monitor.maxForce();
    rec.rmseNorm = r.run.metrics.rmse.size() ? r.run.metrics.rmse.norm() : kNaN;
    rec.stepMeanUs = r.run.metrics.stepMeanUs;
    rec.stepP99Us = r.run.metrics.stepP99Us;
    rec.stepMaxUs = r.run.metrics.stepMaxUs;
    rec.wallTimeS = r.run.wallTimeS;
    rec.deadlineMisses = r.loop.deadlineMisses;
    rec.overruns = r.loop.overruns;
    rec.skippedPeriods = r.loop.skippedPeriods;
    rec.jitterP99Us = r.loop.jitterP99Us;
    rec.jitterMaxUs = r.loop.jitterMaxUs;
    rec.feedbackAgeMaxUs = r.loop.feedbackAgeMaxUs;
    rec.feedbackSamples = r.feedback.samples;
    rec.feedbackRejected = r.feedback.rejected;
    rec.staleEvents = r.feedback.staleEvents;
    rec.mocapFused = r.feedback.mocapFused;
    rec.logDropped = r.logDropped;
    // Evaluating P (eq 43) from the finished trial, as the paper timed it (under the running-best
    // normalisers; the session's scores below put every trial under the latest ones).
    const Evaluation e = trialEvaluation(rec);
    running.observe(e);
    rec.P = running.P(e);
    rec.scoreTimeUs = std::chrono::duration<double, std::micro>(Clock::now() - scoreStart).count();
    // Reference learning (after P is timed: the paper's figure is P's evaluation alone).
    if (rl.enabled) {
      const MatX e = learnedError(model, monitor, r.run.metrics.steps, rl.source);
      rec.learnedPE = e.norm();
      if (uLast.size() > 0 && rec.success) {  // the map from u to e, from this trial's change and the last's
        convergence.add(u - uLast, e - eLast);
        const ConvergenceCheck c = convergence.check();
        rec.contractionPerRow = c.factor;
        for (Eigen::Index i = 0; i < c.factor.size(); ++i)
          if (std::isfinite(c.factor[i]) && !(rec.contraction >= c.factor[i])) rec.contraction = c.factor[i];
        rec.contractionBandHz = c.bandHz;
      }
      if (rec.success) {  // a failed trial's error is not the task's: keep the correction
        uLast = u;
        eLast = e;
        u = nextReferenceCorrection(u, e, rl, rate);
      }
    }
    trials.push_back(rec);
    if (callbacks.afterTrial) callbacks.afterTrial(trials, scoreTrials(trials, learning, setup.theta0));
    return rec;
  };

  try {
    if (settings.learn) {
      LearningSettings ls = learning;
      VecX lower, upper;
      learningBounds(learning, setup.theta0, lower, upper);
      // --trials caps the search's budget.
      const int free = static_cast<int>((lower.array() != upper.array()).count());
      if (ls.method == LearningSettings::Method::ParticleSwarm)
        ls.iterations = std::max(1, std::min(ls.iterations, settings.trials / std::max(1, ls.particles)));
      else
        ls.iterations = std::max(1, std::min(ls.iterations, (settings.trials - 1) / (2 * free + 1)));
      const BatchFunction batch = [&](const std::vector<VecX>& thetas, int iteration) {
        std::vector<Evaluation> evals;
        for (const VecX& theta : thetas) evals.push_back(trialEvaluation(trial(theta, iteration)));
        return evals;
      };
      out.scores = optimiseTheta(ls, setup.theta0, lower, upper, model.p > 0, setup.seed, batch);
      out.learned = true;
    } else {
      for (int k = 0; k < settings.trials; ++k) trial(setup.theta0, 0);
    }
  } catch (const SessionInterrupted& e) {
    out.interrupted = true;
    out.interruption = e.what();
  }
  if (!out.learned) out.scores = scoreTrials(trials, learning, setup.theta0);
  return out;
}

}  // namespace trispace
