#include "trispace/ros2/ros2_robot.hpp"

#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "dds_common.hpp"
#include "trispace/kinematics/kinematics.hpp"
#include "trispace/model/data.hpp"
#include "trispace/online/realtime.hpp"
#include "trispace/online/feedback_queue.hpp"
#include "trispace/online/joint_pairing.hpp"
#include "trispace/online/triple_buffer.hpp"

namespace trispace {

using namespace ros2;

struct Ros2Robot::Impl {
  Impl(const Model& m, const std::string& ns, const Ros2RobotSettings& s)
      : model(m), settings(s), feedback(m, 512), pairing(m), commands(Command(m)),
        cableNames(wireCableNames(m)), jointNames(wireActiveJointNames(m)), dofNames(wireDofNames(m)),
        cableView(cableNames),
        jointView(jointNames), data(m), framePrefix(wireFramePrefix(ns)) {}
  const Model& model;
  Ros2RobotSettings settings;
  Participant participant;
  dds_entity_t cableReader = 0, jointReader = 0, cableCmdWriter = 0, jointCmdWriter = 0, safeStopWriter = 0;
  dds_entity_t tfWriter = 0;
  dds_entity_t waitset = 0, wake = 0;

  // Reader thread -> control loop (every sample, in order); control loop -> publisher thread (the
  // newest command): wait-free both ways, as in RosRobot.
  FeedbackQueue feedback;
  unsigned long long sequence = 0;
  // The joints go with the cable sample of their stamp, by the ROS 1 adapter's rule: DDS keeps no
  // order between topics either (a driver's joint_states may come after its tick's cable_states).
  JointPairing pairing;
  TripleBuffer<Command> commands;

  std::vector<std::string> cableNames, jointNames, dofNames;
  JointStateView cableView, jointView;
  bool holdPublished = false;
  std::atomic<bool> stopping{false};
  std::atomic<int> receivers{0};
  std::atomic<bool> writeFailed{false};
  std::thread readerThread, publisher, monitor;

  void onCableStates(const JointStateMsg& msg, Seconds arrival) {
    pairing.beforeCables(feedback);
    Feedback* slot = feedback.claim();
    if (!slot) return;  // the control loop has not read the last 512: dropped
    Feedback& sample = *slot;
    // Entries the message does not give stay NaN: the watchdog rejects the sample, never half uses it.
    sample.lengths.setConstant(std::numeric_limits<double>::quiet_NaN());
    byName(cableNames, msg.name, msg.position, sample.lengths.data());
    sample.hasTensions = msg.effort._length > 0;
    sample.tensions.setConstant(std::numeric_limits<double>::quiet_NaN());
    if (sample.hasTensions) byName(cableNames, msg.name, msg.effort, sample.tensions.data());
    const double stamp = stampSeconds(msg.header.stamp);
    sample.arrival = arrival;
    sample.sourceStamp = stamp;
    sample.stamp = stamp > 0.0 ? stamp : arrival;  // no stamp: the raw arrival, converted in next()
    sample.sequence = ++sequence;
    pairing.afterCables(feedback, sample);  // committed, or held for its joints
  }

  void onJointStates(const JointStateMsg& msg, Seconds arrival) {
    VecX& active = pairing.active();
    active.setConstant(std::numeric_limits<double>::quiet_NaN());
    byName(jointNames, msg.name, msg.position, active.data());
    // Every named joint's encoder, as through ROS 1 (the filter fuses the dofs the experiment gives it).
    VecX& joints = pairing.joints();
    joints.setConstant(std::numeric_limits<double>::quiet_NaN());
    const bool named = msg.name._length > 0;
    if (named) byName(dofNames, msg.name, msg.position, joints.data());
    pairing.onJoints(feedback, stampSeconds(msg.header.stamp), named, arrival);
  }

