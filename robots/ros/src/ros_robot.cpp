#include "trispace/ros/ros_robot.hpp"

#include <ros/ros.h>
#include <geometry_msgs/PoseStamped.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>

#include <atomic>
#include <cmath>
#include <deque>
#include <thread>

#include "trispace/dynamics/dynamics.hpp"
#include "trispace/kinematics/kinematics.hpp"
#include "trispace/model/data.hpp"
#include "trispace/model/spatial.hpp"
#include "trispace/online/realtime.hpp"
#include "trispace/online/feedback_queue.hpp"
#include "trispace/online/joint_pairing.hpp"
#include "trispace/online/triple_buffer.hpp"

namespace trispace {

void rosByName(const std::vector<std::string>& names, const std::vector<std::string>& msgNames,
               const std::vector<double>& values, VecX& out) {
  if (msgNames.empty()) {  // no names: the model's order, if the size fits
    if (values.size() == names.size())
      for (size_t i = 0; i < values.size(); ++i) out[static_cast<Eigen::Index>(i)] = values[i];
    return;
  }
  if (values.size() != msgNames.size()) return;
  for (size_t i = 0; i < msgNames.size(); ++i)
    for (size_t k = 0; k < names.size(); ++k)
      if (msgNames[i] == names[k]) out[static_cast<Eigen::Index>(k)] = values[i];
}

void rosInitOnce(const std::string& nodeName, double timeoutS) {
  if (!ros::isInitialized()) {
    int argc = 0;
    ros::init(argc, nullptr, nodeName, ros::init_options::NoSigintHandler | ros::init_options::AnonymousName);
  }
  const Seconds start = monotonicNow();
  while (!ros::master::check()) {
    if (monotonicNow() - start > timeoutS)
      throw ConfigError("ROS: no master at " + ros::master::getURI() +
                        " (start roscore, or set ROS_MASTER_URI to the robot's master)");
    sleepUntil(monotonicNow() + 0.1);
  }
}

namespace {

std_msgs::ColorRGBA tensionColour(double f, double fMin, double fMax) {
  // Blue near slack, green in the middle, red near saturation.
  const double s = fMax > fMin ? std::clamp((f - fMin) / (fMax - fMin), 0.0, 1.0) : 0.5;
  std_msgs::ColorRGBA c;
  c.r = static_cast<float>(std::clamp(2.0 * s - 1.0, 0.0, 1.0));
  c.b = static_cast<float>(std::clamp(1.0 - 2.0 * s, 0.0, 1.0));
  c.g = static_cast<float>(1.0 - c.r - c.b);
  c.a = 1.0f;
  return c;
}

sensor_msgs::JointState jointState(const ros::Time& stamp, const std::vector<std::string>& names,
                                   const VecX& position, const VecX& velocity, const VecX& effort) {
  sensor_msgs::JointState m;
  m.header.stamp = stamp;
  m.name = names;
  m.position.assign(position.data(), position.data() + position.size());
  m.velocity.assign(velocity.data(), velocity.data() + velocity.size());
  m.effort.assign(effort.data(), effort.data() + effort.size());
  return m;
}

geometry_msgs::Point point(const Vec3& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

}  // namespace

bool rosMocapSupported(const Model& model) { return model.opSpaces.size() == 1; }

void operationalToPose(const Model& model, const VecX& x, Vec3& position, Eigen::Quaterniond& orientation) {
  const OperationalSpace& op = model.opSpaces.front();
  position.setZero();
  orientation.setIdentity();
  int row = 0;
  if (op.kind != OpSpaceKind::Orientation)
    for (int a = 0; a < 3; ++a)
      if (op.axes[a]) position[a] = x[row++];
  if (op.kind != OpSpaceKind::Position) orientation = Eigen::Quaterniond(eulerXYZToRotation(x.segment<3>(row)));
}

void poseToOperational(const Model& model, const Vec3& position, const Eigen::Quaterniond& orientation, VecX& x) {
  const OperationalSpace& op = model.opSpaces.front();
  int row = 0;
  if (op.kind != OpSpaceKind::Orientation)
    for (int a = 0; a < 3; ++a)
      if (op.axes[a]) x[row++] = position[a];
  if (op.kind != OpSpaceKind::Position)
    x.segment<3>(row) = rotationToEulerXYZ(orientation.normalized().toRotationMatrix());
}

struct RosRobot::Impl {
  Impl(const Model& m, const std::string& n, const RosRobotSettings& s)
      : model(m), ns(n), settings(s), feedback(m, 512), pairing(m),
        mocapLatest(VecX::Constant(m.r, std::numeric_limits<double>::quiet_NaN())), commands(Command(m)),
        data(m) {}
  const Model& model;
  std::string ns;
  RosRobotSettings settings;
  std::unique_ptr<ros::NodeHandle> nh;
  ros::Subscriber cableSub, jointSub, mocapSub, imuSub;
  ros::Publisher cableCmdPub, jointCmdPub, markerPub, tfPub, safeStopPub;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  std::vector<std::string> cableNames, jointNames;
  // Spinner thread -> control loop (every sample, in order, converted to the run's clock when
  // read), and control loop -> publisher thread (the newest command): wait-free both ways.
  FeedbackQueue feedback;
  unsigned long long sequence = 0;
  // The arm's sensors, on their own topics and rates (spinner thread only): the joints go with
  // the cable sample of their stamp (JointPairing: ROS 1 keeps no order between topics, and
  // through the virtual robot, which publishes the joints first, 3200 of 3270 cable samples found
  // the previous tick's joints newest); a motion-capture frame or IMU reading with the next cable
  // sample only, once. Their stamps: the message's own (the robot's clock), or the raw arrival
  // when the cable samples are unstamped.
  std::vector<std::string> dofNames;
  JointPairing pairing;
  VecX mocapLatest;
  bool mocapFresh = false;
  double mocapStamp = 0.0, mocapArrival = 0.0;
  Vec3 gyroLatest = Vec3::Zero(), accelLatest = Vec3::Zero();
  bool imuFresh = false;
  double imuStamp = 0.0, imuArrival = 0.0;

