#pragma once
// What the online runner accepts from a robot (docs/online.md, "Watchdog and safe stop"): a
// sample is rejected when any value is non-finite or physically impossible (a cable length
// outside [0, the longest the cable can be], an active joint far outside its range, a length
// that jumped faster than a cable moves), or when it does not come after the last one (its stamp
// or sequence number does not advance). The robot is lost when no valid sample has arrived for
// maxAgePeriods control periods, or when the newest one is that old by its own stamp (the
// robot's clock offset measured as the run goes, its drift bounded); a sensor is frozen when its
// reading stays bit-identical while its command moves.

#include "trispace/online/robot.hpp"

namespace trispace {

// What the online runner accepts from a robot (the experiment's `online:`).
struct WatchdogSettings {
  double maxAgePeriods = 2.0;     // feedback older than this many control periods is stale
  double startupTimeout = 5.0;    // s: how long to wait for the first valid sample
  VecX lengthMin, lengthMax;      // m per cable (empty: 0 and the longest the cable can be)
  double jointMargin = 0.1;       // active joints: accepted within their range widened by this fraction
  double maxCableSpeed = 5.0;     // m/s: a length that moves faster between two samples is a glitch
  double clockDrift = 1e-3;       // s/s: how fast the robot's clock may drift from ours
  double maxClockJump = 0.05;     // s: a stamp that says the sample arrived sooner than the quickest one by more: the robot's clock jumped
  double frozenSensorTime = 0.2;  // s: a reading unchanged this long while its command moves is frozen (0: off)
  double frozenSensorMotion = 1e-3;  // m (rad for active joints): how far the command must move meanwhile
  // s: a motion-capture frame or IMU reading older than this when it reaches the estimator (its
  // own stamp against the sample's) is not fused; judged apart from the lengths, so a tracker that
  // drops out or lags never stops the robot (online.arm_max_age).
  double armMaxAge = 0.1;
};

// An upper bound of each cable's length over every pose within the joint limits (infinite when
// a prismatic joint on its path is unlimited): the triangle inequality along the link chain.
VecX cableLengthBound(const Model& model);

enum class FeedbackVerdict {
  Valid,
  NonFinite,
  LengthOutOfRange,
  JointOutOfRange,
  StampNotAdvancing,     // the stamp is not after the last admitted sample's
  SequenceNotAdvancing,  // the sequence number is not after the last admitted sample's
  ImpossibleJump,        // a cable length moved faster than maxCableSpeed since the last sample
  ClockJump,             // arrival - stamp fell below the smallest seen by more than maxClockJump
};
inline constexpr int kFeedbackVerdicts = static_cast<int>(FeedbackVerdict::ClockJump) + 1;
const char* feedbackVerdictName(FeedbackVerdict verdict);

// A reading that stopped changing while its command moved, or every reading while the reference
// moved (frozenSensor).
struct FrozenSensor {
  int index = -1;        // cable i, or active joint j as m + j; kEveryReading; -1: none
  double seconds = 0.0;  // how long it has read the same
  double moved = 0.0;    // how far its command (or, for every reading, the reference) moved meanwhile
  static constexpr int kEveryReading = -2;
};

class Watchdog {
 public:
  Watchdog(const Model& model, const WatchdogSettings& settings);
  // A new run: no sample admitted yet.
  void reset() noexcept;
  // The sample's content alone: finite, lengths and joints in range.
  FeedbackVerdict check(const Feedback& feedback) const noexcept;
  // A sample for this run: check(), then that it comes after the last admitted one (stamp,
  // sequence number when the robot numbers them, no clock jump) and that no length jumped. A valid sample
  // becomes the last admitted one.
  FeedbackVerdict admit(const Feedback& feedback) noexcept;
  // How old the newest admitted sample is at `now` by its own stamp: now - (stamp + offset), the
  // offset the smallest arrival - stamp seen, allowed to grow at the drift bound (a robot clock
  // slower than ours); NaN before the first sample.
  double stampAge(Seconds now) const noexcept;
  // The first reading unchanged (bit for bit) over admitted samples spanning frozenSensorTime (a
  // robot that sends nothing valid is stale, not frozen) while its command (the lengths
  // and active positions last sent) moved more than frozenSensorMotion; or every reading unchanged
  // that long while the reference (x_d) moved more than frozenSensorMotion (predicting from the
  // estimate, the commands stay near a frozen pose, but the task goes on); index -1 when none.
  FrozenSensor frozenSensor(const VecX& commandedLengths, const VecX& commandedActive,
                            const VecX& reference) noexcept;

  const VecX& lengthMin() const { return lengthMin_; }
  const VecX& lengthMax() const { return lengthMax_; }
  const WatchdogSettings& settings() const { return settings_; }

 private:
  const Model& model_;
  WatchdogSettings settings_;
  VecX lengthMin_, lengthMax_, activeMin_, activeMax_;
  // The run's state: the last admitted sample, the clock offset, and per reading (m cables, then
  // p joints) when it last changed and the command then (NaN: to be taken at the next look).
  bool haveLast_ = false;
  Feedback last_;
  double offset_ = 0.0;
  VecX changedAt_, commandAtChange_;
  Seconds anyChangedAt_ = 0.0;  // the last sample in which any reading changed...
  VecX referenceAtChange_;      // ...and the reference then (empty or NaN: to be taken)
};

}  // namespace trispace
