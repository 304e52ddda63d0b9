#include "trispace/ros/virtual_robot.hpp"

#include <ros/ros.h>
#include <geometry_msgs/PoseStamped.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "trispace/ros/ros_robot.hpp"

namespace trispace {

namespace {

class RosVirtualRobotTransport final : public VirtualRobotTransport {
 public:
  RosVirtualRobotTransport(const Model& model, const std::string& ns, const RobotSensors& sensors)
      : model_(model),
        ns_(ns),
        robotSensors_(sensors),
        cableNames_(wireCableNames(model)),
        jointNames_(wireActiveJointNames(model)),
        dofNames_(wireDofNames(model)) {
    cableMsg_.name = cableNames_;
    cableMsg_.position.resize(model.m);
    jointMsg_.name = jointNames_;
    jointMsg_.position.resize(model.p);
    jointMsg_.name.reserve(model.n);
    jointMsg_.position.reserve(model.n);
    isActive_.assign(static_cast<size_t>(model.n), 0);
    for (int dof : model.activeDofs) isActive_[static_cast<size_t>(dof)] = 1;
    mocapMsg_.header.frame_id = wireFramePrefix(ns) + "base";
    imuMsg_.orientation_covariance[0] = -1.0;  // REP 145: no orientation
    imuMsg_.linear_acceleration_covariance[0] = -1.0;  // no accelerometer yet
    activePositions_ = VecX::Zero(model.p);
    activeEfforts_ = VecX::Zero(model.p);
  }

  double now() noexcept override { return ros::Time::now().toSec(); }  // after listen()

  // ROS starts its threads here, where the tick loop has entered its real-time class: they
  // inherit it, so a loaded machine delays neither.
  void listen(VirtualRobotInbox& inbox, bool commands) override {
    rosInitOnce("trispace_virtual_robot");
    nh_ = std::make_unique<ros::NodeHandle>(ns_);
    spinner_ = std::make_unique<ros::AsyncSpinner>(1);
    inbox_ = &inbox;
    safeStopSub_ = nh_->subscribe<std_msgs::Bool>(
        "safe_stop", 1, [this](const std_msgs::Bool::ConstPtr& msg) { inbox_->safeStop(msg->data); });
    cablePub_ = nh_->advertise<sensor_msgs::JointState>("cable_states", 10);
    // The arm's sensors, when the experiment gives them (robot.joint_encoders, mocap, imu).
    const RobotSensors& sensors = robotSensors_;
    if (model_.p > 0 || !sensors.jointEncoderDofs.empty())
      jointPub_ = nh_->advertise<sensor_msgs::JointState>("joint_states", 10);
    if (sensors.mocap && rosMocapSupported(model_)) mocapPub_ = nh_->advertise<geometry_msgs::PoseStamped>("mocap", 10);
    if (sensors.imuLink >= 0) imuPub_ = nh_->advertise<sensor_msgs::Imu>("imu", 10);
    if (commands) acceptCommands(true);
    spinner_->start();
  }

  void acceptCommands(bool on) override {
    if (!on) {
      cableSub_.shutdown();
      jointSub_.shutdown();
      return;
    }
    const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    cableSub_ = nh_->subscribe<sensor_msgs::JointState>(
        "cable_commands", 10, [this](const sensor_msgs::JointState::ConstPtr& msg) { onCables(*msg); },
        ros::VoidConstPtr(), hints);
    if (model_.p > 0)
      jointSub_ = nh_->subscribe<sensor_msgs::JointState>(
          "joint_commands", 10, [this](const sensor_msgs::JointState::ConstPtr& msg) { onJoints(*msg); },
          ros::VoidConstPtr(), hints);
  }

  bool peerConnected() noexcept override { return cablePub_.getNumSubscribers() > 0; }

