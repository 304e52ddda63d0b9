#pragma once
// The virtual robot (docs/ros.md): a process that stands in for the hardware and its low-level
// control, as CASPR-ROS did in the paper. It subscribes to NS/cable_commands and
// NS/joint_commands, runs the experiment's robot plant (online/sim_robot.hpp) at its own rate
// with absolute deadlines, and publishes NS/cable_states and NS/joint_states as encoders would.
// It knows nothing of the controller: it speaks only ROS.

#include <atomic>
#include <string>
#include <vector>

#include "trispace/experiment/experiment.hpp"

namespace trispace {

struct VirtualRobotOptions {
  std::string ns = "/trispace";
  double rate = 0.0;      // Hz; 0: the experiment's robot.rate (default 1 kHz)
  double duration = 0.0;  // s; 0: until stopped
  std::string statsPath;  // JSON of ticks, commands, latency and tick jitter, written at exit
  // The robot's own watchdog: with no command for this long (s) once commands have come, it
  // brakes where it is until the next one (0: never). Above this VM's 155 ms CPU freezes.
  double commandTimeout = 0.25;
  // A fault to inject, to test a controller's watchdog (docs/ros.md, "Faults"): one of
  // virtualRobotFaults(), starting faultAfter s after the first command ("queued": before the run).
  std::string fault;
  double faultAfter = 1.0;
};

// The faults runVirtualRobot can inject.
const std::vector<std::string>& virtualRobotFaults();

struct VirtualRobotStats {
  long long ticks = 0, published = 0, commands = 0;
  double latencyP50Us = 0, latencyP99Us = 0, latencyMaxUs = 0;  // feedback stamp -> command arrival
  double tickJitterP50Us = 0, tickJitterP99Us = 0, tickJitterMaxUs = 0;
  int deadlineMisses = 0;
  long long holds = 0;            // times it braked: on safe_stop, or on the controller's silence
  long long commandTimeouts = 0;  // of which on silence (commandTimeout)
  long long safeStops = 0;        // times NS/safe_stop turned true
  double faultBeganS = -1.0;      // s after the first command the fault began (-1: none)
  bool realtimeScheduling = false;
  std::string stopReason;
};

// Runs until `stop` is non-zero (a signal number), the duration passes, or the plant fails.
VirtualRobotStats runVirtualRobot(const Experiment& experiment, const VirtualRobotOptions& options,
                                  const std::atomic<int>& stop);

}  // namespace trispace