  TripleBuffer<Command> commands;
  std::atomic<bool> stopping{false};
  std::thread publisher;
  bool holdPublished = false;  // the last value of NS/safe_stop (publisher thread)

  // Kept by the monitor thread, read by send() without a lock or a system call: how many take
  // NS/cable_commands (ros::Publisher::getNumSubscribers locks), and whether the master answers.
  std::atomic<int> receivers{0};
  std::atomic<bool> masterLost{false};
  std::thread monitor;

  Data data;
  std::deque<Vec3> desiredPath, actualPath;
  Seconds lastMarkers = kNoTime;

  void onCableStates(const sensor_msgs::JointState::ConstPtr& msg) {
    const Seconds arrival = monotonicNow();  // raw: converted to the runner's clock in next()
    pairing.beforeCables(feedback);
    Feedback* slot = feedback.claim();
    if (!slot) return;  // the control loop has not read the last 512: dropped
    Feedback& sample = *slot;
    // Entries the message does not give stay NaN, so an incomplete or malformed message is
    // rejected by the watchdog, not half used.
    sample.lengths.setConstant(std::numeric_limits<double>::quiet_NaN());
    rosByName(cableNames, msg->name, msg->position, sample.lengths);
    sample.hasTensions = !msg->effort.empty();
    sample.tensions.setConstant(std::numeric_limits<double>::quiet_NaN());
    if (sample.hasTensions) rosByName(cableNames, msg->name, msg->effort, sample.tensions);
    const double stamp = msg->header.stamp.toSec();
    const bool stamped = stamp > 0.0;
    sample.arrival = arrival;
    sample.sourceStamp = stamp;
    sample.stamp = stamp > 0.0 ? stamp : arrival;  // differences of it give the sampling interval
                                                   // (no stamp: the raw arrival, converted in next())
    sample.sequence = ++sequence;
    // A frame without a stamp of its own is as old as the cable sample it comes with.
    sample.hasMocap = mocapFresh;
    if (mocapFresh) {
      sample.mocap = mocapLatest;
      sample.mocapStamp = stamped ? (mocapStamp > 0.0 ? mocapStamp : stamp) : mocapArrival;
      mocapFresh = false;
    }
    sample.hasImu = imuFresh;
    if (imuFresh) {
      sample.gyro = gyroLatest;
      sample.accel = accelLatest;
      sample.imuStamp = stamped ? (imuStamp > 0.0 ? imuStamp : stamp) : imuArrival;
      imuFresh = false;
    }
    pairing.afterCables(feedback, sample);  // committed, or held for its joints
  }

