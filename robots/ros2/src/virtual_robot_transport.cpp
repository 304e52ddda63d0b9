#include "trispace/ros2/virtual_robot_transport.hpp"

#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include "dds_common.hpp"
#include "trispace/online/realtime.hpp"
#include "trispace/ros2/ros2_robot.hpp"

namespace trispace {

using namespace ros2;

namespace {

class Ros2Transport : public VirtualRobotTransport {
 public:
  Ros2Transport(const Model& model, const std::string& ns, double jointStatesDelay)
      : model_(model), jointStatesDelay_(jointStatesDelay), cableNames_(wireCableNames(model_)), jointNames_(wireActiveJointNames(model_)),
        cableView_(cableNames_), wrongView_(cableNames_), jointView_(jointNames_),
        activePositions_(VecX::Constant(model_.p, std::numeric_limits<double>::quiet_NaN())),
        activeEfforts_(VecX::Zero(model_.p)), lengths_(model_.m), tensions_(model_.m), active_(model_.p) {
    std::vector<std::string> wrong;
    for (int i = 0; i < model_.m; ++i) wrong.push_back("wire" + std::to_string(i + 1));
    wrongView_.rename(wrong);
    topics_.cableStates = ros2TopicName(ns, "cable_states");
    topics_.jointStates = ros2TopicName(ns, "joint_states");
    topics_.cableCommands = ros2TopicName(ns, "cable_commands");
    topics_.jointCommands = ros2TopicName(ns, "joint_commands");
    topics_.safeStop = ros2TopicName(ns, "safe_stop");
  }

  ~Ros2Transport() override { close(); }

  double now() noexcept override { return wallClockNow(); }

  // The participant is made here, not in the constructor: DDS's threads inherit the scheduling of
  // the thread that makes it, and the robot's loop has entered its real-time class by now.
  void listen(VirtualRobotInbox& inbox, bool commands) override {
    inbox_ = &inbox;
    participant_ = std::make_unique<Participant>();
    Participant& dp = *participant_;
    cableTopic_ = dp.jointStateTopic(topics_.cableCommands);
    if (model_.p > 0) jointTopic_ = dp.jointStateTopic(topics_.jointCommands);
    cableWriter_ = dp.writer(dp.jointStateTopic(topics_.cableStates), Qos::SensorData);
    if (model_.p > 0) jointWriter_ = dp.writer(dp.jointStateTopic(topics_.jointStates), Qos::SensorData);
    safeStopReader_ = dp.reader(dp.boolTopic(topics_.safeStop), Qos::Latched);
    waitset_ = dds_create_waitset(dp.handle());
    wake_ = dds_create_guardcondition(dp.handle());
    dds_waitset_attach(waitset_, wake_, wake_);
    attach(safeStopReader_);
    if (commands) acceptCommands(true);
    thread_ = std::thread([this] { readLoop(); });
  }

  void acceptCommands(bool on) override {
    const std::lock_guard<std::mutex> lock(readersMutex_);
    if (on && !cableReader_) {
      if (model_.p > 0) jointReader_ = attach(participant_->reader(jointTopic_, Qos::SensorData, 10));
      cableReader_ = attach(participant_->reader(cableTopic_, Qos::SensorData, 10));
    } else if (!on && cableReader_) {
      // Deleted, not only ignored: the controller's writer sees its reader go (NoReceiver).
      dds_delete(cableReader_);
      cableReader_ = 0;
      if (jointReader_) dds_delete(jointReader_);
      jointReader_ = 0;
    }
  }

  bool peerConnected() noexcept override {
    dds_publication_matched_status_t st{};
    return cableWriter_ && dds_get_publication_matched_status(cableWriter_, &st) == DDS_RETCODE_OK &&
           st.current_count > 0;
  }

