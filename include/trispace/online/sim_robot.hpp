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

#include <cstdint>
#include <memory>

#include "trispace/online/robot.hpp"
#include "trispace/sim/estimation.hpp"
#include "trispace/sim/plant.hpp"

namespace trispace {

class RobotPlant {
 public:
  RobotPlant(const Model& model, const PlantSettings& plant, const SensingSettings& sensing,
             const RobotSettings& robot);
  ~RobotPlant();
  void reset(const VecX& q0, const VecX& qdot0, std::uint64_t seed);
  // The newest command, received at `now` (robot clock).
  void command(const Command& command, Seconds now) noexcept;
  // Advances the physics by one tick (1 / rate) to time() + dt. False when the state became
  // non-finite or the lengths could not be reached (the robot then stays where it was).
  bool tick() noexcept;
  // The sensors at the current state, stamped with the current time.
  void sample(Feedback& out) noexcept;

  Seconds time() const { return time_; }
  Seconds tickPeriod() const { return 1.0 / robot_.rate; }
  const VecX& q() const { return q_; }
  const VecX& qdot() const { return qdot_; }
  const Model& truth() const { return *truth_; }
  const VecX& cableLengths() const { return lengthNow_; }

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
  long long ticks_ = 0;
  Seconds time_ = 0.0;
  VecX q_, qdot_, qPrev_;
  // Length following: from (lengthStart_, activeStart_) at segmentStart_ to the command at segmentEnd_.
  VecX lengthStart_, lengthTarget_, lengthNow_, activeStart_, activeTarget_, activeNow_;
  Seconds segmentStart_ = 0.0, segmentEnd_ = 0.0;
  VecX a_;  // held forces and efforts (force mode)
  bool hold_ = false;
  VecX lengthsSample_, activeSample_;
};

// RobotPlant in this process: advanceTo() runs its ticks; next() samples the sensors once when
// time has advanced since the last sample (so one read per control period draws the same noise
// stream as `simulate`).
class SimulatedRobot : public Robot {
 public:
  SimulatedRobot(const Model& model, const PlantSettings& plant, const SensingSettings& sensing,
                 const RobotSettings& robot);
  void reset(const VecX& q0, const VecX& qdot0, std::uint64_t seed);
  const char* kind() const override { return "sim"; }
  bool next(Feedback& out) noexcept override;
  void send(const Command& command) noexcept override;
  void advanceTo(Seconds now) noexcept override;
  bool groundTruth(VecX& q, VecX& qdot) const noexcept override;
  bool healthy() const { return healthy_; }

 private:
  RobotPlant plant_;
  Feedback sample_;
  unsigned long long sequence_ = 0;
  Seconds sampledAt_ = kNoTime;
  bool healthy_ = true;
};

}  // namespace trispace