  void onJointStates(const sensor_msgs::JointState::ConstPtr& msg) {
    VecX& active = pairing.active();
    active.setConstant(std::numeric_limits<double>::quiet_NaN());
    rosByName(jointNames, msg->name, msg->position, active);
    // Every named joint's encoder (the filter fuses the dofs the experiment gives it).
    VecX& joints = pairing.joints();
    joints.setConstant(std::numeric_limits<double>::quiet_NaN());
    if (!msg->name.empty()) rosByName(dofNames, msg->name, msg->position, joints);
    pairing.onJoints(feedback, msg->header.stamp.toSec(), !msg->name.empty(), monotonicNow());
  }

  void onMocap(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    const Vec3 p(msg->pose.position.x, msg->pose.position.y, msg->pose.position.z);
    const Eigen::Quaterniond q(msg->pose.orientation.w, msg->pose.orientation.x, msg->pose.orientation.y,
                               msg->pose.orientation.z);
    poseToOperational(model, p, q, mocapLatest);
    mocapStamp = msg->header.stamp.toSec();
    mocapArrival = monotonicNow();
    mocapFresh = true;
  }

  void onImu(const sensor_msgs::Imu::ConstPtr& msg) {
    gyroLatest = Vec3(msg->angular_velocity.x, msg->angular_velocity.y, msg->angular_velocity.z);
    // REP 145: a covariance starting with -1 says the field is not measured.
    if (msg->linear_acceleration_covariance[0] < 0.0) accelLatest.setConstant(std::numeric_limits<double>::quiet_NaN());
    else accelLatest = Vec3(msg->linear_acceleration.x, msg->linear_acceleration.y, msg->linear_acceleration.z);
    imuStamp = msg->header.stamp.toSec();
    imuArrival = monotonicNow();
    imuFresh = msg->angular_velocity_covariance[0] >= 0.0;
  }

  void publish(const Command& c) {
    // The stop first, latched: a robot that (re)connects learns at once whether to hold.
    if (c.hold != holdPublished) publishSafeStop(c.hold);
    const ros::Time stamp = c.feedbackSourceStamp > 0.0 ? ros::Time(c.feedbackSourceStamp) : ros::Time::now();
    if (model.p > 0)
      jointCmdPub.publish(jointState(stamp, jointNames, c.activePositions, c.activeRates, c.activeEfforts));
    // After the joints: a robot may take the cable message as the pair's end.
    cableCmdPub.publish(jointState(stamp, cableNames, c.lengths, c.rates, c.forces));
    const Seconds now = monotonicNow();
    if (settings.markerRate > 0.0 && (lastMarkers == kNoTime || now - lastMarkers >= 1.0 / settings.markerRate) &&
        c.qEstimate.size() == model.n && c.qEstimate.allFinite()) {
      lastMarkers = now;
      publishMarkers(c);
    }
  }

