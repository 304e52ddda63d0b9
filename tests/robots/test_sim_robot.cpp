// The hardware-like robot (RobotPlant with robot: settings): each effect acts as documented
// (docs/experiment-format.md, `robot:`), checked against hand-computable facts and against energy
// balance, not against the code's own formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/experiment_io.hpp"
#include "trispace/io/model_io.hpp"
#include "trispace/robots/sim/physics.hpp"
#include "trispace/robots/sim/sim_robot.hpp"

using namespace trispace;

namespace {

std::shared_ptr<const Model> bmarm() {
  static std::shared_ptr<const Model> m = std::make_shared<Model>(loadModel(paths::sourceDir() + "/models/bmarm.yaml"));
  return m;
}

VecX q0() {
  VecX q(4);
  q << 0.08, 0.0, 0.0, -0.2;
  return q;
}

PlantSettings lengthMode() {
  PlantSettings p;
  p.mode = ActuationMode::Length;
  return p;
}

RobotSettings elastic() {
  RobotSettings r;
  r.cables.stiffness = 20000.0;
  r.cables.damping = 20.0;
  r.settleTime = 0.0;
  return r;
}

Command holdAt(const Model& model, const VecX& lengths, double period) {
  Command c(model);
  c.lengths = lengths;
  c.period = period;
  return c;
}

VecX lengthsAt(const Model& model, const VecX& q) {
  Data d(model);
  updateCableKinematics(model, d, q);
  return d.l;
}

// Mechanical energy of the arm on elastic cables: kinetic + gravity + the taut cables' springs.
double energy(const Model& truth, const VecX& q, const VecX& qdot, const VecX& w, double k) {
  Data d(truth);
  updateDynamics(truth, d, q, qdot);
  double e = kineticEnergy(truth, d) + potentialEnergy(truth, d);
  for (int i = 0; i < truth.m; ++i) {
    const double s = std::max(0.0, d.l[i] - w[i]);
    e += 0.5 * k * s * s;
  }
  return e;
}

}  // namespace

TEST(HardwarePlant, QuantisedLengthsAreMultiplesOfTheResolution) {
  const Model& model = *bmarm();
  RobotSettings r;
  r.sensors.encoderResolution = 1e-4;
  r.sensors.encoderNoiseStd = 3e-5;
  RobotPlant plant(model, lengthMode(), SensingSettings{}, r);
  plant.reset(q0(), VecX::Zero(4), 3);
  Feedback fb(model);
  const VecX exact = lengthsAt(model, q0());
  for (int k = 0; k < 20; ++k) {
    plant.tick();
    plant.sample(fb);
    for (int i = 0; i < model.m; ++i) {
      const double counts = fb.lengths[i] / 1e-4;
      EXPECT_NEAR(counts, std::round(counts), 1e-6) << "cable " << i;
      // Noise of 0.3 counts plus half a count of rounding.
      EXPECT_LE(std::abs(fb.lengths[i] - exact[i]), 1e-4 * 0.5 + 6 * 3e-5);
    }
  }
}

TEST(HardwarePlant, DefaultRobotIsIdeal) {
  // No robot settings: the sensors read s1(q) exactly (no sensing noise), no tensions.
  const Model& model = *bmarm();
  RobotPlant plant(model, lengthMode(), SensingSettings{}, RobotSettings{});
  plant.reset(q0(), VecX::Zero(4), 1);
  Feedback fb(model);
  plant.sample(fb);
  EXPECT_LT((fb.lengths - lengthsAt(model, q0())).norm(), 1e-15);
  EXPECT_FALSE(fb.hasTensions);
}

TEST(HardwarePlant, FrictionOpposesMotionAndIsZeroAtRest) {
  RobotFriction f;
  f.coulomb = 2.0;
  f.viscous = 3.0;
  f.velocityEpsilon = 1e-3;
  EXPECT_EQ(routingFriction(f, 0.0), 0.0);
  for (double v : {-1.0, -0.01, -1e-4, 1e-4, 0.01, 1.0}) {
    EXPECT_GT(routingFriction(f, v) * v, 0.0) << v;  // resists lengthening and shortening alike
  }
  // Well above eps it is Coulomb + viscous.
  EXPECT_NEAR(routingFriction(f, 0.1), 2.0 + 0.3, 1e-9);
}

