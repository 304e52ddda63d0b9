#pragma once
// The simulated robot behind the online seam (sim_robot.hpp): the experiment's `robot:` section
// (docs/experiment-format.md). Every effect is off by default: the robot is then the ideal one.

#include <cstdint>
#include <vector>

#include "trispace/model/model.hpp"

namespace trispace {

struct RobotMismatch {            // the robot's true model against the controller's
  VecX massScale, inertiaScale;   // per link (empty: 1)
  std::vector<Vec3> comOffset;    // per link, m, link frame (empty: none)
  double attachmentOffset = 0.0;  // m: each coordinate of each cable attachment point moves by U(-a, a)
  std::uint64_t seed = 1;         // draws the attachment offsets
  bool any() const;
};

struct RobotCables {              // elastic cables between winch and attachment (0: ideal, inextensible)
  double stiffness = 0.0;         // N/m
  double damping = 0.0;           // N s/m, on the stretch rate
};

struct RobotFriction {            // routing friction on each cable's motion through its pulleys
  double coulomb = 0.0;           // N
  double viscous = 0.0;           // N s/m
  double velocityEpsilon = 1e-3;  // m/s: Coulomb term Fc tanh(v / eps)
};

struct RobotWinch {               // each winch's position loop (the motor driver)
  double bandwidthHz = 0.0;       // first-order loop bandwidth; 0: follows its target exactly
  double rateLimit = 0.0;         // m/s; 0: none
  double tensionMax = 0.0;        // N: the winch yields (current limit) above it; 0: none
  bool forceFeedforward = false;  // target = commanded length - commanded force / stiffness
};

struct RobotSensors {
  double encoderResolution = 0.0;  // m per count of the cable-length encoders (0: continuous)
  double encoderNoiseStd = 0.0;    // m, added before quantisation
  bool stretchCompensation = false;  // elastic cables: report w + T / k (the drive corrects by its load cell)
  bool loadCells = false;          // publish measured tensions
  double loadCellNoiseStd = 0.0;   // N
};

struct RobotSettings {
  double rate = 1000.0;  // Hz: the robot's own loop (plant ticks and sensor samples)
  int substeps = 0;      // integration steps per tick of the elastic plant (0: chosen for stability)
  double settleTime = 1.0;  // s: elastic cables: the arm settles on them at reset, before time 0
  RobotMismatch mismatch;
  RobotCables cables;
  RobotFriction friction;
  RobotWinch winch;
  RobotSensors sensors;
  double feedbackLatency = 0.0;  // s: a sample reaches the controller this long after it is taken
  double commandLatency = 0.0;   // s: a command acts this long after it is sent
  bool elastic() const { return cables.stiffness > 0.0; }
};

}  // namespace trispace