  void publishMarkers(const Command& c) {
    linkPoses(model, data, c.qEstimate);
    updateCableKinematics(model, data, c.qEstimate);
    operationalPose(model, data);
    const std::string prefix = wireFramePrefix(ns), base = prefix + "base";
    const ros::Time stamp = ros::Time::now();
    visualization_msgs::MarkerArray array;
    auto marker = [&](int id, int type, double width) {
      visualization_msgs::Marker m;
      m.header.frame_id = base;
      m.header.stamp = stamp;
      m.ns = "trispace";
      m.id = id;
      m.type = type;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.orientation.w = 1.0;
      m.scale.x = m.scale.y = m.scale.z = width;
      m.color.a = 1.0f;
      return m;
    };
    auto links = marker(0, visualization_msgs::Marker::LINE_LIST, 0.01);
    links.color.r = links.color.g = links.color.b = 0.6f;
    auto joints = marker(1, visualization_msgs::Marker::SPHERE_LIST, 0.025);
    joints.color.r = 1.0f;
    joints.color.g = 0.6f;
    for (int k = 0; k < model.numLinks(); ++k) {
      const Link& link = model.links[k];
      const Vec3 origin = data.o[k];
      const Vec3 parentOrigin = link.parent == 0 ? Vec3::Zero() : data.o[link.parent - 1];
      links.points.push_back(point(parentOrigin));
      links.points.push_back(point(origin));
      links.points.push_back(point(origin));
      links.points.push_back(point(origin + data.R[k] * link.end));
      joints.points.push_back(point(origin));
    }
    auto cables = marker(2, visualization_msgs::Marker::LINE_LIST, 0.004);
    for (int i = 0; i < model.m; ++i) {
      const std_msgs::ColorRGBA colour = tensionColour(c.forces[i], model.fMin[i], model.fMax[i]);
      for (int a = data.cableFirstAttachment[i]; a + 1 < data.cableFirstAttachment[i + 1]; ++a) {
        cables.points.push_back(point(data.attachmentWorld[a]));
        cables.points.push_back(point(data.attachmentWorld[a + 1]));
        cables.colors.push_back(colour);
        cables.colors.push_back(colour);
      }
    }
    // The paths of the first operational space's position rows.
    if (!model.opSpaces.empty() && model.opSpaces[0].kind != OpSpaceKind::Orientation && c.xDesired.size() == model.r) {
      Vec3 desired = Vec3::Zero(), actual = Vec3::Zero();
      int row = 0;
      for (int a = 0; a < 3; ++a)
        if (model.opSpaces[0].axes[a]) {
          desired[a] = c.xDesired[row];
          actual[a] = data.x[row];
          ++row;
        }
      desiredPath.push_back(desired);
      actualPath.push_back(actual);
      while (static_cast<int>(desiredPath.size()) > settings.pathPoints) desiredPath.pop_front();
      while (static_cast<int>(actualPath.size()) > settings.pathPoints) actualPath.pop_front();
    }
    auto ref = marker(3, visualization_msgs::Marker::LINE_STRIP, 0.003);
    ref.color.g = 0.8f;
    ref.color.b = 1.0f;
    for (const Vec3& p : desiredPath) ref.points.push_back(point(p));
    auto act = marker(4, visualization_msgs::Marker::LINE_STRIP, 0.003);
    act.color.r = 1.0f;
    act.color.g = 0.3f;
    for (const Vec3& p : actualPath) act.points.push_back(point(p));
    array.markers = {links, joints, cables};
    if (ref.points.size() >= 2) array.markers.push_back(ref);
    if (act.points.size() >= 2) array.markers.push_back(act);
    markerPub.publish(array);

    tf2_msgs::TFMessage tf;
    for (int k = 0; k < model.numLinks(); ++k) {
      geometry_msgs::TransformStamped t;
      t.header.stamp = stamp;
      t.header.frame_id = base;
      t.child_frame_id = prefix + model.links[k].name;
      t.transform.translation.x = data.o[k].x();
      t.transform.translation.y = data.o[k].y();
      t.transform.translation.z = data.o[k].z();
      const Eigen::Quaterniond q(data.R[k]);
      t.transform.rotation.w = q.w();
      t.transform.rotation.x = q.x();
      t.transform.rotation.y = q.y();
      t.transform.rotation.z = q.z();
      tf.transforms.push_back(t);
    }
    tfPub.publish(tf);
  }

  void publishSafeStop(bool hold) {
    std_msgs::Bool m;
    m.data = hold;
    safeStopPub.publish(m);
    holdPublished = hold;
  }

  // What send() must know but cannot ask on the loop thread: the number of subscribers to the
  // commands (every 5 ms) and whether the master is there (every 20 ms; lost after two failed
  // checks in a row, so one slow answer is not a lost master).
  void monitorLoop() {
    int failures = 0;
    for (long long k = 0; !stopping.load(); ++k) {
      receivers.store(static_cast<int>(cableCmdPub.getNumSubscribers()));
      if (k % 4 == 0) {
        failures = ros::master::check() ? 0 : failures + 1;
        if (failures >= 2) masterLost.store(true);
      }
      sleepUntil(monotonicNow() + 5e-3);
    }
  }