  void publish(const Feedback& sample, WireFault fault) noexcept override {
    const ros::Time stamp(sample.sourceStamp);
    cableMsg_.header.stamp = stamp;
    for (int i = 0; i < model_.m; ++i) cableMsg_.position[i] = sample.lengths[i];
    // Load cells (robot.load_cells): the measured tensions as effort.
    cableMsg_.effort.resize(sample.hasTensions ? model_.m : 0);
    for (int i = 0; sample.hasTensions && i < model_.m; ++i) cableMsg_.effort[i] = sample.tensions[i];
    const sensor_msgs::JointState* out = &cableMsg_;
    if (fault != WireFault::None) {
      faultMsg_ = cableMsg_;
      if (fault == WireFault::MissingCable) {
        faultMsg_.name.pop_back();
        faultMsg_.position.pop_back();
        if (!faultMsg_.effort.empty()) faultMsg_.effort.pop_back();
      } else {
        for (size_t i = 0; i < faultMsg_.name.size(); ++i) faultMsg_.name[i] = "wire" + std::to_string(i + 1);
      }
      out = &faultMsg_;
    }
    if (model_.p > 0 || sample.hasJoints) {  // before the cables: the controller pairs them
      jointMsg_.header.stamp = stamp;
      jointMsg_.name.resize(static_cast<size_t>(model_.p));
      jointMsg_.position.resize(static_cast<size_t>(model_.p));
      for (int j = 0; j < model_.p; ++j) jointMsg_.position[j] = sample.active[j];
      // The encoders on the other joints (capacity reserved: no allocation).
      for (int dof = 0; sample.hasJoints && dof < model_.n; ++dof)
        if (!isActive_[static_cast<size_t>(dof)] && std::isfinite(sample.joints[dof])) {
          jointMsg_.name.push_back(dofNames_[static_cast<size_t>(dof)]);
          jointMsg_.position.push_back(sample.joints[dof]);
        }
      jointPub_.publish(jointMsg_);
    }
    // A frame or reading stamped when it was taken, on the samples' clock.
    if (sample.hasMocap && mocapPub_) {
      mocapMsg_.header.stamp = ros::Time(std::max(sample.sourceStamp - (sample.stamp - sample.mocapStamp), 1e-9));
      Vec3 p;
      Eigen::Quaterniond q;
      operationalToPose(model_, sample.mocap, p, q);
      mocapMsg_.pose.position.x = p.x();
      mocapMsg_.pose.position.y = p.y();
      mocapMsg_.pose.position.z = p.z();
      mocapMsg_.pose.orientation.w = q.w();
      mocapMsg_.pose.orientation.x = q.x();
      mocapMsg_.pose.orientation.y = q.y();
      mocapMsg_.pose.orientation.z = q.z();
      mocapPub_.publish(mocapMsg_);
    }
    if (sample.hasImu && imuPub_) {
      imuMsg_.header.stamp = ros::Time(std::max(sample.sourceStamp - (sample.stamp - sample.imuStamp), 1e-9));
      imuMsg_.angular_velocity.x = sample.gyro.x();
      imuMsg_.angular_velocity.y = sample.gyro.y();
      imuMsg_.angular_velocity.z = sample.gyro.z();
      imuPub_.publish(imuMsg_);
    }
    cablePub_.publish(*out);
  }

  void close() override {
    if (spinner_) spinner_->stop();
  }

 private:
  void onJoints(const sensor_msgs::JointState& msg) {
    rosByName(jointNames_, msg.name, msg.position, activePositions_);
    rosByName(jointNames_, msg.name, msg.effort, activeEfforts_);
    haveJoints_ = true;
  }

  void onCables(const sensor_msgs::JointState& msg) {
    const double arrival = ros::Time::now().toSec();
    Command& incoming = inbox_->commandSlot();
    incoming.lengths.setConstant(std::numeric_limits<double>::quiet_NaN());
    rosByName(cableNames_, msg.name, msg.position, incoming.lengths);
    rosByName(cableNames_, msg.name, msg.velocity, incoming.rates);
    rosByName(cableNames_, msg.name, msg.effort, incoming.forces);
    if (haveJoints_) {
      incoming.activePositions = activePositions_;
      incoming.activeEfforts = activeEfforts_;
    }
    // The command's stamp echoes the feedback sample it was computed from (our own clock); its
    // lengths are the controller's prediction for one period after it: reach them then.
    const bool stamped = !msg.header.stamp.isZero();
    incoming.feedbackSourceStamp = stamped ? msg.header.stamp.toSec() : 0.0;
    incoming.targetTime = stamped ? msg.header.stamp.toSec() + incoming.period
                                  : std::numeric_limits<double>::quiet_NaN();
    inbox_->offerCommand(arrival);
  }

  const Model& model_;
  const std::string ns_;
  const RobotSensors robotSensors_;
  const std::vector<std::string> cableNames_, jointNames_, dofNames_;
  std::vector<char> isActive_;  // per dof
  geometry_msgs::PoseStamped mocapMsg_;
  sensor_msgs::Imu imuMsg_;
  std::unique_ptr<ros::NodeHandle> nh_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  ros::Subscriber cableSub_, jointSub_, safeStopSub_;
  ros::Publisher cablePub_, jointPub_, mocapPub_, imuPub_;
  VirtualRobotInbox* inbox_ = nullptr;
  sensor_msgs::JointState cableMsg_, jointMsg_, faultMsg_;
  VecX activePositions_, activeEfforts_;  // the latest joint command (spinner thread only)
  bool haveJoints_ = false;
};

}  // namespace

std::unique_ptr<VirtualRobotTransport> makeRosVirtualRobotTransport(const Model& model, const std::string& ns,
                                                                   const RobotSensors& sensors) {
  return std::make_unique<RosVirtualRobotTransport>(model, ns, sensors);
}

}  // namespace trispace
