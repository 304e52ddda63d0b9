// trispace virtual-robot EXPERIMENT [--transport ros|ros2|udp] [--ns NAME] [--listen PORT] [--peer HOST:PORT]
//   [--rate HZ] [--duration S] [--stats FILE]:
// a stand-in for the robot and its low-level control, speaking only its transport (docs/ros.md).
#include <iomanip>
#include <iostream>

#include "cli_util.hpp"
#include "commands.hpp"
#include "stop_signal.hpp"
#include "trispace/io/experiment_io.hpp"
#include "trispace/robots/virtual/virtual_robot.hpp"
#include "trispace/udp/udp_virtual_robot.hpp"
#ifdef TRISPACE_WITH_ROS
#include "trispace/ros/virtual_robot.hpp"
#endif
#ifdef TRISPACE_WITH_ROS2
#include "trispace/ros2/virtual_robot_transport.hpp"
#endif

namespace trispace::cli {

namespace {

struct VirtualRobotCliOptions {
  std::string experiment, transport = "ros", ns = "/trispace", stats;
  std::vector<std::string> overrides;
  double rate = 0.0, duration = 0.0, commandTimeout = 0.25, faultAfter = 1.0;
  double jointStatesDelay = 0.0;  // s (ros2)
  std::string fault;
  UdpTransportSettings udp;
};

// The robot's side of the chosen transport.
std::unique_ptr<VirtualRobotTransport> makeTransport(const Experiment& ex, const VirtualRobotCliOptions& opts) {
  if (opts.jointStatesDelay > 0.0) {
    if (opts.transport != "ros2")
      throw ConfigError("virtual-robot --joint-states-delay: only with --transport ros2 (" + opts.transport +
                        " publishes a tick's joints just before its cables)");
    const double tick = 1.0 / (opts.rate > 0.0 ? opts.rate : ex.robot.rate);
    if (opts.jointStatesDelay >= tick)
      throw ConfigError("virtual-robot --joint-states-delay " + std::to_string(opts.jointStatesDelay) +
                        ": must be below one tick of the robot (" + std::to_string(tick) + " s)");
  }
  if (opts.transport == "ros") {
#ifdef TRISPACE_WITH_ROS
    return makeRosVirtualRobotTransport(*ex.model, opts.ns, ex.robot.sensors);
#else
    throw ConfigError("virtual-robot --transport ros: this trispace was built without ROS (install Debian's "
                      "ros-core, libroscpp-dev, libsensor-msgs-dev, libvisualization-msgs-dev and libtf2-msgs-dev, "
                      "then rebuild)");
#endif
  }
  if (opts.transport == "ros2") {
#ifdef TRISPACE_WITH_ROS2
    return makeRos2VirtualRobotTransport(*ex.model, opts.ns, opts.jointStatesDelay);
#else
    throw ConfigError("virtual-robot --transport ros2: this trispace was built without the ROS 2 adapter (install "
                      "Debian's cyclonedds-dev and cyclonedds-tools, then rebuild)");
#endif
  }
  if (opts.transport == "udp") return std::make_unique<UdpVirtualRobotTransport>(*ex.model, opts.udp);
  throw ConfigError("virtual-robot --transport " + opts.transport + ": expected ros, ros2 or udp");
}

// Where the transport is, for the start-up line.
std::string transportLabel(const VirtualRobotCliOptions& opts) {
  if (opts.transport == "ros2") return "ROS 2 (DDS) under " + opts.ns;
  if (opts.transport == "udp")
    return "UDP on port " + std::to_string(opts.udp.listenPort) + (opts.udp.peer.empty() ? "" : " to " + opts.udp.peer);
  return opts.transport == "ros" ? "ROS under " + opts.ns : opts.transport;
}

}  // namespace

void registerVirtualRobot(CLI::App& app) {
  auto opts = std::make_shared<VirtualRobotCliOptions>();
  auto* cmd = app.add_subcommand("virtual-robot",
                                 "Stand in for the robot over a transport: follow its commands, send encoder samples");
  cmd->add_option("experiment", opts->experiment, "Experiment file (YAML): the robot, its start and its sensors")
      ->required();
  cmd->add_option("--transport", opts->transport,
                  "How the controller reaches it: ros (default), ros2 (ROS 2 topics over DDS) or udp (docs/udp.md)")
      ->check(CLI::IsMember({"ros", "ros2", "udp"}));
  cmd->add_option("--ns", opts->ns, "ROS namespace of the topics (default /trispace)");
  cmd->add_option("--listen", opts->udp.listenPort, "--transport udp: the robot's UDP port (default 47800)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--peer", opts->udp.peer,
                  "--transport udp: send to this HOST:PORT (default: wherever the runner's datagrams come from)");
  cmd->add_option("--rate", opts->rate, "Plant and sensor rate in Hz (default: the experiment's robot.rate, 1000)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--duration", opts->duration, "Stop after this many seconds (default: until SIGINT or SIGTERM)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--stats", opts->stats, "Write tick, command and latency statistics (JSON) here at exit");
  cmd->add_option("--command-timeout", opts->commandTimeout,
                  "Brake where it is after this many seconds without a command (default 0.25; 0: never)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--fault", opts->fault,
                  "Inject a fault to test the controller's watchdog: values-frozen, stamps-frozen, stamps-backwards, "
                  "nan, missing-cable, unknown-names, jump, clock-jump, no-subscriber, queued (docs/ros.md)");
  cmd->add_option("--fault-after", opts->faultAfter, "Seconds after the first command the fault begins (default 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--joint-states-delay", opts->jointStatesDelay,
                  "--transport ros2: publish each tick's joint_states this many seconds after its cable_states "
                  "(below one tick; default 0: just before them), to test the runner's pairing by stamp")
      ->check(CLI::NonNegativeNumber);
  addOverridesOption(cmd, opts->overrides);
  cmd->callback([opts] {
    const Experiment ex = loadExperiment(opts->experiment, opts->overrides);
    VirtualRobotOptions o;
    o.rate = opts->rate;
    o.duration = opts->duration;
    o.statsPath = opts->stats;
    o.commandTimeout = opts->commandTimeout;
    o.fault = opts->fault;
    o.faultAfter = opts->faultAfter;
    const StopOnSignals stopOnSignals;
    const std::unique_ptr<VirtualRobotTransport> transport = makeTransport(ex, *opts);
    std::cout << "trispace virtual-robot: " << ex.model->name << " over " << transportLabel(*opts) << " at "
              << (o.rate > 0 ? o.rate : ex.robot.rate) << " Hz" << std::endl;
    const VirtualRobotStats s = runVirtualRobot(ex, o, *transport, stopSignal());
    if (const auto* udp = dynamic_cast<const UdpVirtualRobotTransport*>(transport.get()))
      std::cout << "trispace virtual-robot: udp " << udp->countersLine() << "\n";
    std::cout << std::setprecision(4) << "trispace virtual-robot: stopped (" << s.stopReason << ") after " << s.ticks
              << " ticks, " << s.commands << " commands; feedback -> command latency p50 " << s.latencyP50Us
              << " us, p99 " << s.latencyP99Us << " us, max " << s.latencyMaxUs << " us; tick jitter p99 "
              << s.tickJitterP99Us << " us\n";
    if (s.stopReason.rfind("the plant failed", 0) == 0) throw CLI::RuntimeError(4);
  });
}

}  // namespace trispace::cli
