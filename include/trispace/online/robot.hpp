#pragma once
// The seam between the controller and a robot (docs/online.md, docs/architecture.md). The online
// runner reads the latest feedback and writes commands through a Robot; behind it is a robot in
// its own folder under robots/: the in-process simulated robot (robots/sim) or ROS topics
// (robots/ros), so a lab swaps the virtual robot for its own without touching the controller.
// Every call on the control path is noexcept and allocation-free once the buffers are sized
// (Feedback and Command are sized from the Model, and move by assignment between equal sizes).

#include <limits>
#include <string>
#include <vector>

#include "trispace/model/model.hpp"

namespace trispace {

// Time on the runner's clock, in seconds since the run began (CLOCK_MONOTONIC minus the origin
// the runner gives the robot; when not paced to the wall clock, the simulated run time).
using Seconds = double;
constexpr Seconds kNoTime = -std::numeric_limits<double>::infinity();

// The latest sample of the robot's sensors.
struct Feedback {
  explicit Feedback(const Model& model);
  Seconds stamp = kNoTime;    // when the robot took the sample (its own stamp, runner clock)
  Seconds arrival = kNoTime;  // when it reached the runner; staleness is judged on this
  unsigned long long sequence = 0;  // increases with every sample received (0: none yet)
  double sourceStamp = 0.0;   // the robot's own stamp, on its own clock (ROS: header.stamp, s)
  VecX lengths;    // m: cable lengths, m
  VecX tensions;   // m: measured cable tensions, N (NaN without load cells)
  bool hasTensions = false;
  VecX active;     // p: active-joint positions, rad or m
  // When they were read, on the stamp's clock: the robot's own (ROS: joint_states' header.stamp)
  // when the sample carries one (sourceStamp > 0), else the runner's. Read with the lengths when
  // it is the sample's stamp (a robot that sends them apart may not pair them: JointPairing).
  Seconds activeStamp = kNoTime;
  // n: encoders a lab fitted on the arm's joints (passive ones too), per dof in the model's order:
  // NaN on a dof without one; read with the lengths. docs/estimation.md, "Sensors on the arm".
  VecX joints;
  bool hasJoints = false;
  // r: motion capture of the operational pose x (NaN without one). Only a sample that carries a
  // new frame has hasMocap: a tracker runs at its own (lower) rate, late, and drops frames.
  VecX mocap;
  bool hasMocap = false;
  Seconds mocapStamp = kNoTime;  // when the frame was taken (runner clock): its latency is stamp - mocapStamp
  // An IMU on a link (the experiment names it): angular rate (rad/s) and specific force (m/s^2, the
  // acceleration minus gravity), both in the link's frame; only a sample carrying a new reading
  // has hasImu.
  Vec3 gyro = Vec3::Zero();
  Vec3 accel = Vec3::Zero();
  bool hasImu = false;
  Seconds imuStamp = kNoTime;
};

// What the controller sends each period. Length-controlled cables use lengths and rates (the
// paper's hardware mode); forces are the controller's a* as feed-forward (or the command itself
// for a force-controlled robot); active joints get positions and efforts.
struct Command {
  explicit Command(const Model& model);
  Seconds stamp = kNoTime;   // when it was computed
  Seconds period = 0.0;      // the controller's period
  // When the lengths are to be reached, on the robot's own clock: the feedback sample the
  // command was computed from plus one period (the controller predicted the pose for then).
  // NaN: one period after the command arrives.
  Seconds targetTime = std::numeric_limits<double>::quiet_NaN();
  VecX lengths, rates;       // m: m and m/s
  VecX forces;               // m: N
  VecX activePositions;      // p
  VecX activeRates;          // p
  VecX activeEfforts;        // p: N or N m
  bool hold = false;         // safe stop: hold these lengths and joint positions, no motion
  double feedbackSourceStamp = 0.0;  // sourceStamp of the feedback it was computed from (latency)
  // For monitors and visualisation: the estimate and the reference the command was computed at.
  VecX qEstimate;            // n
  VecX xDesired;             // r
};

// What became of a command handed to a robot.
enum class SendStatus {
  Sent,          // handed to the robot (or its transport)
  Disconnected,  // the robot cannot take commands now (its transport is down)
  NoReceiver,    // the transport is up but nobody takes the commands (no subscriber)
};
const char* sendStatusName(SendStatus status);

// The names a robot's transport gives the model's cables and active joints (ROS 1 and ROS 2
// topics): cables by their model names; an active joint by its link's name, with "_1", "_2", ...
// for a joint of several degrees of freedom.
std::vector<std::string> wireCableNames(const Model& model);
std::vector<std::string> wireActiveJointNames(const Model& model);
// Every dof's name, as the active ones are named (encoders on the arm's joints, in joint_states).
std::vector<std::string> wireDofNames(const Model& model);
// What a transport's TF frames start with under the topic namespace `ns`: "trispace/" for
// "/trispace" (frames "trispace/base", "trispace/<link>"), "" for "/" or "".
std::string wireFramePrefix(const std::string& ns);

class Robot {
 public:
  virtual ~Robot() = default;
  // Copies the oldest sample not yet read into `out`; false when there is none. The runner reads
  // every sample that arrived since the last period, so each one is checked by the watchdog.
  virtual bool next(Feedback& out) noexcept = 0;
  virtual SendStatus send(const Command& command) noexcept = 0;
  // The CLOCK_MONOTONIC time (s) the runner's clock counts from; a robot that stamps arrivals
  // itself (ROS) subtracts it; a new run or trial sets it again.
  virtual void setClockOrigin(Seconds monotonicOrigin) noexcept { (void)monotonicOrigin; }
  // Why the robot cannot take commands, when it knows more than the SendStatus says (a fieldbus
  // adapter names the drive and its error code); null otherwise. Read after a send that was not
  // Sent, for the safe stop's reason; the text must stay valid while the robot lives.
  virtual const char* faultDetail() const noexcept { return nullptr; }
};

// What only a robot simulated in this process offers the loop (robots/sim; given to the runner
// through OnlineSettings::simulation, never found through the Robot): its time runs when the loop
// says, and its true state is known.
class InProcessSimulation {
 public:
  virtual ~InProcessSimulation() = default;
  // Runs the robot until time `now` on the runner's clock.
  virtual void advanceTo(Seconds now) noexcept = 0;
  // The robot's true state.
  virtual void groundTruth(VecX& q, VecX& qdot) const noexcept = 0;
};

}  // namespace trispace
