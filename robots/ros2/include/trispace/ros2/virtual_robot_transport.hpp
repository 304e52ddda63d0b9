#pragma once
// The virtual robot's side of the ROS 2 topics (docs/ros2.md): a VirtualRobotTransport that
// publishes rt/NS/cable_states and rt/NS/joint_states (ROS 2's sensor-data profile) and takes
// rt/NS/cable_commands, rt/NS/joint_commands and the latched rt/NS/safe_stop, with ROS 2's DDS
// type names, on ROS_DOMAIN_ID. Its clock (now()) is the system time, as a ROS 2 node's.

#include <memory>
#include <string>

#include "trispace/robots/virtual/virtual_robot.hpp"

namespace trispace {

// The model must outlive the transport. jointStatesDelay (s, below one tick): each tick's
// joint_states written this long after its cable_states rather than just before (a driver whose
// joints come from another node or bus; the test of the runner's pairing by stamp).
std::unique_ptr<VirtualRobotTransport> makeRos2VirtualRobotTransport(const Model& model, const std::string& ns,
                                                                     double jointStatesDelay = 0.0);

}  // namespace trispace
