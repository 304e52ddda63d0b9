#include "trispace/ros/virtual_robot.hpp"

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <fstream>
#include <iostream>

#include "trispace/io/json.hpp"
#include "trispace/online/realtime.hpp"
#include "trispace/online/triple_buffer.hpp"
#include "trispace/robots/sim/sim_robot.hpp"
#include "trispace/ros/ros_robot.hpp"
#include "trispace/sim/recorder.hpp"

namespace trispace {

VirtualRobotStats runVirtualRobot(const Experiment& ex, const VirtualRobotOptions& options,
                                  const std::atomic<int>& stop) {
  const Model& model = *ex.model;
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

  auto onJoints = [&](const sensor_msgs::JointState::ConstPtr& msg) {
    rosByName(jointNames, msg->name, msg->position, activePositions);
    rosByName(jointNames, msg->name, msg->effort, activeEfforts);
  };
  auto onCables = [&](const sensor_msgs::JointState::ConstPtr& msg) {
    const ros::Time arrival = ros::Time::now();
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
  ros::Subscriber cableSub =
      nh.subscribe<sensor_msgs::JointState>("cable_commands", 10, onCables, ros::VoidConstPtr(), hints);
  ros::Subscriber jointSub;
  if (model.p > 0)
    jointSub = nh.subscribe<sensor_msgs::JointState>("joint_commands", 10, onJoints, ros::VoidConstPtr(), hints);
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
  VirtualRobotStats stats;
  stats.realtimeScheduling = rt.realtimeScheduling;
  const double dt = plant.tickPeriod();
  const Seconds start = monotonicNow();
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
    if (commandBuffer.update()) {
      // The target time from the ROS clock to the plant's.
      Command& c = commandBuffer.readSlot();
      if (std::isfinite(c.targetTime)) c.targetTime = plant.time() + (c.targetTime - ros::Time::now().toSec());
      plant.command(c, plant.time());
    }
    if (k > 0 && !plant.tick()) {
      stats.stopReason = "the plant failed (commanded lengths unreachable or a non-finite state)";
      std::cerr << "trispace virtual-robot: " << stats.stopReason << "; no more feedback is published\n";
      break;
    }
    ++stats.ticks;
    plant.sample(sample);
    const ros::Time now = ros::Time::now();
    cableMsg.header.stamp = now;
    for (int i = 0; i < model.m; ++i) cableMsg.position[i] = sample.lengths[i];
    // Load cells (robot.load_cells): the measured tensions as effort.
    cableMsg.effort.resize(sample.hasTensions ? model.m : 0);
    for (int i = 0; sample.hasTensions && i < model.m; ++i) cableMsg.effort[i] = sample.tensions[i];
    if (model.p > 0) {
      jointMsg.header.stamp = now;
      for (int j = 0; j < model.p; ++j) jointMsg.position[j] = sample.active[j];
      jointPub.publish(jointMsg);  // before the cables: the controller pairs them on the cable message
    }
    cablePub.publish(cableMsg);
    ++stats.published;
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
                        {"stop_reason", stats.stopReason}};
    std::ofstream out(options.statsPath);
    out << j.dump(2) << "\n";
  }
  return stats;
}

}  // namespace trispace
