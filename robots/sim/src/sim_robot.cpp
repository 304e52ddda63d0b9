#include "trispace/robots/sim/sim_robot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "trispace/dynamics/dynamics.hpp"

namespace trispace {

namespace {

// Room in a delay line for every item pushed within the delay (one per tick at most), and slack.
int delayCapacity(double delay, double rate) { return static_cast<int>(std::ceil(delay * rate)) + 4; }

std::string hz(double rate) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g Hz", rate);
  return text;
}

}  // namespace

RobotPlant::RobotPlant(const Model& model, const PlantSettings& plant, const SensingSettings& sensing,
                       const RobotSettings& robot)
    : model_(model),
      plant_(plant),
      sensing_(sensing),
      robot_(robot),
      truth_(std::make_unique<Model>(robotTruthModel(robot.model ? *robot.model : model, plant, robot.mismatch))),
      data_(*truth_),
      integrator_(*truth_),
      fk_(std::make_unique<ForwardKinematicsSolver>(*truth_)),
      sensor_(*truth_, sensing),
      q_(model.qInitial),
      qdot_(VecX::Zero(model.n)),
      qPrev_(model.qInitial),
      lengthStart_(VecX::Zero(model.m)),
      lengthTarget_(VecX::Zero(model.m)),
      lengthNow_(VecX::Zero(model.m)),
      activeStart_(VecX::Zero(model.p)),
      activeTarget_(VecX::Zero(model.p)),
      activeNow_(VecX::Zero(model.p)),
      a_(VecX::Zero(model.m + model.p)),
      lengthsSample_(VecX::Zero(model.m)),
      activeSample_(VecX::Zero(model.p)),
      w_(VecX::Zero(model.m)),
      wdot_(VecX::Zero(model.m)),
      tension_(VecX::Zero(model.m)),
      armForce_(VecX::Zero(model.m)),
      winchTarget_(VecX::Zero(model.m)),
      winchTargetRate_(VecX::Zero(model.m)),
      commandDelay_(robot.commandLatency, delayCapacity(robot.commandLatency, robot.rate), Command(model)),
      feedbackDelay_(robot.feedbackLatency, delayCapacity(robot.feedbackLatency, robot.rate), Feedback(model)),
      taken_(model),
      visible_(model),
      mocapDelay_(robot.sensors.mocapLatency, delayCapacity(robot.sensors.mocapLatency, robot.rate),
                  MocapFrame{VecX::Zero(model.r), 0.0}),
      frame_{VecX::Zero(model.r), 0.0},
      mocapReady_{VecX::Zero(model.r), 0.0} {
  const RobotSensors& sensors = robot_.sensors;
  if (sensors.imuLink >= model.numLinks()) throw ConfigError("robot: the IMU's link is outside the model");
  for (int dof : sensors.jointEncoderDofs)
    if (dof < 0 || dof >= model.n) throw ConfigError("robot: a joint encoder's dof is outside the model");
  if (!(robot_.rate > 0.0) || !std::isfinite(robot_.rate)) throw ConfigError("robot: the rate must be positive");
  if (robot_.elastic()) {
    if (plant_.mode != ActuationMode::Length)
      throw ConfigError("robot: elastic cables model length-controlled winches; use plant mode length");
    if (model.p > 0)
      throw ConfigError("robot: elastic cables are modelled for robots without active joints (an MCDR)");
    const double steps = robot_.physicsRate / robot_.rate;
    if (!(steps >= 1.0) || !std::isfinite(steps) || std::abs(steps - std::round(steps)) > 1e-9 * steps)
      throw ConfigError("robot: physics_rate (" + hz(robot_.physicsRate) + ") must be a whole multiple of the robot's rate (" +
                        hz(robot_.rate) + ")");
    substeps_ = static_cast<int>(std::round(steps));
    elastic_ = std::make_unique<ElasticCableArm>(*truth_, robot_);
    if (robot_.winch.drive.enabled) drives_ = std::make_unique<WinchDrives>(robot_.winch.drive, model.m);
  }
  if (sensors.loadCellAverage > 0.0) {
    if (!elastic_)
      throw ConfigError("robot: load_cells.average integrates the cables' tension: it needs elastic cables");
    const double steps = sensors.loadCellAverage * robot_.physicsRate;
    if (!(steps >= 1.0) || std::abs(steps - std::round(steps)) > 1e-6 * steps)
      throw ConfigError("robot: load_cells.average (" + std::to_string(sensors.loadCellAverage) +
                        " s) must be a whole number of physics steps (1 / physics_rate = " +
                        std::to_string(1.0 / robot_.physicsRate) + " s)");
    loadCells_ = std::make_unique<LoadCellFilter>(model.m, static_cast<int>(std::round(steps)));
    loadStart_ = loadEnd_ = loadArm_ = VecX::Zero(model.m);
  }
}

