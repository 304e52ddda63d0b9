#pragma once
// What the online runner accepts from a robot (docs/online.md, "Watchdog and safe stop"): a
// sample is rejected when any value is non-finite or physically impossible (a cable length
// outside [0, the longest the cable can be], an active joint far outside its range); the robot
// is lost when no valid sample has arrived for maxAgePeriods control periods.

#include "trispace/online/robot.hpp"

namespace trispace {

// What the online runner accepts from a robot (the experiment's `online:`).
struct WatchdogSettings {
  double maxAgePeriods = 2.0;     // feedback older than this many control periods is stale
  double startupTimeout = 5.0;    // s: how long to wait for the first valid sample
  VecX lengthMin, lengthMax;      // m per cable (empty: 0 and the longest the cable can be)
  double jointMargin = 0.1;       // active joints: accepted within their range widened by this fraction
};

// An upper bound of each cable's length over every pose within the joint limits (infinite when
// a prismatic joint on its path is unlimited): the triangle inequality along the link chain.
VecX cableLengthBound(const Model& model);

enum class FeedbackVerdict { Valid, NonFinite, LengthOutOfRange, JointOutOfRange };
const char* feedbackVerdictName(FeedbackVerdict verdict);

class Watchdog {
 public:
  Watchdog(const Model& model, const WatchdogSettings& settings);
  FeedbackVerdict check(const Feedback& feedback) const noexcept;
  const VecX& lengthMin() const { return lengthMin_; }
  const VecX& lengthMax() const { return lengthMax_; }
  const WatchdogSettings& settings() const { return settings_; }

 private:
  const Model& model_;
  WatchdogSettings settings_;
  VecX lengthMin_, lengthMax_, activeMin_, activeMax_;
};

}  // namespace trispace