  void publish(const Feedback& sample, WireFault fault) noexcept override {
    const double stamp = sample.sourceStamp;
    if (model_.p > 0) for (int j = 0; j < model_.p; ++j) active_[j] = sample.active[j];
    // Before the cables (the controller pairs them by stamp whatever the order), or after them.
    const bool jointsAfter = jointStatesDelay_ > 0.0;
    if (model_.p > 0 && !jointsAfter)
      dds_write(jointWriter_, &jointView_.fill(stamp, active_.data(), nullptr, nullptr, model_.p));
    for (int i = 0; i < model_.m; ++i) lengths_[i] = sample.lengths[i];
    const double* effort = nullptr;
    if (sample.hasTensions) {
      for (int i = 0; i < model_.m; ++i) tensions_[i] = sample.tensions[i];
      effort = tensions_.data();
    }
    const size_t count = fault == WireFault::MissingCable ? model_.m - 1 : model_.m;
    JointStateView& view = fault == WireFault::UnknownNames ? wrongView_ : cableView_;
    dds_write(cableWriter_, &view.fill(stamp, lengths_.data(), nullptr, effort, count));
    if (model_.p > 0 && jointsAfter) {
      sleepUntil(monotonicNow() + jointStatesDelay_);
      dds_write(jointWriter_, &jointView_.fill(stamp, active_.data(), nullptr, nullptr, model_.p));
    }
  }

  void close() override {
    if (!participant_) return;
    stopping_.store(true);
    dds_set_guardcondition(wake_, true);
    if (thread_.joinable()) thread_.join();
    participant_.reset();  // deletes every reader and writer
    cableReader_ = jointReader_ = 0;
  }

 private:
  dds_entity_t attach(dds_entity_t reader) {
    dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS);
    dds_waitset_attach(waitset_, reader, reader);
    return reader;
  }

  void onJointCommand(const JointStateMsg& msg) {
    byName(jointNames_, msg.name, msg.position, activePositions_.data());
    byName(jointNames_, msg.name, msg.effort, activeEfforts_.data());
    haveJoints_ = true;
  }

  void onCableCommand(const JointStateMsg& msg) {
    const double arrival = now();
    Command& c = inbox_->commandSlot();
    c.lengths.setConstant(std::numeric_limits<double>::quiet_NaN());
    byName(cableNames_, msg.name, msg.position, c.lengths.data());
    c.rates.setZero();
    byName(cableNames_, msg.name, msg.velocity, c.rates.data());
    c.forces.setZero();
    byName(cableNames_, msg.name, msg.effort, c.forces.data());
    if (haveJoints_) {  // until the first joint command, the slot's (the joints where they started)
      c.activePositions = activePositions_;
      c.activeEfforts = activeEfforts_;
    }
    const double stamp = stampSeconds(msg.header.stamp);
    c.feedbackSourceStamp = stamp;
    // The lengths are the controller's prediction for one period after the sample it used, whose
    // stamp (our clock) the command echoes: reach them then. c.period is the controller's.
    c.targetTime = stamp > 0.0 ? stamp + c.period : std::numeric_limits<double>::quiet_NaN();
    inbox_->offerCommand(arrival);
  }

  void readLoop() {
    while (!stopping_.load()) {
      dds_waitset_wait(waitset_, nullptr, 0, DDS_MSECS(100));
      takeEach<BoolMsg>(safeStopReader_, [this](const BoolMsg& m, double) { inbox_->safeStop(m.data); });
      const std::lock_guard<std::mutex> lock(readersMutex_);
      if (jointReader_) takeEach<JointStateMsg>(jointReader_, [this](const JointStateMsg& m, double) { onJointCommand(m); });
      if (cableReader_) takeEach<JointStateMsg>(cableReader_, [this](const JointStateMsg& m, double) { onCableCommand(m); });
    }
  }

  const Model& model_;
  const double jointStatesDelay_;  // s: joint_states this long after cable_states (0: just before)
  std::vector<std::string> cableNames_, jointNames_;
  JointStateView cableView_, wrongView_, jointView_;
  struct {
    std::string cableStates, jointStates, cableCommands, jointCommands, safeStop;
  } topics_;
  std::unique_ptr<Participant> participant_;
  dds_entity_t cableTopic_ = 0, jointTopic_ = 0, cableWriter_ = 0, jointWriter_ = 0, safeStopReader_ = 0;
  dds_entity_t cableReader_ = 0, jointReader_ = 0, waitset_ = 0, wake_ = 0;
  std::mutex readersMutex_;  // the command readers: made and deleted by acceptCommands, read by readLoop
  VirtualRobotInbox* inbox_ = nullptr;
  VecX activePositions_, activeEfforts_;  // the last joint command (reader thread)
  bool haveJoints_ = false;
  std::vector<double> lengths_, tensions_, active_;  // the loop's copies to write from
  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace

std::unique_ptr<VirtualRobotTransport> makeRos2VirtualRobotTransport(const Model& model, const std::string& ns,
                                                                     double jointStatesDelay) {
  return std::make_unique<Ros2Transport>(model, ns, jointStatesDelay);
}

}  // namespace trispace