void RobotPlant::loadCellStart() noexcept {
  if (loadCells_) elastic_->forces(data_, qdot_, w_, wdot_, loadStart_, loadArm_);
}

void RobotPlant::loadCellEnd() noexcept {
  if (!loadCells_) return;
  elastic_->forces(data_, qdot_, w_, wdot_, loadEnd_, loadArm_);
  loadStart_ = 0.5 * (loadStart_ + loadEnd_);  // the step's mean, by the trapezoid
  loadCells_->push(loadStart_);
}

RobotPlant::~RobotPlant() = default;

void RobotPlant::reset(const VecX& q0, const VecX& qdot0, std::uint64_t seed) {
  q_ = q0;
  qPrev_ = q0;
  qdot_ = qdot0;
  ticks_ = 0;
  time_ = 0.0;
  hold_ = false;
  a_.setZero();
  updateCableKinematics(*truth_, data_, q_);
  lengthNow_ = data_.l;
  lengthStart_ = lengthTarget_ = lengthNow_;
  for (int j = 0; j < model_.p; ++j) activeNow_[j] = q0[model_.activeDofs[j]];
  activeStart_ = activeTarget_ = activeNow_;
  segmentStart_ = segmentEnd_ = 0.0;
  sensor_.reset(seed);
  hardwareRng_.seed(seed ^ 0x4841'5244'5741'5245ull);  // "HARDWARE": its own stream beside the sensor's
  normal_.reset();
  armRng_.seed(seed ^ 0x4152'4D53'454E'534Full);  // "ARMSENSO"
  uniform_.reset();
  mocapDelay_.clear();
  nextMocap_ = nextImu_ = imuLast_ = 0.0;
  gyroBias_.setZero();
  hasMocapReady_ = hasGyroReady_ = false;
  commandDelay_.clear();
  feedbackDelay_.clear();
  if (elastic_) {
    // One fixed step whatever effects are on; a step too long for them would make RK4 diverge.
    const double needed = elastic_->stableRate(data_, q_);
    if (robot_.physicsRate < needed)
      throw ConfigError("robot: physics_rate " + hz(robot_.physicsRate) + " is below the " + hz(std::ceil(needed)) +
                        " that these cables, friction and drives need for a stable integration; raise physics_rate");
    w_ = lengthNow_;
    wdot_.setZero();
    if (drives_) drives_->reset(w_);
    if (loadCells_) loadCells_->reset(VecX::Zero(model_.m));  // filled while the arm settles
    // The arm settles on its cables (it sags until they carry it), then the clock starts.
    const long long settleTicks = std::llround(robot_.settleTime * robot_.rate);
    for (long long k = 0; k < settleTicks; ++k) tickElastic();
    ticks_ = 0;
    time_ = 0.0;
  }
  if (robot_.feedbackLatency > 0.0) {
    measure(taken_);
    visible_ = taken_;  // before any delayed sample arrives, the controller sees the robot at rest
  }
}

void RobotPlant::command(const Command& c, Seconds now) noexcept {
  // A low-level controller refuses a command it cannot execute; the last one stays in force.
  if (!c.lengths.allFinite() || !c.activePositions.allFinite() || !c.forces.allFinite() ||
      !c.activeEfforts.allFinite())
    return;
  if (robot_.commandLatency > 0.0) commandDelay_.push(now, c);
  else apply(c, now);
}

void RobotPlant::apply(const Command& c, Seconds now) noexcept {
  hold_ = c.hold;  // a safe stop holds until the next ordinary command (the next trial)
  if (plant_.mode == ActuationMode::Length || hold_) {
    lengthStart_ = lengthNow_;
    lengthTarget_ = c.lengths;
    activeStart_ = activeNow_;
    activeTarget_ = c.activePositions;
    segmentStart_ = now;
    // Reached when the controller predicted it (never before the next tick), else a period on;
    // a cyclic-synchronous drive always takes the period (settings.hpp, CommandInterpolation).
    const bool predicted = std::isfinite(c.targetTime) && robot_.winch.interpolation == CommandInterpolation::TargetTime;
    segmentEnd_ = predicted ? std::max(c.targetTime, now + tickPeriod()) : now + std::max(c.period, 0.0);
    if (elastic_) a_.head(model_.m) = c.forces;  // the winches' feed-forward
  } else {
    a_.head(model_.m) = c.forces;
    a_.tail(model_.p) = c.activeEfforts;
  }
}

void RobotPlant::segmentAt(Seconds t) noexcept {
  const double span = segmentEnd_ - segmentStart_;
  const double s = span > 0.0 ? std::clamp((t - segmentStart_) / span, 0.0, 1.0) : 1.0;
  lengthNow_ = lengthStart_ + s * (lengthTarget_ - lengthStart_);
  activeNow_ = activeStart_ + s * (activeTarget_ - activeStart_);
}

bool RobotPlant::tickDriven() noexcept {
  const double h = tickPeriod() / substeps_;
  const double k = robot_.cables.stiffness;
  qPrev_ = q_;
  for (int s = 0; s < substeps_; ++s) {
    // The drive's reference: the driver's interpolated command, linear over the substep.
    segmentAt(time_ + s * h);
    winchTarget_ = lengthNow_;
    segmentAt(time_ + (s + 1) * h);
    winchTargetRate_ = (lengthNow_ - winchTarget_) / h;
    if (robot_.winch.forceFeedforward && !hold_) winchTarget_ -= a_.head(model_.m) / k;
    if (loadCells_) {
      drives_->lengths(drives_->theta, drives_->omega, w_, wdot_);
      updateCableKinematics(*truth_, data_, q_);
      loadCellStart();
    }
    if (!elastic_->step(data_, q_, qdot_, *drives_, winchTarget_, winchTargetRate_, h)) {
      q_ = qPrev_;
      qdot_.setZero();
      return false;
    }
    if (loadCells_) {
      drives_->lengths(drives_->theta, drives_->omega, w_, wdot_);
      updateCableKinematics(*truth_, data_, q_);
      loadCellEnd();
    }
  }
  drives_->lengths(drives_->theta, drives_->omega, w_, wdot_);
  updateCableKinematics(*truth_, data_, q_);
  elastic_->forces(data_, qdot_, w_, wdot_, tension_, armForce_);
  return true;
}

bool RobotPlant::tickElastic() noexcept {
  if (drives_) return tickDriven();
  const double dt = tickPeriod(), h = dt / substeps_;
  const double k = robot_.cables.stiffness;
  const RobotWinch& winch = robot_.winch;
  const double follow = winch.bandwidthHz > 0.0 ? 1.0 - std::exp(-2.0 * M_PI * winch.bandwidthHz * h) : 1.0;
  qPrev_ = q_;
  if (loadCells_) updateCableKinematics(*truth_, data_, q_);  // the sensors may have moved data_ on
  for (int s = 0; s < substeps_; ++s) {
    // The driver's interpolated command at the end of the substep is its loop's target.
    segmentAt(time_ + (s + 1) * h);
    winchTarget_ = lengthNow_;
    if (winch.forceFeedforward && !hold_) winchTarget_ -= a_.head(model_.m) / k;
    // The position loop: first order with the set bandwidth (exact over h), then the rate limit.
    for (int i = 0; i < model_.m; ++i) {
      double dw = follow * (winchTarget_[i] - w_[i]);
      if (winch.rateLimit > 0.0) dw = std::clamp(dw, -winch.rateLimit * h, winch.rateLimit * h);
      wdot_[i] = dw / h;
    }
    loadCellStart();
    if (!elastic_->step(data_, q_, qdot_, w_, wdot_, h)) {
      q_ = qPrev_;
      qdot_.setZero();
      return false;
    }
    w_ += h * wdot_;
    updateCableKinematics(*truth_, data_, q_);
    // The current limit: a winch pulled harder than tension_max yields (pays cable out).
    if (winch.tensionMax > 0.0)
      for (int i = 0; i < model_.m; ++i) w_[i] = std::max(w_[i], data_.l[i] - winch.tensionMax / k);
    loadCellEnd();
  }
  elastic_->forces(data_, qdot_, w_, wdot_, tension_, armForce_);
  return true;
}

bool RobotPlant::tick() noexcept {
  const double dt = tickPeriod();
  const Seconds next = static_cast<double>(ticks_ + 1) / robot_.rate;
  if (robot_.commandLatency > 0.0)
    if (const Command* due = commandDelay_.release(time_)) apply(*due, time_);
  if (elastic_) {
    if (!tickElastic()) return false;
  } else if (plant_.mode == ActuationMode::Length || hold_) {
    segmentAt(next);
    qPrev_ = q_;
    const FkResult fk = fk_->solve(lengthNow_, activeNow_, q_);
    if (!fk.converged || !q_.allFinite()) {
      q_ = qPrev_;
      return false;
    }
    qdot_ = (q_ - qPrev_) / dt;
  } else {
    if (!integrator_.integrate(*truth_, data_, q_, qdot_, a_, dt, 1)) return false;
    updateCableKinematics(*truth_, data_, q_);
    lengthNow_ = data_.l;
  }
  ++ticks_;
  time_ = next;
  captureArm();
  if (robot_.feedbackLatency > 0.0) {
    measure(taken_);
    feedbackDelay_.push(time_, taken_);
    if (const Feedback* due = feedbackDelay_.release(time_)) visible_ = *due;
  }
  return true;
}

void RobotPlant::measure(Feedback& out) noexcept {
  sensor_.measure(q_, out.lengths, out.active);
  const RobotSensors& s = robot_.sensors;
  if (elastic_) {
    // The encoders read the winches, not the stretched cables: replace s1(q) by w, keep the noise.
    updateCableKinematics(*truth_, data_, q_);
    out.lengths += w_ - data_.l;
    if (s.stretchCompensation) out.lengths += tension_ / robot_.cables.stiffness;
  }
  if (s.encoderNoiseStd > 0.0)
    for (int i = 0; i < model_.m; ++i) out.lengths[i] += s.encoderNoiseStd * normal_(hardwareRng_);
  if (s.encoderResolution > 0.0)
    for (int i = 0; i < model_.m; ++i)
      out.lengths[i] = std::round(out.lengths[i] / s.encoderResolution) * s.encoderResolution;
  out.hasTensions = s.loadCells;
  if (s.loadCells) {
    // Two assignments, not a ?: whose two sides would meet in a temporary vector (an allocation).
    if (loadCells_) out.tensions = loadCells_->output();
    else if (elastic_) out.tensions = tension_;
    else out.tensions = a_.head(model_.m);
    for (int i = 0; i < model_.m; ++i) out.tensions[i] += s.loadCellNoiseStd * normal_(hardwareRng_);
  }
  out.hasMocap = false;
  if (s.mocap && s.mocapRate == 0.0 && s.mocapLatency == 0.0 && s.mocapDropout == 0.0) {
    // A frame with every sample, from the hardware stream (as before the tracker had a rate).
    linkPoses(*truth_, data_, q_);
    operationalPose(*truth_, data_);
    out.mocap = data_.x;
    for (Eigen::Index i = 0; i < out.mocap.size(); ++i) out.mocap[i] += s.mocapNoiseStd * normal_(hardwareRng_);
    out.hasMocap = true;
    out.mocapStamp = time_;
  }
  measureArm(out);
  out.stamp = time_;
  out.activeStamp = time_;
}

// The arm's sensors at the sample time: the joint encoders with every sample; the tracker's frame
// at its rate, lost with its dropout probability, delivered its latency later; the gyro at its rate.
void RobotPlant::measureArm(Feedback& out) noexcept {
  const RobotSensors& s = robot_.sensors;
  out.hasJoints = !s.jointEncoderDofs.empty();
  for (int dof : s.jointEncoderDofs) {
    double v = q_[dof] + s.jointEncoderNoiseStd * normal_(armRng_);
    if (s.jointEncoderResolution > 0.0) v = std::round(v / s.jointEncoderResolution) * s.jointEncoderResolution;
    out.joints[dof] = v;
  }
}

// The tracker and the IMU run on their own, at every tick: a frame taken at the tracker's rate
// (lost with its dropout probability) is delivered `latency` later, with the next sample the
// controller reads (attachArm); the IMU's newest reading likewise.
void RobotPlant::captureArm() noexcept {
  const RobotSensors& s = robot_.sensors;
  const double eps = 1e-9;
  const bool tracker = s.mocap && !(s.mocapRate == 0.0 && s.mocapLatency == 0.0 && s.mocapDropout == 0.0);
  if (tracker && (s.mocapRate == 0.0 || time_ + eps >= nextMocap_)) {
    if (s.mocapRate > 0.0)
      while (nextMocap_ <= time_ + eps) nextMocap_ += 1.0 / s.mocapRate;
    linkPoses(*truth_, data_, q_);
    operationalPose(*truth_, data_);
    frame_.x = data_.x;
    for (Eigen::Index i = 0; i < frame_.x.size(); ++i) frame_.x[i] += s.mocapNoiseStd * normal_(armRng_);
    frame_.taken = time_;
    const bool lost = s.mocapDropout > 0.0 && uniform_(armRng_) < s.mocapDropout;
    if (!lost) mocapDelay_.push(time_, frame_);
  }
  if (tracker)
    if (const MocapFrame* due = mocapDelay_.release(time_)) {
      mocapReady_ = *due;
      hasMocapReady_ = true;
    }
  if (s.imuLink >= 0 && (s.imuRate == 0.0 || time_ + eps >= nextImu_)) {
    if (s.imuRate > 0.0)
      while (nextImu_ <= time_ + eps) nextImu_ += 1.0 / s.imuRate;
    const double since = std::max(time_ - imuLast_, 0.0);
    imuLast_ = time_;
    linkPoses(*truth_, data_, q_);
    const int k = s.imuLink;
    Vec3 w = Vec3::Zero();
    for (int i : truth_->linkSupport[k]) w += data_.S.col(i).head<3>() * qdot_[i];
    for (int a = 0; a < 3; ++a) gyroBias_[a] += s.gyroBiasWalk * std::sqrt(since) * normal_(armRng_);
    gyroReady_ = data_.R[k].transpose() * w + gyroBias_;
    for (int a = 0; a < 3; ++a) gyroReady_[a] += s.gyroNoiseStd * normal_(armRng_);
    gyroReadyStamp_ = time_;
    hasGyroReady_ = true;
  }
}

void RobotPlant::attachArm(Feedback& out) noexcept {
  const RobotSensors& s = robot_.sensors;
  const bool tracker = s.mocap && !(s.mocapRate == 0.0 && s.mocapLatency == 0.0 && s.mocapDropout == 0.0);
  if (tracker) {
    out.hasMocap = hasMocapReady_;
    if (hasMocapReady_) {
      out.mocap = mocapReady_.x;
      out.mocapStamp = mocapReady_.taken;
      hasMocapReady_ = false;
    }
  }
  out.hasImu = hasGyroReady_;
  if (hasGyroReady_) {
    out.gyro = gyroReady_;
    out.accel.setConstant(std::numeric_limits<double>::quiet_NaN());  // no accelerometer yet
    out.imuStamp = gyroReadyStamp_;
    hasGyroReady_ = false;
  }
}

void RobotPlant::sample(Feedback& out) noexcept {
  if (robot_.feedbackLatency > 0.0) out = visible_;
  else measure(out);
  attachArm(out);
}

SimulatedRobot::SimulatedRobot(const Model& model, const PlantSettings& plant, const SensingSettings& sensing,
                               const RobotSettings& robot)
    : plant_(model, plant, sensing, robot), sample_(model) {}

void SimulatedRobot::reset(const VecX& q0, const VecX& qdot0, std::uint64_t seed) {
  plant_.reset(q0, qdot0, seed);
  sequence_ = 0;
  sampledAt_ = kNoTime;
  origin_ = 0.0;
  healthy_ = true;
}

bool SimulatedRobot::next(Feedback& out) noexcept {
  // A robot whose plant failed sends nothing new (as a crashed driver would): the watchdog sees it.
  if (!healthy_ || sampledAt_ == plant_.time()) return false;
  plant_.sample(sample_);
  sample_.sourceStamp = sample_.stamp;  // the plant's own clock: commands' target times are on it
  sample_.stamp -= origin_;
  sample_.activeStamp -= origin_;
  sample_.mocapStamp -= origin_;
  sample_.imuStamp -= origin_;
  sample_.arrival = plant_.time() - origin_;  // the stamp, unless the feedback is delayed
  sample_.sequence = ++sequence_;
  sampledAt_ = plant_.time();
  out = sample_;
  return true;
}

SendStatus SimulatedRobot::send(const Command& command) noexcept {
  plant_.command(command, plant_.time());
  return SendStatus::Sent;
}


void SimulatedRobot::advanceTo(Seconds now) noexcept {
  // Whole ticks only; the small slack absorbs rounding of now = k Ts.
  const double dt = plant_.tickPeriod();
  while (healthy_ && plant_.time() + dt <= now + origin_ + 1e-6 * dt) healthy_ = plant_.tick();
}

void SimulatedRobot::setClockOrigin(Seconds monotonicOrigin) noexcept {
  (void)monotonicOrigin;  // its clock is the plant's
  origin_ = plant_.time();
  sampledAt_ = kNoTime;  // a new run starts with a fresh sample of where the robot is
}

void SimulatedRobot::groundTruth(VecX& q, VecX& qdot) const noexcept {
  q = plant_.q();
  qdot = plant_.qdot();
}

}  // namespace trispace