  // One thread for both readers, joint states first: the joints that came with or before a cable
  // sample are there when it is taken (a tick's joints that come after it complete it when they do).
  void readLoop() {
    while (!stopping.load()) {
      dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(100));
      // arrival: raw monotonic, converted to the runner's clock in next()
      if (jointReader) takeEach<JointStateMsg>(jointReader, [this](const JointStateMsg& m, Seconds a) { onJointStates(m, a); }, monotonicNow);
      takeEach<JointStateMsg>(cableReader, [this](const JointStateMsg& m, Seconds a) { onCableStates(m, a); }, monotonicNow);
    }
  }

  // rt/tf, on the publisher thread: the message and its frame names, built once.
  Data data;
  const std::string framePrefix;
  std::string baseFrame;
  std::vector<std::string> childFrames;
  std::vector<TransformMsg> transforms;
  Seconds lastTf = kNoTime;

  void prepareTf() {
    baseFrame = framePrefix + "base";
    for (const Link& link : model.links) childFrames.push_back(framePrefix + link.name);
    transforms.resize(childFrames.size());
    for (size_t k = 0; k < transforms.size(); ++k) {
      transforms[k] = TransformMsg{};
      transforms[k].header.frame_id = baseFrame.data();
      transforms[k].child_frame_id = childFrames[k].data();
    }
  }

  // The links' frames at the estimate the command was computed at, as the ROS 1 adapter's /tf.
  void publishTf(const Command& c) {
    linkPoses(model, data, c.qEstimate);
    const auto stamp = stampFromSeconds(wallClockNow());
    for (size_t k = 0; k < transforms.size(); ++k) {
      TransformMsg& t = transforms[k];
      t.header.stamp = stamp;
      const Vec3& o = data.o[static_cast<int>(k)];
      t.transform.translation = {o.x(), o.y(), o.z()};
      const Eigen::Quaterniond q(data.R[static_cast<int>(k)]);
      t.transform.rotation = {q.x(), q.y(), q.z(), q.w()};
    }
    const auto n = static_cast<uint32_t>(transforms.size());
    TfMsg msg{};
    msg.transforms = {n, n, transforms.data(), false};
    if (dds_write(tfWriter, &msg) < 0) writeFailed.store(true);
  }

  void publishSafeStop(bool hold) {
    BoolMsg m{hold};
    if (dds_write(safeStopWriter, &m) < 0) writeFailed.store(true);
    holdPublished = hold;
  }

  void publish(const Command& c) {
    if (c.hold != holdPublished) publishSafeStop(c.hold);  // the stop first, latched
    const double stamp = c.feedbackSourceStamp > 0.0 ? c.feedbackSourceStamp : wallClockNow();
    const auto p = static_cast<size_t>(model.p), m = static_cast<size_t>(model.m);
    if (model.p > 0 &&
        dds_write(jointCmdWriter, &jointView.fill(stamp, c.activePositions.data(), c.activeRates.data(),
                                                  c.activeEfforts.data(), p)) < 0)
      writeFailed.store(true);
    // After the joints: a robot may take the cable message as the pair's end.
    if (dds_write(cableCmdWriter, &cableView.fill(stamp, c.lengths.data(), c.rates.data(), c.forces.data(), m)) < 0)
      writeFailed.store(true);
    const Seconds now = monotonicNow();
    if (tfWriter && (lastTf == kNoTime || now - lastTf >= 1.0 / settings.tfRate) && c.qEstimate.size() == model.n &&
        c.qEstimate.allFinite()) {
      lastTf = now;
      publishTf(c);
    }
  }

  void publishLoop() {
    for (;;) {
      const bool last = stopping.load();
      if (commands.update()) publish(commands.readSlot());
      if (last) return;
      sleepUntil(monotonicNow() + settings.publishPoll);
    }
  }

  int matchedReaders() const {
    dds_publication_matched_status_t st{};
    return dds_get_publication_matched_status(cableCmdWriter, &st) == DDS_RETCODE_OK ? static_cast<int>(st.current_count)
                                                                                      : 0;
  }

  // What send() must know but cannot ask on the loop thread: whether a reader of the commands is
  // matched (every 5 ms). A reader that leaves is unmatched at once when its participant says so
  // (deleted reader, closed process); a process that dies silently only after its lease (10 s).
  void monitorLoop() {
    while (!stopping.load()) {
      receivers.store(matchedReaders());
      sleepUntil(monotonicNow() + 5e-3);
    }
  }
};

