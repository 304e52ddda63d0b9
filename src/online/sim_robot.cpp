#include "trispace/online/sim_robot.hpp"

#include <algorithm>
#include <cmath>

#include "trispace/dynamics/dynamics.hpp"

namespace trispace {

Feedback::Feedback(const Model& model)
    : lengths(VecX::Zero(model.m)),
      tensions(VecX::Constant(model.m, std::numeric_limits<double>::quiet_NaN())),
      active(VecX::Zero(model.p)) {}

Command::Command(const Model& model)
    : lengths(VecX::Zero(model.m)),
      rates(VecX::Zero(model.m)),
      forces(VecX::Zero(model.m)),
      activePositions(VecX::Zero(model.p)),
      activeRates(VecX::Zero(model.p)),
      activeEfforts(VecX::Zero(model.p)),
      qEstimate(model.qInitial),
      xDesired(VecX::Zero(model.r)) {}

RobotPlant::RobotPlant(const Model& model, const PlantSettings& plant, const SensingSettings& sensing,
                       const RobotSettings& robot)
    : model_(model),
      plant_(plant),
      sensing_(sensing),
      robot_(robot),
      truth_(std::make_unique<Model>(perturbedModel(model, plant))),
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
      activeSample_(VecX::Zero(model.p)) {
  if (!(robot_.rate > 0.0) || !std::isfinite(robot_.rate)) throw ConfigError("robot: the rate must be positive");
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
}

void RobotPlant::command(const Command& c, Seconds now) noexcept {
  // A low-level controller refuses a command it cannot execute; the last one stays in force.
  if (!c.lengths.allFinite() || !c.activePositions.allFinite() || !c.forces.allFinite() ||
      !c.activeEfforts.allFinite())
    return;
  if (c.hold) hold_ = true;
  if (plant_.mode == ActuationMode::Length || hold_) {
    lengthStart_ = lengthNow_;
    lengthTarget_ = c.lengths;
    activeStart_ = activeNow_;
    activeTarget_ = c.activePositions;
    segmentStart_ = now;
    // Reached when the controller predicted it (never before the next tick), else a period on.
    segmentEnd_ = std::isfinite(c.targetTime) ? std::max(c.targetTime, now + tickPeriod())
                                              : now + std::max(c.period, 0.0);
  } else {
    a_.head(model_.m) = c.forces;
    a_.tail(model_.p) = c.activeEfforts;
  }
}

bool RobotPlant::tick() noexcept {
  const double dt = tickPeriod();
  const Seconds next = static_cast<double>(ticks_ + 1) / robot_.rate;
  if (plant_.mode == ActuationMode::Length || hold_) {
    const double span = segmentEnd_ - segmentStart_;
    const double s = span > 0.0 ? std::clamp((next - segmentStart_) / span, 0.0, 1.0) : 1.0;
    lengthNow_ = lengthStart_ + s * (lengthTarget_ - lengthStart_);
    activeNow_ = activeStart_ + s * (activeTarget_ - activeStart_);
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
  return true;
}

void RobotPlant::sample(Feedback& out) noexcept {
  sensor_.measure(q_, out.lengths, out.active);
  out.stamp = time_;
  out.activeStamp = time_;
  out.hasTensions = false;
}

SimulatedRobot::SimulatedRobot(const Model& model, const PlantSettings& plant, const SensingSettings& sensing,
                               const RobotSettings& robot)
    : plant_(model, plant, sensing, robot), sample_(model) {}

void SimulatedRobot::reset(const VecX& q0, const VecX& qdot0, std::uint64_t seed) {
  plant_.reset(q0, qdot0, seed);
  sequence_ = 0;
  sampledAt_ = kNoTime;
  healthy_ = true;
}

bool SimulatedRobot::next(Feedback& out) noexcept {
  // A robot whose plant failed sends nothing new (as a crashed driver would): the watchdog sees it.
  if (!healthy_ || sampledAt_ == plant_.time()) return false;
  plant_.sample(sample_);
  sample_.arrival = sample_.stamp;
  sample_.sequence = ++sequence_;
  sampledAt_ = plant_.time();
  out.stamp = sample_.stamp;
  out.sourceStamp = sample_.stamp;
  out.arrival = sample_.arrival;
  out.sequence = sample_.sequence;
  out.lengths = sample_.lengths;
  out.tensions = sample_.tensions;
  out.hasTensions = sample_.hasTensions;
  out.active = sample_.active;
  out.activeStamp = sample_.activeStamp;
  return true;
}

void SimulatedRobot::send(const Command& command) noexcept { plant_.command(command, plant_.time()); }


void SimulatedRobot::advanceTo(Seconds now) noexcept {
  // Whole ticks only; the small slack absorbs rounding of now = k Ts.
  const double dt = plant_.tickPeriod();
  while (healthy_ && plant_.time() + dt <= now + 1e-6 * dt) healthy_ = plant_.tick();
}

bool SimulatedRobot::groundTruth(VecX& q, VecX& qdot) const noexcept {
  q = plant_.q();
  qdot = plant_.qdot();
  return true;
}

}  // namespace trispace