  // Polls the commands (RosRobotSettings::publishPoll): the loop's thread is never asked to
  // wake this one. The last command (the hold, at the end) is published before it returns.
  void publishLoop() {
    for (;;) {
      const bool last = stopping.load();
      if (commands.update()) publish(commands.readSlot());
      if (last) return;
      sleepUntil(monotonicNow() + settings.publishPoll);
    }
  }
};

RosRobot::RosRobot(const Model& model, const std::string& ns, const RosRobotSettings& settings)
    : impl_(std::make_unique<Impl>(model, ns, settings)) {
  rosInitOnce("trispace_run");
  Impl& s = *impl_;
  s.cableNames = wireCableNames(model);
  s.jointNames = wireActiveJointNames(model);
  s.dofNames = wireDofNames(model);
  s.nh = std::make_unique<ros::NodeHandle>(ns);
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  s.cableSub = s.nh->subscribe<sensor_msgs::JointState>(
      "cable_states", 200, [this](const sensor_msgs::JointState::ConstPtr& m) { impl_->onCableStates(m); },
      ros::VoidConstPtr(), hints);
  // The active joints, and encoders a lab fitted on the passive ones.
  s.jointSub = s.nh->subscribe<sensor_msgs::JointState>(
      "joint_states", 200, [this](const sensor_msgs::JointState::ConstPtr& m) { impl_->onJointStates(m); },
      ros::VoidConstPtr(), hints);
  if (rosMocapSupported(model))
    s.mocapSub = s.nh->subscribe<geometry_msgs::PoseStamped>(
        "mocap", 50, [this](const geometry_msgs::PoseStamped::ConstPtr& m) { impl_->onMocap(m); }, ros::VoidConstPtr(),
        hints);
  s.imuSub = s.nh->subscribe<sensor_msgs::Imu>(
      "imu", 200, [this](const sensor_msgs::Imu::ConstPtr& m) { impl_->onImu(m); }, ros::VoidConstPtr(), hints);
  s.cableCmdPub = s.nh->advertise<sensor_msgs::JointState>("cable_commands", 10);
  if (model.p > 0) s.jointCmdPub = s.nh->advertise<sensor_msgs::JointState>("joint_commands", 10);
  // Latched: the last state (held or not) reaches a robot whenever it subscribes.
  s.safeStopPub = s.nh->advertise<std_msgs::Bool>("safe_stop", 1, true);
  s.publishSafeStop(false);
  s.markerPub = s.nh->advertise<visualization_msgs::MarkerArray>("markers", 2);
  s.tfPub = ros::NodeHandle().advertise<tf2_msgs::TFMessage>("/tf", 10);
  s.spinner = std::make_unique<ros::AsyncSpinner>(1);
  s.spinner->start();
  s.publisher = std::thread([this] { impl_->publishLoop(); });
  // Give the robot's subscription to the commands time to connect (it starts when the master
  // tells the robot we advertise): until then send() would report NoReceiver.
  const Seconds waitUntil = monotonicNow() + 2.0;
  while (s.cableCmdPub.getNumSubscribers() == 0 && monotonicNow() < waitUntil) sleepUntil(monotonicNow() + 0.01);
  s.receivers.store(static_cast<int>(s.cableCmdPub.getNumSubscribers()));
  s.monitor = std::thread([this] { impl_->monitorLoop(); });
}

RosRobot::~RosRobot() {
  Impl& s = *impl_;
  s.stopping = true;
  if (s.publisher.joinable()) s.publisher.join();  // the last command (a hold) is published first
  if (s.monitor.joinable()) s.monitor.join();
  ros::Duration(0.05).sleep();                     // let the transport send it before we leave
  s.spinner->stop();
  s.nh->shutdown();
}

bool RosRobot::next(Feedback& out) noexcept { return impl_->feedback.next(out); }

SendStatus RosRobot::send(const Command& c) noexcept {
  Impl& s = *impl_;
  // Published whatever the status: the runner stops on anything but Sent, and its hold must
  // still go out (the connections to the robot outlive the master; a robot that subscribes late
  // gets the latched safe_stop).
  s.commands.writeSlot() = c;
  s.commands.publish();
  if (!ros::ok() || s.masterLost.load(std::memory_order_relaxed)) return SendStatus::Disconnected;
  if (s.receivers.load(std::memory_order_relaxed) == 0) return SendStatus::NoReceiver;
  return SendStatus::Sent;
}

void RosRobot::setClockOrigin(Seconds monotonicOrigin) noexcept { impl_->feedback.restart(monotonicOrigin); }

}  // namespace trispace
