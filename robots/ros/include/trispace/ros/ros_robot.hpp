#pragma once
// The Robot seam over ROS 1 topics (docs/ros.md). Under the namespace NS:
//   NS/cable_states   sensor_msgs/JointState  in:  name = cable names, position = lengths (m),
//                                                   effort = tensions (N) when load cells exist
//   NS/joint_states   sensor_msgs/JointState  in:  the active joints of an HCDR (rad or m), and
//                                                   any encoders on the arm's other joints
//   NS/mocap          geometry_msgs/PoseStamped in: motion capture of the operational pose
//                                                   (a model with one operational space)
//   NS/imu            sensor_msgs/Imu         in:  the gyro of an IMU on a link (its frame)
//   NS/cable_commands sensor_msgs/JointState  out: position = lengths, velocity = rates, effort = a*
//   NS/joint_commands sensor_msgs/JointState  out: the active joints (position, velocity, effort)
//   NS/safe_stop      std_msgs/Bool (latched) out: true from the safe stop's hold on, false otherwise
//   NS/markers        visualization_msgs/MarkerArray out: links, cables coloured by tension, paths
//   /tf               tf2_msgs/TFMessage      out: the links' frames under NS/base
// Callbacks run on a spinner thread and publishing on a thread of its own; next() and send() in
// the control loop only copy through a wait-free ring (every sample, online/spsc_ring.hpp) and
// triple buffer (the newest command), which the publisher thread polls: no allocation, no lock a
// lower-priority thread could hold, no system call (tests/ros/test_ros_loop_thread.py). A monitor thread keeps in atomics what send() reports: whether
// anyone subscribes to the commands (NoReceiver) and whether the master still answers.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "trispace/online/robot.hpp"

namespace trispace {

// Names on the topics: wireCableNames, wireActiveJointNames and wireDofNames (online/robot.hpp).

// Copies a JointState field into `out` (sized to `names`) by name; a message without names must
// list every entry in the model's order. Entries the message does not give are left as they were.
void rosByName(const std::vector<std::string>& names, const std::vector<std::string>& msgNames,
               const std::vector<double>& values, VecX& out);

// The operational pose x to a pose (position, orientation) and back, for NS/mocap: only for a
// model with one operational space (rosMocapSupported); position rows go to their axes (the
// others 0), the XYZ Euler angles to a quaternion.
bool rosMocapSupported(const Model& model);
void operationalToPose(const Model& model, const VecX& x, Vec3& position, Eigen::Quaterniond& orientation);
void poseToOperational(const Model& model, const Vec3& position, const Eigen::Quaterniond& orientation, VecX& x);

// ros::init once per process (no SIGINT handler of ROS's own: trispace stops cleanly itself);
// throws ConfigError when the master named by ROS_MASTER_URI cannot be reached in timeoutS.
void rosInitOnce(const std::string& nodeName, double timeoutS = 5.0);

struct RosRobotSettings {
  double markerRate = 20.0;  // Hz of NS/markers and /tf (0: none)
  int pathPoints = 2000;     // points kept of the reference and actual paths
  // s: how often the publisher thread looks for a new command. send() only writes a triple
  // buffer, so the control loop's thread makes no system call (a semaphore post is a futex
  // wake); the price is up to this much latency (0.1 ms on average at the default).
  double publishPoll = 2e-4;
};

class RosRobot : public Robot {
 public:
  RosRobot(const Model& model, const std::string& ns, const RosRobotSettings& settings = {});
  ~RosRobot() override;
  bool next(Feedback& out) noexcept override;
  SendStatus send(const Command& command) noexcept override;
  void setClockOrigin(Seconds monotonicOrigin) noexcept override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace trispace
