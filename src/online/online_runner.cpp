#include "trispace/online/online_runner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "trispace/dynamics/dynamics.hpp"
#include "trispace/kinematics/kinematics.hpp"

namespace trispace {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int plannedSteps(const Experiment& ex, double duration) {
  const double d = duration > 0.0 ? duration : (ex.run.duration > 0.0 ? ex.run.duration : ex.trajectory->duration());
  const double steps = d * ex.run.frequency;
  if (!(steps <= 1e9)) throw ConfigError("run: " + std::to_string(d) + " s is more than 1e9 control steps");
  return std::max(1, static_cast<int>(std::llround(steps)));
}

}  // namespace

struct OnlineRunner::Impl {
  Impl(const Experiment& ex, const WatchdogSettings& watchdogSettings)
      : controller(*ex.model, ex.controller),
        estimator(*ex.model, ex.sensing),
        commander(*ex.model, ex.plant),
        watchdog(*ex.model, watchdogSettings),
        data(*ex.model),
        feedback(*ex.model),
        candidate(*ex.model),
        lastValid(*ex.model),
        command(*ex.model),
        ref(ex.model->r),
        out(*ex.model),
        e(VecX::Zero(ex.model->r)),
        qTrue(VecX::Zero(ex.model->n)),
        qdotTrue(VecX::Zero(ex.model->n)),
        metrics(*ex.model, controller.interference() != nullptr) {}
  ReactiveController controller;
  StateEstimator estimator;
  LengthCommander commander;
  Watchdog watchdog;
  Data data;
  Feedback feedback, candidate, lastValid;
  Command command;
  Reference ref;
  StepOutput out;
  VecX e, qTrue, qdotTrue;
  MetricsAccumulator metrics;
  LatencyHistogram jitter, feedbackAge;
};

OnlineRunner::OnlineRunner(const Experiment& experiment, Robot& robot, const OnlineSettings& settings)
    : experiment_(experiment),
      robot_(robot),
      settings_(settings),
      impl_(std::make_unique<Impl>(experiment, settings.watchdog)) {
  steps_ = plannedSteps(experiment, settings.duration);
  const VecX& q0 = experiment.run.q0.size() ? experiment.run.q0 : experiment.model->qInitial;
  if (q0.size() != experiment.model->n) throw ConfigError("run: the initial state needs n values");
}

OnlineRunner::~OnlineRunner() = default;

