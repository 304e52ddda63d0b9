#pragma once
// The simulated robot behind the Robot seam: what the hardware and its low-level control do (in
// the paper, CASPR-ROS and the motor drivers). RobotPlant is the physics and the sensors at the
// robot's own rate; SimulatedRobot puts it in this process (run --robot sim), and the
// virtual-robot command puts it behind ROS topics in a process of its own.
//
// Length mode (the paper's hardware mode): the cables are position controlled; each command's
// lengths are reached at the end of the command's period, moving linearly from where the cables
// were when it arrived, and the arm goes where the lengths put it (forward kinematics).
// Force mode: the plant's own (possibly perturbed) dynamics driven by the commanded forces and
// efforts, held between commands. A hold command (safe stop) holds its lengths and joints.
//
// Hardware-like (robot settings, every effect off by default; docs/experiment-format.md): the
// true model differs from the controller's (robot.mismatch); with elastic cables
// (robot.cables.stiffness > 0) the interpolated length command is the target of each winch's
// position loop (bandwidth, rate and tension limits), the cables stretch between winch and
// attachment and the arm moves by the true dynamics under their tensions and the routing
// friction (physics.hpp), integrated by RK4 at robot.physics_rate (with robot.winch.drive,
// each winch is instead a motor, gearbox and drum loaded by its cable, integrated with the arm); the encoders then read
// the winch, quantised and noisy, optional load cells the tension; feedback and commands may be
// delayed.

#include <cstdint>
#include <memory>
#include <random>

#include "trispace/online/robot.hpp"
#include "trispace/robots/sim/physics.hpp"
#include "trispace/robots/sim/settings.hpp"
#include "trispace/sim/estimation.hpp"
#include "trispace/sim/plant.hpp"

namespace trispace {

class RobotPlant {
 public:
  RobotPlant(const Model& model, const PlantSettings& plant, const SensingSettings& sensing,
             const RobotSettings& robot);
  ~RobotPlant();
  // Starts at rest at q0 (elastic cables: the winches hold s1(q0) and the arm settles on its
  // cables for robot.settle_time first; the clock then starts at 0).
  void reset(const VecX& q0, const VecX& qdot0, std::uint64_t seed);
  // The newest command, received at `now` (robot clock; it acts robot.command_latency later).
  void command(const Command& command, Seconds now) noexcept;
  // Advances the physics by one tick (1 / rate) to time() + dt. False when the state became
  // non-finite or the lengths could not be reached (the robot then stays where it was).
  bool tick() noexcept;
  // The sensors (as the controller receives them: robot.feedback_latency old), stamped with the
  // time the sample was taken.
  void sample(Feedback& out) noexcept;

  Seconds time() const { return time_; }
  Seconds tickPeriod() const { return 1.0 / robot_.rate; }
  const VecX& q() const { return q_; }
  const VecX& qdot() const { return qdot_; }
  const Model& truth() const { return *truth_; }
  const VecX& cableLengths() const { return lengthNow_; }  // the (interpolated) length command
  // Elastic cables: the winches' unstretched lengths and the cables' tensions (N).
  const VecX& winchLengths() const { return w_; }
  const VecX& tensions() const { return tension_; }
  int substeps() const { return substeps_; }
  // Drives (robot.winch.drive): their state and motor torques at the drum (nullptr without).
  const WinchDrives* drives() const { return drives_.get(); }

