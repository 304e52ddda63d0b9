#pragma once
// The joint_states of a robot's tick handed with its own cable_states sample (docs/ros.md, "The
// arm's sensors"; docs/ros2.md): the rule the ROS 1 and ROS 2 adapters share. The two come on
// topics of their own, and neither ROS 1 nor DDS keeps an order between topics: the joints of a
// tick may arrive after its lengths. Attaching the newest joints whatever their stamp fuses
// joints read a tick apart from the lengths, which puts the arm's motion in that tick into the
// estimate. So:
//   - the joints go with a cable sample when their stamp is the sample's (to kTolerance);
//   - a sample whose joints have not come is held (claimed in the queue, not committed) until
//     joint_states of its stamp arrives, or until the next cable_states does: it then goes with
//     the newest joints (the active ones; the arm's encoders not, hasJoints false);
//   - it is held only while the joints keep pace with the cables (the previous sample found
//     its own), so joints sent at a lower rate delay only the sample after each of theirs, by
//     one tick;
//   - an unstamped sample (stamp 0) takes the newest, there being nothing to pair by.
// Receive thread only; allocation-free (the adapters parse into active() and joints()).

#include <cmath>
#include <limits>

#include "trispace/online/feedback_queue.hpp"

namespace trispace {

class JointPairing {
 public:
  // Joints and cables read together carry the same stamp; 0.1 ms allows a driver's rounding, not
  // a tick (at 1 kHz) between them.
  static constexpr double kTolerance = 1e-4;  // s

  static bool sameStamp(double a, double b) noexcept { return std::abs(a - b) <= kTolerance; }

  explicit JointPairing(const Model& model)
      : active_(VecX::Constant(model.p, std::numeric_limits<double>::quiet_NaN())),
        joints_(VecX::Constant(model.n, std::numeric_limits<double>::quiet_NaN())) {}

  // joint_states: the adapter sets active() (p, model order) and joints() (n: every named dof's
  // encoder, NaN elsewhere) from the message, then calls this with its stamp (the robot's clock,
  // s; 0: none), whether it named its entries (only then are they the arm's encoders) and its raw
  // monotonic arrival. A held sample that now has its joints is committed.
  VecX& active() noexcept { return active_; }
  VecX& joints() noexcept { return joints_; }
  void onJoints(FeedbackQueue& queue, double stamp, bool named, Seconds arrival) noexcept {
    activeArrival_ = arrival;
    haveJoints_ = named;
    jointsStamp_ = stamp;
    if (pending_ && attach(*pending_)) {
      pending_ = nullptr;
      queue.commit();
    }
  }

  // cable_states, before claiming its slot: a sample still held goes now, its joints never came.
  void beforeCables(FeedbackQueue& queue) noexcept {
    if (!pending_) return;
    pending_ = nullptr;
    queue.commit();
  }

  // cable_states, its slot filled (sourceStamp set): the joints attached, and the slot committed,
  // or held for the joints of its stamp.
  void afterCables(FeedbackQueue& queue, Feedback& sample) noexcept {
    const double stamp = sample.sourceStamp;
    const bool keepPace = haveJoints_ && sameStamp(jointsStamp_, lastCableStamp_);
    lastCableStamp_ = stamp;
    const bool paired = attach(sample);
    if (stamp > 0.0 && !paired && keepPace && jointsStamp_ < stamp) pending_ = &sample;
    else queue.commit();
  }

 private:
  // The newest joints into the sample: the active joints always, the arm's encoders only when
  // read with it (or when the cable samples are unstamped). Returns whether they were.
  bool attach(Feedback& sample) noexcept {
    sample.active = active_;
    // On the sample's stamp's clock (FeedbackQueue): the joints' own stamp beside a stamped one.
    sample.activeStamp = sample.sourceStamp > 0.0 ? (jointsStamp_ > 0.0 ? jointsStamp_ : kNoTime) : activeArrival_;
    const bool paired = !(sample.sourceStamp > 0.0) || sameStamp(jointsStamp_, sample.sourceStamp);
    sample.hasJoints = haveJoints_ && paired;
    if (paired) sample.joints = joints_;
    else sample.joints.setConstant(std::numeric_limits<double>::quiet_NaN());
    return haveJoints_ && paired;
  }

  VecX active_, joints_;
  Seconds activeArrival_ = kNoTime;  // raw monotonic, as the cable sample's arrival
  bool haveJoints_ = false;
  double jointsStamp_ = 0.0;   // the robot's stamp of the newest joint_states
  double lastCableStamp_ = 0.0;
  Feedback* pending_ = nullptr;  // the held sample's slot (claimed, not committed)
};

}  // namespace trispace
