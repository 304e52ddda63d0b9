#pragma once
// The virtual robot's ROS 1 transport (docs/ros.md): it subscribes to NS/cable_commands,
// NS/joint_commands and NS/safe_stop, and publishes NS/cable_states and NS/joint_states as
// encoders would (and NS/mocap, NS/imu when the experiment's robot has them). The tick loop is robots/virtual's runVirtualRobot.

#include <memory>
#include <string>

#include "trispace/robots/virtual/virtual_robot.hpp"

namespace trispace {

// Connects to the ROS master (ConfigError when it cannot be reached). The arm's sensors the
// experiment gives (sensors) are published too: NS/mocap, NS/imu, the encoders in NS/joint_states.
std::unique_ptr<VirtualRobotTransport> makeRosVirtualRobotTransport(const Model& model, const std::string& ns,
                                                                   const RobotSensors& sensors = {});

}  // namespace trispace