OnlineResult OnlineRunner::run(const VecX& theta, RunRecorder* recorder, const OnlineProgress& progress) {
  Impl& s = *impl_;
  const Experiment& ex = experiment_;
  const Model& model = *ex.model;
  const double Ts = 1.0 / ex.run.frequency;
  const double maxAge = settings_.watchdog.maxAgePeriods * Ts;
  const VecX q0 = ex.run.q0.size() ? ex.run.q0 : model.qInitial;
  const VecX qdot0 = ex.run.qdot0.size() ? ex.run.qdot0 : VecX::Zero(model.n);
  const VecX* pairDistances = s.controller.interference() ? &s.controller.interference()->pairDistances() : nullptr;

  OnlineResult result;
  RunResult& run = result.run;
  result.loop.periodUs = Ts * 1e6;
  s.controller.reset();
  s.estimator.reset(q0, qdot0);
  // Samples arrive when the robot sends them, not a period apart: period 0 may read one a
  // millisecond after the start-up sample, and a period woken late is followed by one a short
  // gap later. A velocity differenced over such a gap is the sensors' noise divided by it (at
  // period 0 it gave the row-3 star a 1.1 rad/s kick from rest, which length mode turned into
  // motion); it is taken over half a period at least.
  s.estimator.setMinVelocityGap(0.5 * Ts);
  s.commander.reset(q0, qdot0);
  s.metrics.reset();
  s.jitter.clear();
  s.feedbackAge.clear();
  if (recorder) recorder->begin(steps_);

  const bool realtime = settings_.realtime;
  // The run's clock: seconds since `origin` when paced, the simulated time otherwise.
  const Seconds origin = realtime ? monotonicNow() : 0.0;
  robot_.setClockOrigin(origin);
  auto now = [&](Seconds virtualTime) { return realtime ? monotonicNow() - origin : virtualTime; };
  RealtimeStatus rt;
  if (realtime) rt = enterRealtime(settings_.lockMemory, settings_.realtimeScheduling, settings_.priority);
  result.loop.memoryLocked = rt.memoryLocked;
  result.loop.realtimeScheduling = rt.realtimeScheduling;
  result.loop.realtimeDetail = realtime ? rt.detail : "not real-time paced (--as-fast-as-possible)";

  std::string failure;  // the safe stop's reason; empty while running
  Seconds lastValidStamp = kNoTime, lastValidArrival = kNoTime;
  bool haveValid = false, stale = false;
  const auto wallStart = std::chrono::steady_clock::now();

  // Reads every sample that arrived since the last period, rejecting (and counting) those the
  // watchdog refuses, and estimates from the newest valid one; true when the estimate moved.
  auto takeFeedback = [&]() -> bool {
    bool valid = false;
    while (robot_.next(s.feedback)) {
      ++result.feedback.samples;
      const FeedbackVerdict verdict = s.watchdog.check(s.feedback);
      if (verdict != FeedbackVerdict::Valid) {
        ++result.feedback.rejected;
        result.feedback.lastRejection = feedbackVerdictName(verdict);
        continue;
      }
      s.candidate.stamp = s.feedback.stamp;
      s.candidate.arrival = s.feedback.arrival;
      s.candidate.sourceStamp = s.feedback.sourceStamp;
      s.candidate.lengths = s.feedback.lengths;
      s.candidate.active = s.feedback.active;
      valid = true;
    }
    if (!valid) return false;
    const Feedback& f = s.candidate;
    const double dt = haveValid && f.stamp > lastValidStamp ? f.stamp - lastValidStamp : Ts;
    const bool first = !haveValid;
    const bool converged = s.estimator.estimate(f.lengths, f.active, dt);
    if (first) s.estimator.setExact(s.estimator.q(), qdot0);  // no velocity from a single sample
    if (!converged && failure.empty())
      failure = "state estimation: forward kinematics from the cable lengths did not converge";
    s.lastValid.lengths = f.lengths;
    s.lastValid.active = f.active;
    s.lastValid.sourceStamp = f.sourceStamp;
    lastValidStamp = f.stamp;
    lastValidArrival = f.arrival;
    haveValid = true;
    stale = false;
    return true;
  };

  // The first valid sample, within the start-up timeout.
  {
    robot_.advanceTo(now(0.0));
    while (!takeFeedback()) {
      if (settings_.stopSignal && settings_.stopSignal->load()) break;
      if (!realtime || now(0.0) > settings_.watchdog.startupTimeout) break;
      sleepUntil(monotonicNow() + 1e-3);
      robot_.advanceTo(now(0.0));
    }
  }
  Seconds t0 = now(0.0);  // trajectory time 0 (moved on by the periods lost to late wake-ups)
  int done = 0, periods = 0, consecutiveQpFailures = 0;  // periods run; periods passed (with skipped ones)
  const int tenPercent = std::max(1, steps_ / 10);
  if (!haveValid) failure = "no valid feedback from the robot within the start-up timeout";

  OnlineStepInfo info;
  StepRecord rec;
  rec.xd = &s.ref.x;
  rec.x = &s.data.x;
  rec.e = &s.e;
  rec.q = &s.qTrue;
  rec.qdot = &s.qdotTrue;
  rec.qEst = &s.estimator.q();
  rec.qdotEst = &s.estimator.qdot();
  rec.qdd = &s.out.qdd;
  rec.a = &s.out.a;
  rec.pairDistances = pairDistances;
  rec.online = &info;

  int k = 0;  // the period: trajectory time k Ts
  for (; k < steps_ && failure.empty(); ++k) {
    const Seconds scheduled = t0 + k * Ts;
    if (realtime) sleepUntil(origin + scheduled);
    const Seconds wake = now(scheduled);
    const double late = wake - scheduled;
    if (realtime) s.jitter.add(std::max(0.0, late * 1e6));
    // Woken more than a period late (the system did not run us): the periods in between are
    // lost. The schedule moves on by them instead of running them back to back, and the
    // trajectory resumes where it was: the robot held its last command meanwhile, so resuming
    // the reference there asks for no jump.
    if (realtime && late >= Ts) {
      const int lost = static_cast<int>(std::floor(late / Ts));
      result.loop.skippedPeriods += lost;
      result.loop.deadlineMisses += lost;
      t0 += lost * Ts;
    }
    const double t = k * Ts;
    const Seconds deadline = t0 + t;
    robot_.advanceTo(wake);
    info.lateUs = late * 1e6;
    if (settings_.stopSignal && settings_.stopSignal->load()) {
      failure = settings_.stopSignal->load() == 15 ? "stopped by SIGTERM" : "stopped by SIGINT";
      break;
    }
    info.feedbackValid = takeFeedback() ? 1 : 0;
    if (!failure.empty()) break;
    const double age = wake - lastValidArrival;
    info.feedbackAgeUs = age * 1e6;
    s.feedbackAge.add(std::max(0.0, info.feedbackAgeUs));
    // The robot is lost when it has been silent for longer than the limit of our own running
    // time: a period we were not run for (woken late) does not count against the robot.
    if (age - std::max(0.0, late) > maxAge + 1e-9) {
      if (!stale) ++result.feedback.staleEvents;
      stale = true;
      std::ostringstream why;
      why << "no valid feedback for " << age * 1e3 << " ms (the limit is " << settings_.watchdog.maxAgePeriods
          << " periods, " << maxAge * 1e3 << " ms)";
      failure = why.str();
      break;
    }

    ex.trajectory->evaluate(t, s.ref.x, s.ref.xd, s.ref.xdd);
    s.controller.step(s.estimator.q(), s.estimator.qdot(), s.ref, theta, Ts, s.out);
    Command& c = s.command;
    c.stamp = wake;
    c.period = Ts;
    c.forces = s.out.a.head(model.m);
    c.activeEfforts = s.out.a.tail(model.p);
    if (ex.plant.mode == ActuationMode::Length) {
      if (!s.commander.command(s.out.a, Ts, s.estimator.q(), s.estimator.qdot()))
        failure = "the length-mode prediction became non-finite";
      c.lengths = s.commander.lengths();
      c.rates = s.commander.rates();
      c.activePositions = s.commander.active();
      c.activeRates = s.commander.activeRates();
    } else {
      // A force-controlled robot still gets the lengths it is at, for its own safety checks.
      c.lengths = s.lastValid.lengths;
      c.rates.setZero();
      c.activePositions = s.lastValid.active;
      c.activeRates.setZero();
    }
    c.hold = false;
    c.feedbackSourceStamp = s.lastValid.sourceStamp;
    c.targetTime = s.lastValid.sourceStamp + Ts;  // the prediction's time, on the robot's clock
    c.qEstimate = s.estimator.q();
    c.xDesired = s.ref.x;
    if (failure.empty()) robot_.send(c);

    // What the log and the metrics see: the robot's true pose where it is known, else the estimate.
    result.errorFromGroundTruth = robot_.groundTruth(s.qTrue, s.qdotTrue);
    if (!result.errorFromGroundTruth) {
      s.qTrue = s.estimator.q();
      s.qdotTrue = s.estimator.qdot();
    }
    linkPoses(model, s.data, s.qTrue);
    operationalPose(model, s.data);
    operationalError(model, s.data, s.ref.x, s.e);
    const double dmin = pairDistances ? s.out.minDistance : kNaN;
    s.metrics.add(s.e, s.out.a, s.out.manipulability, dmin, s.out.status, s.out.stepTimeUs);
    if (recorder) {
      rec.k = k;
      rec.t = t;
      rec.K = s.out.manipulability;
      rec.dmin = dmin;
      rec.status = s.out.status;
      rec.stepTimeUs = s.out.stepTimeUs;
      recorder->record(rec);
    }
    ++done;
    periods = k + 1;
    consecutiveQpFailures = s.out.status == StepStatus::Ok ? 0 : consecutiveQpFailures + 1;
    if (failure.empty()) failure = runFailure(ex.run.failure, s.qTrue, s.qdotTrue, s.e, consecutiveQpFailures, s.out.status);
    if (periods >= tenPercent && result.rssStartKb == 0) result.rssStartKb = residentMemoryKb();
    if (realtime && now(deadline) > deadline + Ts) {
      ++result.loop.deadlineMisses;
      if (late < 0.5 * Ts) ++result.loop.overruns;  // our own work took the period, not a late wake
    }
    if (progress) progress(periods, steps_);
  }

  if (!failure.empty()) {
    // Safe stop: hold where the robot last was, as far as we know it.
    SafeStopInfo& stop = result.safeStop;
    stop.triggered = true;
    stop.reason = failure;
    stop.time = k * Ts;
    stop.periodsAfterLastFeedback = haveValid ? (now(t0 + k * Ts) - lastValidArrival) / Ts : kNaN;
    Command& c = s.command;
    c.hold = true;
    c.targetTime = std::numeric_limits<double>::quiet_NaN();
    c.stamp = now(t0 + k * Ts);
    c.period = Ts;
    c.lengths = haveValid ? s.lastValid.lengths : s.commander.lengths();
    c.activePositions = haveValid ? s.lastValid.active : s.commander.active();
    c.rates.setZero();
    c.activeRates.setZero();
    c.forces = s.out.a.head(model.m);
    c.activeEfforts.setZero();
    for (int i = 0; i < 3; ++i) {  // more than once: a lost message must not leave the robot moving
      robot_.send(c);
      if (realtime) sleepUntil(monotonicNow() + Ts);
    }
  }
  if (realtime) leaveRealtime(rt);
  if (recorder) recorder->end(periods);
  if (progress) progress(periods, steps_);

  run.success = failure.empty();
  run.failureReason = failure;
  run.failureTime = run.success ? kNaN : k * Ts;
  run.metrics = s.metrics.finish();
  run.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  result.loop.jitterP50Us = realtime ? s.jitter.percentile(0.5) : 0.0;
  result.loop.jitterP99Us = realtime ? s.jitter.percentile(0.99) : 0.0;
  result.loop.jitterMaxUs = realtime ? s.jitter.max() : 0.0;
  result.loop.feedbackAgeP50Us = s.feedbackAge.percentile(0.5);
  result.loop.feedbackAgeMaxUs = s.feedbackAge.max();
  result.rssEndKb = residentMemoryKb();
  if (result.rssStartKb == 0) result.rssStartKb = result.rssEndKb;
  return result;
}

}  // namespace trispace
