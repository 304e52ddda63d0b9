#pragma once
// The virtual robot (docs/ros.md): a process that stands in for the hardware and its low-level
// control, as CASPR-ROS did in the paper. It subscribes to NS/cable_commands and
// NS/joint_commands, runs the experiment's robot plant (online/sim_robot.hpp) at its own rate
// with absolute deadlines, and publishes NS/cable_states and NS/joint_states as encoders would.
// It knows nothing of the controller: it speaks only ROS.

#include <atomic>
#include <string>

#include "trispace/experiment/experiment.hpp"

namespace trispace {

struct VirtualRobotOptions {
  std::string ns = "/trispace";
  double rate = 0.0;      // Hz; 0: the experiment's robot.rate (default 1 kHz)
  double duration = 0.0;  // s; 0: until stopped
  std::string statsPath;  // JSON of ticks, commands, latency and tick jitter, written at exit
};

struct VirtualRobotStats {
  long long ticks = 0, published = 0, commands = 0;
  double latencyP50Us = 0, latencyP99Us = 0, latencyMaxUs = 0;  // feedback stamp -> command arrival
  double tickJitterP50Us = 0, tickJitterP99Us = 0, tickJitterMaxUs = 0;
  int deadlineMisses = 0;
  bool realtimeScheduling = false;
  std::string stopReason;
};

// Runs until `stop` is non-zero (a signal number), the duration passes, or the plant fails.
VirtualRobotStats runVirtualRobot(const Experiment& experiment, const VirtualRobotOptions& options,
                                  const std::atomic<int>& stop);

}  // namespace trispace