TEST(HardwarePlant, ElasticArmConservesEnergyWithoutLossesAndFrictionRemovesIt) {
  // Winches held at s1(q0) - 2 mm (every cable taut), the arm released from q0: without damping and
  // friction the mechanical energy stays constant; with friction it only decreases.
  const Model& model = *bmarm();
  for (bool withFriction : {false, true}) {
    RobotSettings r = elastic();
    r.cables.damping = 0.0;
    if (withFriction) r.friction.coulomb = 1.0, r.friction.viscous = 2.0;
    r.physicsRate = 20 * r.rate;
    RobotPlant plant(model, lengthMode(), SensingSettings{}, r);
    plant.reset(q0(), VecX::Zero(4), 1);
    const VecX held = lengthsAt(model, q0()).array() - 0.002;
    plant.command(holdAt(model, held, 0.0), 0.0);
    plant.tick();  // the winches reach the held lengths in this tick (no bandwidth limit)
    double previous = energy(plant.truth(), plant.q(), plant.qdot(), plant.winchLengths(), 20000.0);
    const double start = previous;
    double moved = 0.0;
    for (int k = 0; k < 300; ++k) {
      ASSERT_TRUE(plant.tick());
      const double e = energy(plant.truth(), plant.q(), plant.qdot(), plant.winchLengths(), 20000.0);
      if (withFriction) EXPECT_LE(e, previous + 1e-7 * std::abs(start)) << "tick " << k;
      previous = e;
      moved = std::max(moved, plant.qdot().norm());
    }
    EXPECT_GT(moved, 0.1);  // the arm did move (rad/s)
    if (!withFriction) EXPECT_NEAR(previous, start, 1e-5 * std::abs(start) + 1e-6);
    else EXPECT_LT(previous, start - 1e-4);
  }
}

