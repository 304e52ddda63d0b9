#include "trispace/ros/virtual_robot.hpp"

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>

#include <algorithm>
#include <fstream>
#include <iostream>

#include "trispace/io/json.hpp"
#include "trispace/online/realtime.hpp"
#include "trispace/online/triple_buffer.hpp"
#include "trispace/robots/sim/sim_robot.hpp"
#include "trispace/ros/ros_robot.hpp"
#include "trispace/sim/recorder.hpp"

namespace trispace {

namespace {

enum class Fault { None, ValuesFrozen, StampsFrozen, StampsBackwards, NaN, MissingCable, UnknownNames, Jump,
                   ClockJump, NoSubscriber, Queued };

}  // namespace

// In the order of Fault, after None.
const std::vector<std::string>& virtualRobotFaults() {
  static const std::vector<std::string> names = {"values-frozen", "stamps-frozen", "stamps-backwards", "nan",
                                                 "missing-cable", "unknown-names", "jump",          "clock-jump",
                                                 "no-subscriber", "queued"};
  return names;
}

VirtualRobotStats runVirtualRobot(const Experiment& ex, const VirtualRobotOptions& options,
                                  const std::atomic<int>& stop) {
  const Model& model = *ex.model;
  Fault fault = Fault::None;
  if (!options.fault.empty()) {
    const auto& names = virtualRobotFaults();
    const auto it = std::find(names.begin(), names.end(), options.fault);
    if (it == names.end()) throw ConfigError("virtual-robot --fault " + options.fault + ": unknown fault");
    fault = static_cast<Fault>(1 + (it - names.begin()));
  }
  RobotSettings robotSettings = ex.robot;
  if (options.rate > 0.0) robotSettings.rate = options.rate;
  RobotPlant plant(model, ex.plant, ex.sensing, robotSettings);
  plant.reset(ex.run.q0, ex.run.qdot0, ex.seed);

  // As a motor controller would run: real-time priority for the loop and, inherited, for the ROS
  // threads it starts, so a loaded machine delays neither.
  const RealtimeStatus rt = enterRealtime(true, true, 80);
  rosInitOnce("trispace_virtual_robot");
  ros::NodeHandle nh(options.ns);
  const auto cableNames = rosCableNames(model);
  const auto jointNames = rosActiveJointNames(model);
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();

  // Spinner thread -> the robot's loop, wait-free (the loop runs at real-time priority).
  TripleBuffer<Command> commandBuffer{Command(model)};
  std::atomic<long long> commandCount{0};
  VecX activePositions = VecX::Zero(model.p), activeEfforts = VecX::Zero(model.p);
  for (int j = 0; j < model.p; ++j) activePositions[j] = plant.q()[model.activeDofs[j]];
  LatencyHistogram latency, jitter;  // latency: the spinner thread's, read after it stops
  // The controller's safe stop (latched NS/safe_stop): brake, and refuse motion until it is lifted.
  std::atomic<bool> safeStop{false};
  std::atomic<double> lastCommandAt{-1.0}, firstCommandAt{-1.0};  // CLOCK_MONOTONIC s

  auto onJoints = [&](const sensor_msgs::JointState::ConstPtr& msg) {
    rosByName(jointNames, msg->name, msg->position, activePositions);
    rosByName(jointNames, msg->name, msg->effort, activeEfforts);
  };
  auto onCables = [&](const sensor_msgs::JointState::ConstPtr& msg) {
    const ros::Time arrival = ros::Time::now();
    const Seconds arrivalMono = monotonicNow();
    lastCommandAt.store(arrivalMono);
    if (firstCommandAt.load() < 0.0) firstCommandAt.store(arrivalMono);
    if (safeStop.load()) return;  // held: a command does not move a stopped robot
    Command& incoming = commandBuffer.writeSlot();
    // A command that does not give every cable a length is refused (the last one stays in force).
    incoming.lengths.setConstant(std::numeric_limits<double>::quiet_NaN());
    rosByName(cableNames, msg->name, msg->position, incoming.lengths);
    if (!incoming.lengths.allFinite()) return;
    rosByName(cableNames, msg->name, msg->velocity, incoming.rates);
    rosByName(cableNames, msg->name, msg->effort, incoming.forces);
    incoming.activePositions = activePositions;
    incoming.activeEfforts = activeEfforts;
    incoming.period = 1.0 / ex.run.frequency;
    // The lengths are the controller's prediction for one period after the feedback sample it
    // used, whose stamp the command echoes (our own clock): reach them then.
    incoming.targetTime = msg->header.stamp.isZero() ? std::numeric_limits<double>::quiet_NaN()
                                                     : (msg->header.stamp + ros::Duration(incoming.period)).toSec();
    commandBuffer.publish();
    ++commandCount;
    // The command's stamp is that of the feedback it was computed from: feedback -> command.
    if (!msg->header.stamp.isZero()) latency.add((arrival - msg->header.stamp).toSec() * 1e6);
  };
  ros::Subscriber cableSub, jointSub;
  auto subscribeCommands = [&] {
    cableSub = nh.subscribe<sensor_msgs::JointState>("cable_commands", 10, onCables, ros::VoidConstPtr(), hints);
    if (model.p > 0)
      jointSub = nh.subscribe<sensor_msgs::JointState>("joint_commands", 10, onJoints, ros::VoidConstPtr(), hints);
  };
  // "queued": only after its queue is sent, so that the queue reaches the controller before its
  // run starts (trispace run waits for a subscriber to its commands before it starts the run).
  if (fault != Fault::Queued) subscribeCommands();
  ros::Subscriber safeStopSub = nh.subscribe<std_msgs::Bool>(
      "safe_stop", 1, [&](const std_msgs::Bool::ConstPtr& msg) { safeStop.store(msg->data); });
  ros::Publisher cablePub = nh.advertise<sensor_msgs::JointState>("cable_states", 10);
  ros::Publisher jointPub;
  if (model.p > 0) jointPub = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  ros::AsyncSpinner spinner(1);
  spinner.start();

  Feedback sample(model);
  sensor_msgs::JointState cableMsg, jointMsg;
  cableMsg.name = cableNames;
  cableMsg.position.resize(model.m);
  jointMsg.name = jointNames;
  jointMsg.position.resize(model.p);
  // A brake: hold the lengths the winches are at now (and the joints where they are), no motion.
  Command brake(model);
  auto applyBrake = [&] {
    brake.hold = true;
    brake.lengths = plant.cableLengths();
    for (int j = 0; j < model.p; ++j) brake.activePositions[j] = plant.q()[model.activeDofs[j]];
    brake.rates.setZero();
    brake.forces.setZero();
    brake.activeRates.setZero();
    brake.activeEfforts.setZero();
    brake.targetTime = std::numeric_limits<double>::quiet_NaN();
    brake.period = plant.tickPeriod();
    plant.command(brake, plant.time());
  };
  bool braked = false, wasStopped = false;
  // The injected fault's state.
  bool faultOn = false;
  ros::Time faultStamp;
  std::vector<double> frozenCables, frozenJoints;
  sensor_msgs::JointState faultMsg;
  VirtualRobotStats stats;
  stats.realtimeScheduling = rt.realtimeScheduling;
  const double dt = plant.tickPeriod();
  const Seconds start = monotonicNow();
  const ros::Time rosStart = ros::Time::now();
  for (long long k = 0;; ++k) {
    const Seconds deadline = start + static_cast<double>(k) * dt;
    sleepUntil(deadline);
    const Seconds wake = monotonicNow();
    jitter.add(std::max(0.0, (wake - deadline) * 1e6));
    if (stop.load() != 0) {
      stats.stopReason = stop.load() == 15 ? "SIGTERM" : "SIGINT";
      break;
    }
    if (options.duration > 0.0 && static_cast<double>(k) * dt >= options.duration) {
      stats.stopReason = "duration reached";
      break;
    }
    const bool stopped = safeStop.load();
    if (stopped && !wasStopped) ++stats.safeStops;
    wasStopped = stopped;
    if (commandBuffer.update() && !stopped) {
      // The target time from the ROS clock to the plant's.
      Command& c = commandBuffer.readSlot();
      if (std::isfinite(c.targetTime)) c.targetTime = plant.time() + (c.targetTime - ros::Time::now().toSec());
      plant.command(c, plant.time());
      braked = false;
    }
    const Seconds lastCommand = lastCommandAt.load();
    const bool silent = options.commandTimeout > 0.0 && lastCommand >= 0.0 && wake - lastCommand > options.commandTimeout;
    if ((stopped || silent) && !braked) {
      applyBrake();
      braked = true;
      ++stats.holds;
      if (!stopped) ++stats.commandTimeouts;
    }
    if (k > 0 && !plant.tick()) {
      stats.stopReason = "the plant failed (commanded lengths unreachable or a non-finite state)";
      std::cerr << "trispace virtual-robot: " << stats.stopReason << "; no more feedback is published\n";
      break;
    }
    ++stats.ticks;
    plant.sample(sample);
    // Stamped with the time the sample stands for, the tick's, not when it is published: after a
    // freeze the loop runs its missed ticks back to back, and stamped on publishing their lengths
    // moved 1 ms of motion in microseconds of stamps, which the runner rightly rejects as
    // impossible jumps (a `make test` run on 2026-12-20 rejected 2 that way).
    const ros::Time now = rosStart + ros::Duration(static_cast<double>(k) * dt);
    cableMsg.header.stamp = now;
    for (int i = 0; i < model.m; ++i) cableMsg.position[i] = sample.lengths[i];
    // Load cells (robot.load_cells): the measured tensions as effort.
    cableMsg.effort.resize(sample.hasTensions ? model.m : 0);
    for (int i = 0; sample.hasTensions && i < model.m; ++i) cableMsg.effort[i] = sample.tensions[i];
    if (model.p > 0) {
      jointMsg.header.stamp = now;
      for (int j = 0; j < model.p; ++j) jointMsg.position[j] = sample.active[j];
    }
    // The fault, from faultAfter s after the first command on ("queued": when the run connects).
    const Seconds first = firstCommandAt.load();
    if (fault != Fault::None && !faultOn &&
        (fault == Fault::Queued ? cablePub.getNumSubscribers() > 0
                                : first >= 0.0 && wake - first >= options.faultAfter)) {
      faultOn = true;
      faultStamp = now;
      stats.faultBeganS = first >= 0.0 ? wake - first : 0.0;
      frozenCables = cableMsg.position;
      frozenJoints = jointMsg.position;
      if (fault == Fault::NoSubscriber) {
        cableSub.shutdown();
        jointSub.shutdown();
      }
      if (fault == Fault::Queued) {
        // Samples from a second before, sent as the run connects, then silence: a driver's queue.
        for (int i = 0; i < 100; ++i) {
          cableMsg.header.stamp = now - ros::Duration(1.0 - 1e-3 * i);
          cablePub.publish(cableMsg);
        }
        sleepUntil(monotonicNow() + 0.3);
        subscribeCommands();
      }
    }
    const sensor_msgs::JointState* out = &cableMsg;
    if (faultOn) {
      const double since = (now - faultStamp).toSec();
      switch (fault) {
        case Fault::ValuesFrozen:
          cableMsg.position = frozenCables;
          jointMsg.position = frozenJoints;
          break;
        case Fault::StampsFrozen: cableMsg.header.stamp = jointMsg.header.stamp = faultStamp; break;
        case Fault::StampsBackwards:
          cableMsg.header.stamp = jointMsg.header.stamp = faultStamp - ros::Duration(since);
          break;
        case Fault::NaN:
          for (double& l : cableMsg.position) l = std::numeric_limits<double>::quiet_NaN();
          break;
        case Fault::MissingCable:
        case Fault::UnknownNames:
          faultMsg = cableMsg;
          if (fault == Fault::MissingCable) {
            faultMsg.name.pop_back();
            faultMsg.position.pop_back();
            if (!faultMsg.effort.empty()) faultMsg.effort.pop_back();
          } else {
            for (size_t i = 0; i < faultMsg.name.size(); ++i) faultMsg.name[i] = "wire" + std::to_string(i + 1);
          }
          out = &faultMsg;
          break;
        case Fault::Jump: cableMsg.position[0] += 0.05 + 50.0 * since; break;  // 5 cm per 1 ms sample
        case Fault::ClockJump:
          cableMsg.header.stamp = jointMsg.header.stamp = now + ros::Duration(2.0);
          break;
        case Fault::NoSubscriber:
        case Fault::None: break;
        case Fault::Queued: out = nullptr; break;
      }
    }
    if (model.p > 0 && out) jointPub.publish(jointMsg);  // before the cables: the controller pairs them
    if (out) {
      cablePub.publish(*out);
      ++stats.published;
    }
    if (monotonicNow() > deadline + dt) ++stats.deadlineMisses;
  }
  leaveRealtime(rt);
  spinner.stop();
  stats.commands = commandCount.load();
  stats.latencyP50Us = latency.percentile(0.5);
  stats.latencyP99Us = latency.percentile(0.99);
  stats.latencyMaxUs = latency.max();
  stats.tickJitterP50Us = jitter.percentile(0.5);
  stats.tickJitterP99Us = jitter.percentile(0.99);
  stats.tickJitterMaxUs = jitter.max();
  if (!options.statsPath.empty()) {
    nlohmann::json j = {{"ticks", stats.ticks},
                        {"published", stats.published},
                        {"commands", stats.commands},
                        {"rate_hz", robotSettings.rate},
                        {"latency_feedback_to_command_us",
                         {{"p50", toJson(stats.latencyP50Us)}, {"p99", toJson(stats.latencyP99Us)},
                          {"max", toJson(stats.latencyMaxUs)}}},
                        {"tick_jitter_us",
                         {{"p50", toJson(stats.tickJitterP50Us)}, {"p99", toJson(stats.tickJitterP99Us)},
                          {"max", toJson(stats.tickJitterMaxUs)}}},
                        {"deadline_misses", stats.deadlineMisses},
                        {"realtime_scheduling", stats.realtimeScheduling},
                        {"holds", stats.holds},
                        {"safe_stops", stats.safeStops},
                        {"command_timeouts", stats.commandTimeouts},
                        {"fault", options.fault},
                        {"fault_began_s", stats.faultBeganS},
                        {"stop_reason", stats.stopReason}};
    std::ofstream out(options.statsPath);
    out << j.dump(2) << "\n";
  }
  return stats;
}

}  // namespace trispace
