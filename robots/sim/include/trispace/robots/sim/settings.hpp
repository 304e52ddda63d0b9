#pragma once
// The simulated robot behind the online seam (sim_robot.hpp): the experiment's `robot:` section
// (docs/experiment-format.md). Every effect is off by default: the robot is then the ideal one.

#include <cstdint>
#include <memory>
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

// Where the routing friction acts (robot.friction.side). Arm: on the arm's motion, the arm sees
// T + F(ldot) and the winch T. Drum: in the pulleys between drum and attachment, on the cable's
// motion through them (the drum's rate): the drum sees T - F(wdot) (it pulls T + |F| reeling in),
// the arm T; needs the drives (a first-order winch ignores its load).
enum class FrictionSide { Arm, Drum };

struct RobotFriction {            // routing friction on each cable's motion through its pulleys
  double coulomb = 0.0;           // N
  double viscous = 0.0;           // N s/m
  double velocityEpsilon = 1e-3;  // m/s: Coulomb term Fc tanh(v / eps)
  FrictionSide side = FrictionSide::Arm;
};

// How the driver turns each command into its loop's reference (robot.winch.interpolation).
// TargetTime: linear from where the reference is at arrival to the command's lengths at the time
// the controller predicted them for (its sample's time plus a period; a period after arrival
// without one), then held. Period: as a cyclic-synchronous-position drive (CiA 402 CSP) does,
// linear from the previous target to the new one over one command period from arrival (a
// period's delay, a rate that is constant over each period).
enum class CommandInterpolation { TargetTime, Period };

// robot.winch.drive: each winch as a motor, gearbox and drum loaded by its cable (instead of the
// first-order loop below). Drum angle theta counts reeling in: the cable paid out is
// w = w0 - r theta, and J thetadd = tau - r T - b thetad - tau_c tanh(thetad / eps), every torque at
// the drum (output) shaft. The drive loop is a cascade: velocity demand
// omega* = Kp (theta* - theta) [+ thetad*], torque tau = Kv (omega* - thetad) + Ki int(omega* - thetad),
// limited to +-K_t I_max G eta. Defaults: a Maxon RE 25 (20 W) on a GP 32 C 33:1 planetary with a
// 1 cm drum, on an ESCON-class 2 A driver (docs/experiment-format.md says why each number).
struct RobotDrive {
  bool enabled = false;
  double drumRadius = 0.01;         // m: r
  double rotorInertia = 1.1e-6;     // kg m^2: motor rotor with the gearbox's input stage
  double outputInertia = 2e-6;      // kg m^2: drum and shaft, at the output
  double gearRatio = 33.0;          // G
  double efficiency = 0.75;         // eta, of the gearbox
  double torqueConstant = 0.0234;   // N m / A: K_t
  double currentMax = 2.0;          // A: I_max, the driver's current limit
  double viscous = 1e-3;            // N m s / rad at the drum: b
  double coulomb = 0.05;            // N m at the drum: tau_c
  double velocityEpsilon = 0.1;     // rad/s: eps of the Coulomb term
  double positionGain = 62.8;       // 1/s: Kp
  double velocityGain = 0.377;      // N m s / rad: Kv
  double velocityIntegralGain = 29.6;  // N m / rad: Ki
  bool velocityFeedforward = true;  // the interpolated command's rate is added to omega*
  double inertia() const { return rotorInertia * gearRatio * gearRatio + outputInertia; }  // J at the drum
  double torqueMax() const { return torqueConstant * currentMax * gearRatio * efficiency; }
};

struct RobotWinch {               // each winch's position loop (the motor driver)
  double bandwidthHz = 0.0;       // first-order loop bandwidth; 0: follows its target exactly
  double rateLimit = 0.0;         // m/s; 0: none
  double tensionMax = 0.0;        // N: the winch yields (current limit) above it; 0: none
  bool forceFeedforward = false;  // target = commanded length - commanded force / stiffness
  CommandInterpolation interpolation = CommandInterpolation::TargetTime;
  RobotDrive drive;               // enabled: the drive replaces the first-order loop and its limits
};

struct RobotSensors {
  double encoderResolution = 0.0;  // m per count of the cable-length encoders (0: continuous)
  double encoderNoiseStd = 0.0;    // m, added before quantisation
  bool stretchCompensation = false;  // elastic cables: report w + T / k (the drive corrects by its load cell)
  bool loadCells = false;          // publish measured tensions
  double loadCellNoiseStd = 0.0;   // N
  // s: the load cells' integrating converter (robot.sensors.load_cells.average): two cascaded
  // moving averages of this length (a sinc^2 filter: the tension under a triangular window of
  // twice this length, centred this long before the reading). 0: the instantaneous tension.
  double loadCellAverage = 0.0;
  bool mocap = false;              // motion capture: the true operational pose x plus noise
  double mocapNoiseStd = 0.0;      // m, per coordinate
  double mocapRate = 0.0;          // Hz: frames taken at this rate (0: one with every sample)
  double mocapLatency = 0.0;       // s: a frame reaches the controller this long after it is taken
  double mocapDropout = 0.0;       // probability that a frame is lost
  // Encoders on the arm's joints (robot.joint_encoders): the true q of these dofs.
  std::vector<int> jointEncoderDofs;
  double jointEncoderNoiseStd = 0.0;    // rad or m
  double jointEncoderResolution = 0.0;  // rad or m per count (0: continuous)
  // An IMU on a link (robot.imu): a gyro, the link's angular rate in its frame, with white noise
  // and a bias that walks (a random walk of this std per sqrt(s), from 0 at reset).
  int imuLink = -1;                     // 0-based; -1: none
  double imuRate = 0.0;                 // Hz (0: one reading with every sample)
  double gyroNoiseStd = 0.0;            // rad/s
  double gyroBiasWalk = 0.0;            // rad/s per sqrt(s)
  // Arm sensors (encoders, motion capture, IMU) draw from their own stream.
};

struct RobotSettings {
  // robot.model: the model the robot was built from, that the mismatch applies to (null: the
  // controller's own, the experiment's model). Set when the controller runs on another model of
  // the same robot, a calibrated one (docs/calibration.md): the robot then stays what it was.
  std::shared_ptr<const Model> model;
  double rate = 1000.0;  // Hz: the robot's own loop (plant ticks and sensor samples)
  // Hz: the elastic plant's RK4 step is 1 / physics_rate whatever effects are on (an integer
  // multiple of rate); a rate too low for the cables, friction and drives is refused at load.
  double physicsRate = 10000.0;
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
