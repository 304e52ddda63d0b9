#pragma once
// The samples a robot adapter's receive thread hands the control loop (ROS 1, ROS 2, UDP): every
// sample in order, wait-free both ways (spsc_ring.hpp). The ring keeps raw CLOCK_MONOTONIC
// times, converted to the run's clock when the loop reads them, so a sample never carries the
// origin of a run it did not belong to; a new run or trial drops what is still queued.

#include "trispace/online/robot.hpp"
#include "trispace/online/spsc_ring.hpp"

namespace trispace {

class FeedbackQueue {
 public:
  FeedbackQueue(const Model& model, int capacity) : ring_(Feedback(model), capacity) {}

  // Receive thread: the slot to fill, then commit(); null when the ring is full (the sample is
  // dropped and counted). `arrival` on CLOCK_MONOTONIC; `stamp`, `activeStamp`, `mocapStamp`
  // and `imuStamp` too, unless the sample carries its robot's own stamp (sourceStamp > 0): they
  // then stay on the robot's clock, where only their differences are used.
  Feedback* claim() noexcept { return ring_.claim(); }
  void commit() noexcept { ring_.commit(); }
  long long dropped() const noexcept { return ring_.dropped(); }

  // Control loop (Robot::next): the oldest sample not yet read, on the run's clock.
  bool next(Feedback& out) noexcept {
    const Feedback* sample = ring_.peek();
    if (!sample) return false;
    out = *sample;
    ring_.release();
    out.arrival -= origin_;
    if (!(out.sourceStamp > 0.0)) {  // on the stamp's clock: the adapter gives them the same one
      out.stamp -= origin_;
      out.activeStamp -= origin_;  // kNoTime stays kNoTime
      out.mocapStamp -= origin_;
      out.imuStamp -= origin_;
    }
    return true;
  }

  // Control loop (Robot::setClockOrigin): a new run or trial; samples still queued are from
  // before it, and none may pass for a new one.
  void restart(Seconds monotonicOrigin) noexcept {
    origin_ = monotonicOrigin;
    while (ring_.peek()) ring_.release();
  }

 private:
  SpscRing<Feedback> ring_;
  Seconds origin_ = 0.0;  // the loop thread's only (next, restart)
};

}  // namespace trispace