 private:
  const Model& model_;
  PlantSettings plant_;
  SensingSettings sensing_;
  RobotSettings robot_;
  std::unique_ptr<Model> truth_;
  Data data_;
  Integrator integrator_;
  std::unique_ptr<ForwardKinematicsSolver> fk_;
  Sensor sensor_;
  std::unique_ptr<ElasticCableArm> elastic_;
  std::unique_ptr<WinchDrives> drives_;
  int substeps_ = 1;
  long long ticks_ = 0;
  Seconds time_ = 0.0;
  VecX q_, qdot_, qPrev_;
  // Length following: from (lengthStart_, activeStart_) at segmentStart_ to the command at segmentEnd_.
  VecX lengthStart_, lengthTarget_, lengthNow_, activeStart_, activeTarget_, activeNow_;
  Seconds segmentStart_ = 0.0, segmentEnd_ = 0.0;
  VecX a_;  // held forces and efforts (force mode; the feed-forward of elastic winches)
  bool hold_ = false;
  VecX lengthsSample_, activeSample_;
  // Elastic cables: winch lengths and rates, tensions, arm-side forces, winch targets.
  VecX w_, wdot_, tension_, armForce_, winchTarget_, winchTargetRate_;
  // The load cells' converter (robot.sensors.load_cells.average; null: instantaneous) and the
  // tension at a physics step's start and end (their mean is what the step feeds it).
  std::unique_ptr<LoadCellFilter> loadCells_;
  VecX loadStart_, loadEnd_, loadArm_;
  void loadCellStart() noexcept;  // at a physics step's start (data_ at q_, w_ and wdot_ of the step)
  void loadCellEnd() noexcept;    // at its end (data_ at the new q_)
  std::mt19937_64 hardwareRng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  DelayLine<Command> commandDelay_;
  DelayLine<Feedback> feedbackDelay_;
  Feedback taken_, visible_;  // the newest sample taken and the newest the controller can see
  // The arm's sensors: their own noise stream, the tracker's frames in flight, the IMU's bias.
  struct MocapFrame {
    VecX x;
    Seconds taken = 0.0;
  };
  std::mt19937_64 armRng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  DelayLine<MocapFrame> mocapDelay_;
  MocapFrame frame_;
  Seconds nextMocap_ = 0.0, nextImu_ = 0.0, imuLast_ = 0.0;
  Vec3 gyroBias_ = Vec3::Zero();
  MocapFrame mocapReady_;                  // the newest frame delivered, until a sample takes it
  Vec3 gyroReady_ = Vec3::Zero();          // the newest reading, likewise
  Seconds gyroReadyStamp_ = 0.0;
  bool hasMocapReady_ = false, hasGyroReady_ = false;
  void captureArm() noexcept;
  void attachArm(Feedback& out) noexcept;
  void apply(const Command& command, Seconds now) noexcept;
  void measure(Feedback& out) noexcept;
  void measureArm(Feedback& out) noexcept;  // the joint encoders, with every sample
  bool tickElastic() noexcept;
  bool tickDriven() noexcept;
  void segmentAt(Seconds t) noexcept;
};

// RobotPlant in this process, a Robot and its InProcessSimulation: advanceTo() runs its ticks;
// next() samples the sensors once when time has advanced since the last sample (so one read per
// control period draws the same noise stream as `simulate`).
class SimulatedRobot : public Robot, public InProcessSimulation {
 public:
  SimulatedRobot(const Model& model, const PlantSettings& plant, const SensingSettings& sensing,
                 const RobotSettings& robot);
  void reset(const VecX& q0, const VecX& qdot0, std::uint64_t seed);
  bool next(Feedback& out) noexcept override;
  SendStatus send(const Command& command) noexcept override;
  void advanceTo(Seconds now) noexcept override;
  void groundTruth(VecX& q, VecX& qdot) const noexcept override;
  // The runner's clock starts again (a new trial): the robot keeps running, its time now is 0.
  void setClockOrigin(Seconds monotonicOrigin) noexcept override;
  bool healthy() const { return healthy_; }
  const RobotPlant& plant() const { return plant_; }

 private:
  RobotPlant plant_;
  Feedback sample_;
  unsigned long long sequence_ = 0;
  Seconds sampledAt_ = kNoTime;
  Seconds origin_ = 0.0;  // plant time at the runner's time 0
  bool healthy_ = true;
};

}  // namespace trispace