TEST(HardwarePlant, WinchFollowsAFirstOrderLoopAndHoldsItsRateLimit) {
  const Model& model = *bmarm();
  const VecX l0 = lengthsAt(model, q0());
  const VecX target = l0.array() + 0.01;  // 1 cm slack: the arm stays on no cable, but the winch moves
  {
    RobotSettings r = elastic();
    r.winch.bandwidthHz = 5.0;
    RobotPlant plant(model, lengthMode(), SensingSettings{}, r);
    plant.reset(q0(), VecX::Zero(4), 1);
    plant.command(holdAt(model, target, 0.0), 0.0);  // a step
    for (int k = 0; k < 100; ++k) plant.tick();
    // w(t) = target + (w0 - target) exp(-2 pi f t)
    const double t = plant.time();
    for (int i = 0; i < model.m; ++i)
      EXPECT_NEAR(plant.winchLengths()[i], target[i] - 0.01 * std::exp(-2 * M_PI * 5.0 * t), 1e-9);
  }
  {
    RobotSettings r = elastic();
    r.winch.rateLimit = 0.2;  // m/s
    RobotPlant plant(model, lengthMode(), SensingSettings{}, r);
    plant.reset(q0(), VecX::Zero(4), 1);
    plant.command(holdAt(model, target, 0.0), 0.0);
    VecX before = plant.winchLengths();
    for (int k = 0; k < 60; ++k) {
      plant.tick();
      const VecX& w = plant.winchLengths();
      EXPECT_LE((w - before).cwiseAbs().maxCoeff(), 0.2 * plant.tickPeriod() + 1e-12);
      before = w;
    }
    // 0.01 m at 0.2 m/s: 50 ms, reached after 60 ticks.
    EXPECT_NEAR((plant.winchLengths() - target).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  }
}

TEST(HardwarePlant, TensionLimitMakesTheWinchYield) {
  const Model& model = *bmarm();
  RobotSettings r = elastic();
  r.cables.damping = 0.0;
  r.winch.tensionMax = 60.0;
  RobotPlant plant(model, lengthMode(), SensingSettings{}, r);
  plant.reset(q0(), VecX::Zero(4), 1);
  const VecX pulled = lengthsAt(model, q0()).array() - 0.01;  // 200 N if the winches held
  plant.command(holdAt(model, pulled, 0.0), 0.0);
  double highest = 0.0;
  for (int k = 0; k < 200; ++k) {
    ASSERT_TRUE(plant.tick());
    highest = std::max(highest, plant.tensions().maxCoeff());
  }
  EXPECT_LE(highest, 60.0 + 1e-9);
  EXPECT_GT(highest, 55.0);  // and it is reached
}

TEST(HardwarePlant, LatencyDelaysCommandsAndFeedbackByTheSetTime) {
  const Model& model = *bmarm();
  const VecX l0 = lengthsAt(model, q0());
  VecX moved = l0;
  moved[0] -= 0.002;
  for (double delay : {0.0, 0.005}) {
    RobotSettings r;
    r.commandLatency = delay;
    RobotPlant plant(model, lengthMode(), SensingSettings{}, r);
    plant.reset(q0(), VecX::Zero(4), 1);
    for (int k = 0; k < 10; ++k) plant.tick();
    const double sent = plant.time();
    plant.command(holdAt(model, moved, 0.0), sent);
    double firstChange = -1.0;
    for (int k = 0; k < 20 && firstChange < 0; ++k) {
      plant.tick();
      if (std::abs(plant.cableLengths()[0] - l0[0]) > 1e-12) firstChange = plant.time();
    }
    // The command acts in the tick that follows its release at sent + delay.
    EXPECT_NEAR(firstChange - sent, delay + plant.tickPeriod(), 1e-9) << delay;
  }
  // Feedback: the delayed robot shows at t what the prompt one showed at t - 5 ms.
  RobotSettings prompt, late;
  late.feedbackLatency = 0.005;
  RobotPlant a(model, lengthMode(), SensingSettings{}, prompt), b(model, lengthMode(), SensingSettings{}, late);
  a.reset(q0(), VecX::Zero(4), 1);
  b.reset(q0(), VecX::Zero(4), 1);
  std::vector<VecX> seen;
  Feedback fa(model), fb(model);
  for (int k = 0; k < 40; ++k) {
    VecX target = l0;
    target[0] -= 1e-4 * k;
    a.command(holdAt(model, target, 1e-3), a.time());
    b.command(holdAt(model, target, 1e-3), b.time());
    a.tick();
    b.tick();
    a.sample(fa);
    b.sample(fb);
    seen.push_back(fa.lengths);
    if (k >= 5) {
      EXPECT_LT((fb.lengths - seen[k - 5]).norm(), 1e-15) << k;
      EXPECT_NEAR(fb.stamp, b.time() - 0.005, 1e-12);
    }
  }
}

TEST(HardwarePlant, MismatchChangesTheDynamicsByTheSetAmount) {
  const Model& model = *bmarm();
  RobotMismatch m;
  m.massScale = VecX::Constant(2, 1.2);
  m.inertiaScale = VecX::Constant(2, 1.2);
  const Model scaled = robotTruthModel(model, PlantSettings{}, m);
  Data a(model), b(scaled);
  VecX q = q0(), qdot(4);
  qdot << 0.3, -0.2, 0.1, 0.4;
  updateDynamics(model, a, q, qdot);
  updateDynamics(scaled, b, q, qdot);
  // Every inertial parameter times 1.2: M, C and G scale by 1.2 exactly.
  EXPECT_LT((b.M - 1.2 * a.M).norm(), 1e-12 * a.M.norm());
  EXPECT_LT((b.G - 1.2 * a.G).norm(), 1e-12 * a.G.norm());
  EXPECT_LT((b.C - 1.2 * a.C).norm(), 1e-12 * (1 + a.C.norm()));

  // A centre of mass moved by d along the upper arm's y: gravity's potential changes by -m g . R d.
  RobotMismatch c;
  c.comOffset = {Vec3(0, 0.01, 0), Vec3::Zero()};
  const Model shifted = robotTruthModel(model, PlantSettings{}, c);
  Data s(shifted);
  updateDynamics(shifted, s, q, qdot);
  const double m1 = model.links[0].mass;
  // Upper arm frame: R = Rx(q1) Ry(q2) Rz(q3) = Rx(0.08) here; R (0, 0.01, 0) has z = 0.01 sin 0.08.
  const double dV = m1 * 9.81 * 0.01 * std::sin(0.08);
  EXPECT_NEAR(potentialEnergy(shifted, s) - potentialEnergy(model, a), dV, 1e-12);

  // Attachment points: every coordinate within +-a, and they do move.
  RobotMismatch o;
  o.attachmentOffset = 0.001;
  const Model offset = robotTruthModel(model, PlantSettings{}, o);
  double largest = 0.0;
  for (int i = 0; i < model.m; ++i)
    for (size_t j = 0; j < model.cables[i].attachments.size(); ++j) {
      const Vec3 d = offset.cables[i].attachments[j].location - model.cables[i].attachments[j].location;
      EXPECT_LE(d.cwiseAbs().maxCoeff(), 0.001);
      largest = std::max(largest, d.cwiseAbs().maxCoeff());
    }
  EXPECT_GT(largest, 0.0005);
}

TEST(HardwarePlant, EncodersReadTheWinchesAndLoadCellsTheTension) {
  // On elastic cables the encoder reads the winch (the cable's unstretched length), not the
  // stretched geometric length, and the load cell reads k times the stretch.
  const Model& model = *bmarm();
  RobotSettings r = elastic();
  r.sensors.loadCells = true;
  r.settleTime = 1.0;
  RobotPlant plant(model, lengthMode(), SensingSettings{}, r);
  plant.reset(q0(), VecX::Zero(4), 1);
  Feedback fb(model);
  plant.sample(fb);
  ASSERT_TRUE(fb.hasTensions);
  EXPECT_LT((fb.lengths - plant.winchLengths()).norm(), 1e-15);
  const VecX l = lengthsAt(plant.truth(), plant.q());
  for (int i = 0; i < model.m; ++i) {
    const double stretch = std::max(0.0, l[i] - plant.winchLengths()[i]);
    EXPECT_NEAR(fb.tensions[i], 20000.0 * stretch, 0.05) << i;  // + the damping of what motion is left
  }
  // The arm hangs on its cables: some carry it.
  EXPECT_GT(fb.tensions.maxCoeff(), 1.0);

  // A drive that corrects its encoder by the load cell reports the stretched length: s1(q) up to
  // the damping of the motion left.
  r.sensors.stretchCompensation = true;
  RobotPlant corrected(model, lengthMode(), SensingSettings{}, r);
  corrected.reset(q0(), VecX::Zero(4), 1);
  corrected.sample(fb);
  const VecX lc = lengthsAt(corrected.truth(), corrected.q());
  for (int i = 0; i < model.m; ++i)
    if (fb.tensions[i] > 0.0) EXPECT_NEAR(fb.lengths[i], lc[i], 5e-6) << i;
}

TEST(HardwarePlant, ExperimentRobotSectionIsReadAndChecked) {
  const Experiment ex = loadExperiment(paths::sourceDir() + "/experiments/hardware/bmarm_helix.yaml");
  EXPECT_TRUE(ex.robot.elastic());
  EXPECT_EQ(ex.robot.mismatch.massScale.size(), 2);
  EXPECT_TRUE(ex.robot.sensors.loadCells);
  EXPECT_GT(ex.robot.feedbackLatency, 0.0);
  // Friction without elastic cables has nothing to act on: refused with the key named.
  EXPECT_THROW(loadExperiment(paths::sourceDir() + "/experiments/hardware/bmarm_helix.yaml",
                              {"robot.cables.stiffness=0"}),
               ConfigError);
}

// robot.model: the controller runs on another model of the robot (a calibrated one) and the robot
// stays what it was, its mismatch applied to robot.model, not to the controller's model.
TEST(HardwarePlant, RobotModelKeepsTheRobotWhenTheControllersModelChanges) {
  const std::string file = paths::sourceDir() + "/experiments/hardware/bmarm_helix_drives.yaml";
  const std::string bmarmFile = paths::sourceDir() + "/models/bmarm.yaml";
  // The "calibrated" model: every attachment point 2 mm off the CAD model's.
  Model moved = *bmarm();
  for (Cable& c : moved.cables)
    for (Attachment& a : c.attachments) a.location += Vec3(0.002, -0.002, 0.002);
  const std::string movedFile = (std::filesystem::temp_directory_path() / "trispace_robot_model_moved.yaml").string();
  saveModelYaml(moved, movedFile);
  const Experiment shipped = loadExperiment(file);
  const Experiment calibrated = loadExperiment(file, {"model=" + movedFile, "robot.model=" + bmarmFile});
  const Experiment unkept = loadExperiment(file, {"model=" + movedFile});
  ASSERT_TRUE(calibrated.robot.model);
  EXPECT_FALSE(shipped.robot.model);
  // The controller's model is the moved one; the robot is the shipped file's to the last bit.
  EXPECT_NEAR(calibrated.model->cables[0].attachments[1].location.x(), bmarm()->cables[0].attachments[1].location.x() + 0.002,
              1e-12);
  const RobotPlant a(*shipped.model, shipped.plant, shipped.sensing, shipped.robot);
  const RobotPlant b(*calibrated.model, calibrated.plant, calibrated.sensing, calibrated.robot);
  const RobotPlant c(*unkept.model, unkept.plant, unkept.sensing, unkept.robot);
  double same = 0.0, moves = 0.0;
  for (int i = 0; i < bmarm()->m; ++i)
    for (size_t j = 0; j < bmarm()->cables[i].attachments.size(); ++j) {
      const Vec3 truth = a.truth().cables[i].attachments[j].location;
      same = std::max(same, (b.truth().cables[i].attachments[j].location - truth).cwiseAbs().maxCoeff());
      moves = std::max(moves, (c.truth().cables[i].attachments[j].location - truth).cwiseAbs().maxCoeff());
    }
  EXPECT_EQ(same, 0.0);
  EXPECT_NEAR(moves, 0.002, 1e-12);  // without robot.model the robot is built from the controller's model
  EXPECT_EQ(b.truth().links[0].mass, a.truth().links[0].mass);
  // Another robot's model is refused, naming the key and what differs.
  try {
    loadExperiment(file, {"robot.model=" + paths::sourceDir() + "/models/spiderarm.yaml"});
    ADD_FAILURE() << "another robot's model was accepted as robot.model";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the robot's model is not the controller's robot"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(movedFile);
}

// The hardware files of SpiderArm and FASTKIT (HCDRs, so force mode without elastic cables): each
// of their effects reaches what the controller is fed, the feedback.
TEST(HardwarePlant, SpiderArmAndFastkitFilesReachTheFeedback) {
  for (const char* file : {"spiderarm_rose", "fastkit_star"}) {
    SCOPED_TRACE(file);
    const Experiment ex = loadExperiment(paths::sourceDir() + "/experiments/hardware/" + file + ".yaml");
    const Model& model = *ex.model;
    ASSERT_EQ(ex.plant.mode, ActuationMode::Force);
    ASSERT_GT(ex.robot.sensors.encoderResolution, 0.0);
    ASSERT_GT(ex.robot.feedbackLatency, 0.0);
    const double res = ex.robot.sensors.encoderResolution, noise = ex.robot.sensors.encoderNoiseStd;
    RobotSettings ideal;
    ideal.rate = ex.robot.rate;
    RobotPlant hw(model, ex.plant, SensingSettings{}, ex.robot), nominal(model, ex.plant, SensingSettings{}, ideal);
    const VecX qdot0 = VecX::Zero(model.n);
    hw.reset(ex.run.q0, qdot0, 1);
    nominal.reset(ex.run.q0, qdot0, 1);
    // Hold a pretension and no joint effort: the arm moves under gravity, the same command for both.
    Command c(model);
    c.period = 0.01;
    c.forces = model.fMin.cwiseMax(5.0);
    c.activeEfforts.setZero();
    Feedback fh(model), fn(model);
    std::vector<Seconds> taken;
    for (int k = 0; k < 50; ++k) {
      hw.command(c, hw.time());
      nominal.command(c, nominal.time());
      ASSERT_TRUE(hw.tick());
      ASSERT_TRUE(nominal.tick());
    }
    hw.sample(fh);
    nominal.sample(fn);
    // Latency: the sample shown is 2 ms old.
    EXPECT_NEAR(fh.stamp, hw.time() - ex.robot.feedbackLatency, 1e-12);
    // Encoders: whole counts, within half a count and the noise of the truth's lengths then.
    for (int i = 0; i < model.m; ++i) {
      const double counts = fh.lengths[i] / res;
      EXPECT_NEAR(counts, std::round(counts), 1e-6) << "cable " << i;
    }
    // Load cells report the held forces with their noise (not exactly).
    ASSERT_TRUE(fh.hasTensions);
    const double cellNoise = ex.robot.sensors.loadCellNoiseStd;
    EXPECT_LT((fh.tensions - c.forces).cwiseAbs().maxCoeff(), 6 * cellNoise);
    EXPECT_GT((fh.tensions - c.forces).cwiseAbs().maxCoeff(), 0.01 * cellNoise);
    // Mismatch (masses, centres of mass, attachment points): the same command moves the true arm
    // elsewhere than the nominal one, by far more than the encoders' resolution.
    EXPECT_GT((fh.lengths - fn.lengths).cwiseAbs().maxCoeff(), 20 * (res + noise));
    // Attachment offsets alone, at one pose: the true robot's lengths are not the model's.
    EXPECT_GT((lengthsAt(hw.truth(), ex.run.q0) - lengthsAt(model, ex.run.q0)).cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_LT((lengthsAt(hw.truth(), ex.run.q0) - lengthsAt(model, ex.run.q0)).cwiseAbs().maxCoeff(), 0.02);
    // The mass mismatch is the file's: link 1 x1.1.
    EXPECT_NEAR(hw.truth().links[0].mass, 1.1 * model.links[0].mass, 1e-12);
  }
}

// The arm's sensors (robot.joint_encoders, mocap with a rate, latency and dropouts, imu) on the
// ideal BMArm moved through a slow sinusoid for 2 s: encoders are multiples of their resolution
// within half a count of the true q; frames arrive at the tracker's rate less the dropouts, each
// carrying the true pose of when it was taken, `latency` before the sample it comes with; the
// gyro (noise-free) matches the link's angular rate from its rotation's finite difference.
TEST(HardwarePlant, ArmSensorsReadTheTrueStateAtTheirRatesLateAndWithDropouts) {
  const Model& model = *bmarm();
  RobotSettings r;
  r.sensors.jointEncoderDofs = model.passiveDofs;
  r.sensors.jointEncoderResolution = 1e-3;
  r.sensors.mocap = true;
  r.sensors.mocapRate = 100.0;
  r.sensors.mocapLatency = 0.02;
  r.sensors.mocapDropout = 0.25;
  r.sensors.imuLink = 1;
  RobotPlant plant(model, lengthMode(), SensingSettings{}, r);
  plant.reset(q0(), VecX::Zero(4), 3);
  Feedback f(model);
  Data d(model);
  std::vector<std::pair<double, VecX>> poses;  // the true x at each tick
  Mat3 Rprev = Mat3::Identity();
  int frames = 0, checkedGyro = 0;
  double worstGyro = 0.0;
  const int ticks = 2000;
  for (int k = 0; k < ticks; ++k) {
    const double t = plant.time();
    VecX q = q0();
    for (int i = 0; i < 4; ++i) q[i] += 0.05 * std::sin(2.0 * (t + 0.001) + i);
    plant.command(holdAt(model, lengthsAt(model, q), 0.001), t);
    ASSERT_TRUE(plant.tick());
    plant.sample(f);
    linkPoses(model, d, plant.q());
    operationalPose(model, d);
    poses.emplace_back(plant.time(), d.x);
    // Encoders.
    ASSERT_TRUE(f.hasJoints);
    for (int dof : model.passiveDofs) {
      EXPECT_NEAR(f.joints[dof], plant.q()[dof], 0.5e-3 + 1e-12);
      EXPECT_NEAR(std::remainder(f.joints[dof], 1e-3), 0.0, 1e-12);
    }
    // Gyro: omega_body = vee(R_prev^T R - I) / dt to first order, against the reading between.
    const Mat3 R = d.R[1];
    if (k > 0) {
      const Mat3 dR = Rprev.transpose() * R;
      const Vec3 w(dR(2, 1) - dR(1, 2), dR(0, 2) - dR(2, 0), dR(1, 0) - dR(0, 1));
      ASSERT_TRUE(f.hasImu);
      worstGyro = std::max(worstGyro, (0.5 * w / plant.tickPeriod() - f.gyro).norm());
      ++checkedGyro;
    }
    Rprev = R;
    // Motion capture.
    if (!f.hasMocap) continue;
    ++frames;
    EXPECT_NEAR(f.stamp - f.mocapStamp, 0.02, 1e-9);
    bool found = false;
    for (const auto& [when, x] : poses)
      if (std::abs(when - f.mocapStamp) < 1e-9) {
        EXPECT_LT((f.mocap - x).norm(), 1e-12);
        found = true;
      }
    EXPECT_TRUE(found) << "no pose at the frame's stamp " << f.mocapStamp;
  }
  // 200 frames taken, the last two still in flight; 75 % arrive: 148.5, binomial std 6.1.
  EXPECT_NEAR(frames, 0.75 * 198, 4 * 6.1);
  EXPECT_LT(frames, 198);
  // The finite difference stands for the rate half a tick earlier: within the motion's
  // curvature over a tick (the sinusoid's 0.2 rad/s^2 x 1 ms).
  EXPECT_LT(worstGyro, 1e-3);
  EXPECT_EQ(checkedGyro, ticks - 1);
}