Ros2Robot::Ros2Robot(const Model& model, const std::string& ns, const Ros2RobotSettings& settings) {
  const std::string cableStates = ros2TopicName(ns, "cable_states");  // checks the namespace first
  impl_ = std::make_unique<Impl>(model, ns, settings);
  Impl& s = *impl_;
  Participant& dp = s.participant;
  s.cableReader = dp.reader(dp.jointStateTopic(cableStates), Qos::SensorData, 64);
  if (model.p > 0) s.jointReader = dp.reader(dp.jointStateTopic(ros2TopicName(ns, "joint_states")), Qos::SensorData, 64);
  s.cableCmdWriter = dp.writer(dp.jointStateTopic(ros2TopicName(ns, "cable_commands")), Qos::ReliableCommands);
  if (model.p > 0)
    s.jointCmdWriter = dp.writer(dp.jointStateTopic(ros2TopicName(ns, "joint_commands")), Qos::ReliableCommands);
  s.safeStopWriter = dp.writer(dp.boolTopic(ros2TopicName(ns, "safe_stop")), Qos::Latched);
  if (settings.tfRate > 0.0) {
    s.prepareTf();
    s.tfWriter = dp.writer(dp.tfTopic("rt/tf"), Qos::Tf);  // ROS 2's /tf: not under the namespace
  }
  s.publishSafeStop(false);
  dds_set_status_mask(s.cableReader, DDS_DATA_AVAILABLE_STATUS);
  s.waitset = dds_create_waitset(dp.handle());
  dds_waitset_attach(s.waitset, s.cableReader, s.cableReader);
  if (s.jointReader) {
    dds_set_status_mask(s.jointReader, DDS_DATA_AVAILABLE_STATUS);
    dds_waitset_attach(s.waitset, s.jointReader, s.jointReader);
  }
  s.wake = dds_create_guardcondition(dp.handle());
  dds_waitset_attach(s.waitset, s.wake, s.wake);
  s.readerThread = std::thread([this] { impl_->readLoop(); });
  s.publisher = std::thread([this] { impl_->publishLoop(); });
  // Discovery takes a moment (SPDP, then SEDP): until the robot's reader of the commands is
  // matched, send() would report NoReceiver.
  const Seconds waitUntil = monotonicNow() + settings.connectWait;
  while (s.matchedReaders() == 0 && monotonicNow() < waitUntil) sleepUntil(monotonicNow() + 0.01);
  s.receivers.store(s.matchedReaders());
  s.monitor = std::thread([this] { impl_->monitorLoop(); });
}

Ros2Robot::~Ros2Robot() {
  Impl& s = *impl_;
  s.stopping = true;
  dds_set_guardcondition(s.wake, true);
  if (s.publisher.joinable()) s.publisher.join();  // the last command (a hold) is written first
  if (s.monitor.joinable()) s.monitor.join();
  if (s.readerThread.joinable()) s.readerThread.join();
  // Reliable writers: let the last samples be acknowledged before the participant goes.
  dds_wait_for_acks(s.safeStopWriter, DDS_MSECS(200));
  dds_wait_for_acks(s.cableCmdWriter, DDS_MSECS(100));
}

bool Ros2Robot::next(Feedback& out) noexcept { return impl_->feedback.next(out); }

SendStatus Ros2Robot::send(const Command& c) noexcept {
  Impl& s = *impl_;
  // Written whatever the status: the runner stops on anything but Sent, and its hold must still
  // go out (a robot that matches late gets the latched safe_stop).
  s.commands.writeSlot() = c;
  s.commands.publish();
  if (s.writeFailed.load(std::memory_order_relaxed)) return SendStatus::Disconnected;
  if (s.receivers.load(std::memory_order_relaxed) == 0) return SendStatus::NoReceiver;
  return SendStatus::Sent;
}

void Ros2Robot::setClockOrigin(Seconds monotonicOrigin) noexcept { impl_->feedback.restart(monotonicOrigin); }

}  // namespace trispace
