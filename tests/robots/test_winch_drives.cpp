// The winches as drives (robot.winch.drive, issue 26): a drive holds a cable's tension with the
// torque r T, and the arm's mass, the routing friction and the cables' stiffness each reach the
// winch encoders (they do not on the first-order winch, whose encoders only see the commands);
// the plant's results converge as its fixed physics rate rises.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "trispace/io/experiment_io.hpp"
#include "trispace/online/online_runner.hpp"
#include "trispace/robots/sim/sim_robot.hpp"
#include "support/alloc_counter.hpp"

using namespace trispace;

namespace {

const std::string kDrives = "/experiments/hardware/bmarm_helix_drives.yaml";
const std::string kFirstOrder = "/experiments/hardware/bmarm_helix.yaml";

Experiment helix(const std::string& file, std::vector<std::string> extra) {
  // 2.5 s of the helix (a quarter of it), at one fixed physics rate for every variant, so that no
  // variant differs from another by its integration (the automatic count depends on k and
  // friction). 20 kHz: against 40 kHz the errors below moved by 0.003 um, their seeds' spread is
  // 0.03-0.09 um, and the sanitized build took 112-138 s a test at 40 kHz.
  std::vector<std::string> o = {"duration=2.5", "robot.physics_rate=20000"};
  o.insert(o.end(), extra.begin(), extra.end());
  return loadExperiment(paths::sourceDir() + file, o);
}

// The simulated robot, ticked one tick at a time so that every tick's winch tracking error (the
// winch's paid-out length, what its encoder reads before its noise and quantisation, against the
// driver's interpolated length command) is counted.
class TrackedRobot : public SimulatedRobot {
 public:
  using SimulatedRobot::SimulatedRobot;
  void advanceTo(Seconds now) noexcept override {
    const double dt = plant().tickPeriod();
    while (cursor_ + dt <= now + 1e-6 * dt) {
      cursor_ += dt;
      SimulatedRobot::advanceTo(cursor_);
      const VecX& w = plant().winchLengths();
      const VecX& l = plant().cableLengths();
      for (int i = 0; i < w.size(); ++i) sum_ += (w[i] - l[i]) * (w[i] - l[i]);
      count_ += w.size();
    }
  }
  void setClockOrigin(Seconds origin) noexcept override {
    SimulatedRobot::setClockOrigin(origin);
    cursor_ = 0.0;
    sum_ = 0.0;
    count_ = 0;
  }
  double rms() const { return count_ ? std::sqrt(sum_ / count_) : 0.0; }

 private:
  double cursor_ = 0.0, sum_ = 0.0;
  long long count_ = 0;
};

// One run of the helix: its RMS winch tracking error (m) and its P_E (the error's Frobenius norm).
struct Outcome {
  double tracking = 0.0, PE = 0.0;
};

// The experiment's run at theta0 on `robot` (a SimulatedRobot), unpaced, from the start state
// with the sensor seed.
template <class Robot>
OnlineResult runUnpaced(const Experiment& ex, Robot& robot, std::uint64_t seed) {
  robot.reset(ex.run.q0, VecX::Zero(ex.model->n), seed);
  OnlineSettings s;
  s.realtime = false;
  s.simulation = &robot;
  OnlineRunner runner(ex, robot, s);
  const OnlineResult r = runner.run(ex.theta0, nullptr);
  EXPECT_TRUE(r.run.success) << r.run.failureReason;
  return r;
}

Outcome runHelix(const Experiment& ex, std::uint64_t seed) {
  TrackedRobot robot(*ex.model, ex.plant, ex.sensing, ex.robot);
  const OnlineResult r = runUnpaced(ex, robot, seed);
  return {robot.rms(), r.run.metrics.PE};
}

double trackingError(const Experiment& ex, std::uint64_t seed) { return runHelix(ex, seed).tracking; }

struct Spread {
  double lo = 1e300, hi = -1e300, mean = 0.0;
};

// Over the sensor noise's seeds 1-4. Under AddressSanitizer seeds 1-2: the memory is checked on the
// same path, the four seeds' separation is Release's claim, and the sanitized build took 65-82 s a
// test with four.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kSeeds = 2;
#else
constexpr int kSeeds = 4;
#endif

Spread overSeeds(const Experiment& ex) {
  Spread s;
  const int seeds = kSeeds;
  for (int seed = 1; seed <= seeds; ++seed) {
    const double e = trackingError(ex, seed);
    s.lo = std::min(s.lo, e);
    s.hi = std::max(s.hi, e);
    s.mean += e / seeds;
  }
  return s;
}

// The effect changes the error by more than the run-to-run spread: every run with it lies on
// the same side of every run without it, and the means differ by more than either's spread.
bool separated(const Spread& without, const Spread& with) {
  const double spread = std::max(with.hi - with.lo, without.hi - without.lo);
  return (with.lo > without.hi || with.hi < without.lo) && std::abs(with.mean - without.mean) > spread;
}

void report(const char* what, const Spread& a, const Spread& b) {
  std::printf("%s: without %.4f um [%.4f, %.4f], with %.4f um [%.4f, %.4f]\n", what, a.mean * 1e6, a.lo * 1e6,
              a.hi * 1e6, b.mean * 1e6, b.lo * 1e6, b.hi * 1e6);
}

// The three effects of the issue, as (without, with) overrides on either robot file.
struct Effect {
  const char* name;
  std::vector<std::string> without, with;
};

std::vector<Effect> effects() {
  return {
      // The file's masses and inertias [1.1, 0.9] of the model's, and twice them.
      {"arm twice as heavy", {}, {"robot.mismatch.mass_scale=[2.2, 1.8]", "robot.mismatch.inertia_scale=[2.2, 1.8]"}},
      {"routing friction on", {"robot.friction.coulomb=0", "robot.friction.viscous=0"}, {}},
      {"cable stiffness halved", {}, {"robot.cables.stiffness=10000"}},
  };
}

}  // namespace

TEST(WinchDrives, HoldingATensionTakesTheTorqueRT) {
  // The arm hangs at rest on its cables from drives holding their lengths (10 s: the arm's own
  // slowest swing, on either winch model, still moves at 4e-4 rad/s after 3 s): at rest the Coulomb
  // term is zero, so each drum's torque balances its cable, tau = r T, and the velocity loop's
  // integral has brought each winch back to its commanded length. The routing friction at the
  // arm: the file's, between drum and attachment, does not damp the arm while the drums hold, and
  // its twist (two cables slack at rest) swings on, damped by the cables alone (|qdot| 0.036 rad/s
  // after 10 s, 0.013 after 40 s); at the arm, 3e-7 after 10 s.
  const Experiment ex = loadExperiment(paths::sourceDir() + kDrives,
                                       {"robot.settle_time=10", "robot.latency.command=0", "robot.friction.side=arm"});
  RobotPlant plant(*ex.model, ex.plant, ex.sensing, ex.robot);
  plant.reset(ex.run.q0, VecX::Zero(ex.model->n), 1);
  const WinchDrives* drives = plant.drives();
  ASSERT_NE(drives, nullptr);
  const double r = ex.robot.winch.drive.drumRadius;
  EXPECT_GT(plant.tensions().maxCoeff(), 5.0);  // the arm's weight is carried
  for (int i = 0; i < ex.model->m; ++i) {
    EXPECT_NEAR(drives->tau[i], r * plant.tensions()[i], 1e-3 * r * plant.tensions()[i] + 1e-5) << "cable " << i;
    EXPECT_NEAR(plant.winchLengths()[i], plant.cableLengths()[i], 1e-7) << "cable " << i;
  }
  EXPECT_LT(plant.qdot().norm(), 1e-4);
}

TEST(WinchDrives, CurrentLimitMakesTheDriveYield) {
  // Commanded 1 cm short of where the arm hangs (200 N of stretch if the drums held): the torque
  // stays within K_t I_max G eta, and the tension it can hold at rest with it is that over r.
  const Experiment ex = loadExperiment(paths::sourceDir() + kDrives, {"robot.latency.command=0"});
  RobotPlant plant(*ex.model, ex.plant, ex.sensing, ex.robot);
  plant.reset(ex.run.q0, VecX::Zero(ex.model->n), 1);
  Command c(*ex.model);
  c.lengths = plant.cableLengths().array() - 0.01;
  c.period = 0.0;
  plant.command(c, plant.time());
  const double tauMax = ex.robot.winch.drive.torqueMax(), r = ex.robot.winch.drive.drumRadius;
  double highest = 0.0;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_TRUE(plant.tick());
    EXPECT_LE(plant.drives()->tau.cwiseAbs().maxCoeff(), tauMax * (1 + 1e-12));
    highest = std::max(highest, plant.drives()->tau.cwiseAbs().maxCoeff());
  }
  EXPECT_NEAR(highest, tauMax, 1e-9);  // the limit is reached
  // Settled against the limit (friction then holds up to tau_c more): T r within tau_max +- tau_c.
  for (int i = 0; i < ex.model->m; ++i)
    EXPECT_LE(std::abs(plant.tensions()[i] * r - plant.drives()->tau[i]), ex.robot.winch.drive.coulomb + 1e-3) << i;
}

namespace {
void expectReachesTheEncoders(const Effect& e) {
  const Spread without = overSeeds(helix(kDrives, e.without)), with = overSeeds(helix(kDrives, e.with));
  report(e.name, without, with);
  EXPECT_TRUE(separated(without, with)) << e.name;
}
}  // namespace

// Measured (2026-12-21, 20 kHz): 23.642 um [23.628, 23.662] over seeds 1-4, 23.930 [23.891, 23.976] heavy.
TEST(WinchDrives, AHeavierArmReachesTheWinchEncoders) { expectReachesTheEncoders(effects()[0]); }

// Measured (2026-12-21, 20 kHz): with 10 kN/m 23.157 um [23.144, 23.185], against 23.642.
TEST(WinchDrives, SofterCablesReachTheWinchEncoders) { expectReachesTheEncoders(effects()[2]); }

// The file's routing friction sits in the pulleys between drum and attachment (friction.side
// drum): the drum pulls T + F reeling in. With it at the arm instead (side arm, the first slice's
// model) the drums felt it only through the tensions and the ranges overlapped (friction off
// 28.877 um [28.868, 28.882], on 28.885 [28.876, 28.892], 2026-12-20): this test failed, and was
// disabled. Now (2026-12-21, 20 kHz): off 23.384 um [23.361, 23.405], on 23.642 [23.628, 23.662].
TEST(WinchDrives, RoutingFrictionReachesTheWinchEncoders) { expectReachesTheEncoders(effects()[1]); }

// The same run on the first-order winch (bmarm_helix.yaml): its encoders see only the commands,
// and the commands only the encoders, so the closed loop cannot tell the arm's effects apart: the
// winch tracking error is the same with and without, to round-off, on one seed (the assertion
// above needs four seeds' spread; this one needs none, and a leak of any effect into the winch
// would fail it). One seed's pair of runs, not four: the three took 362 s in one sanitized test.
namespace {
void expectBlind(const Effect& e) {
  const double without = trackingError(helix(kFirstOrder, e.without), 1),
               with = trackingError(helix(kFirstOrder, e.with), 1);
  std::printf("%s: without %.6f um, with %.6f um\n", e.name, without * 1e6, with * 1e6);
  EXPECT_NEAR(with, without, 1e-9 * without) << e.name;
}
}  // namespace
TEST(WinchDrives, FirstOrderWinchIsBlindToAHeavierArm) { expectBlind(effects()[0]); }
TEST(WinchDrives, FirstOrderWinchIsBlindToRoutingFriction) { expectBlind(effects()[1]); }
TEST(WinchDrives, FirstOrderWinchIsBlindToSofterCables) { expectBlind(effects()[2]); }

namespace {
// A closed-loop run of the helix that keeps each command with the robot's time it was sent at
// and the true joint positions after every tick.
class RecordingRobot : public SimulatedRobot {
 public:
  using SimulatedRobot::SimulatedRobot;
  SendStatus send(const Command& c) noexcept override {
    commands.emplace_back(plant().time(), c);
    return SimulatedRobot::send(c);
  }
  void advanceTo(Seconds now) noexcept override {
    const double dt = plant().tickPeriod();
    while (cursor_ + dt <= now + 1e-6 * dt) {
      cursor_ += dt;
      SimulatedRobot::advanceTo(cursor_);
      q.push_back(plant().q());
    }
  }
  std::vector<std::pair<Seconds, Command>> commands;
  std::vector<VecX> q;

 private:
  double cursor_ = 0.0;
};

struct Recording {
  std::vector<std::pair<Seconds, Command>> commands;
  std::vector<VecX> q;
};

Recording recordHelix(const Experiment& ex, std::uint64_t seed) {
  RecordingRobot robot(*ex.model, ex.plant, ex.sensing, ex.robot);
  runUnpaced(ex, robot, seed);
  return {std::move(robot.commands), std::move(robot.q)};
}

// The robot at physics rate `hz`, open loop: the recorded commands at their times, the true
// joint positions after every tick.
std::vector<VecX> replay(std::vector<std::string> overrides, double hz,
                         const std::vector<std::pair<Seconds, Command>>& commands, std::size_t ticks, std::uint64_t seed) {
  overrides.push_back("robot.physics_rate=" + std::to_string(hz));
  const Experiment ex = loadExperiment(paths::sourceDir() + kDrives, overrides);
  RobotPlant plant(*ex.model, ex.plant, ex.sensing, ex.robot);
  plant.reset(ex.run.q0, VecX::Zero(ex.model->n), seed);
  std::vector<VecX> q;
  std::size_t next = 0;
  for (std::size_t k = 0; k < ticks; ++k) {
    while (next < commands.size() && commands[next].first <= plant.time() + 1e-9)
      plant.command(commands[next++].second, plant.time());
    EXPECT_TRUE(plant.tick());
    q.push_back(plant.q());
  }
  return q;
}

// The largest difference in joint positions between two runs, tick by tick (rad).
double largestDifference(const std::vector<VecX>& a, const std::vector<VecX>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) d = std::max(d, (a[k] - b[k]).cwiseAbs().maxCoeff());
  return d;
}
}  // namespace

TEST(WinchDrives, ResultsConvergeAsThePhysicsRateRises) {
  // The closed loop amplifies any difference to the size of the sensor noise's (an encoder count
  // flips, the controller answers): P_E at 10 kHz against 20 kHz moved 3.8e-5, the seeds' spread
  // is 5.4e-5 (and 3.7e-5 against 3.2e-5 at 20 kHz against 40). So the integration is compared
  // open loop: the commands of a closed-loop run at the default rate R, replayed into the robot
  // at R and 2R. The noise floor is what the sensor seeds do to the closed loop's true joint
  // positions at R (the closest two of seeds 1-4). Replayed at R the run is reproduced exactly;
  // at 2R the joints differ by less than the floor (measured 8.2e-5 rad against 5.2e-3 rad).
  const double R = RobotSettings{}.physicsRate;
  const Experiment ex = loadExperiment(paths::sourceDir() + kDrives, {"duration=2.5"});
  std::vector<Recording> runs;
  for (int seed = 1; seed <= 4; ++seed) runs.push_back(recordHelix(ex, seed));
  double floor = 1e300;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) floor = std::min(floor, largestDifference(runs[i].q, runs[j].q));
  const std::size_t ticks = runs[0].q.size();
  const std::vector<VecX> atR = replay({"duration=2.5"}, R, runs[0].commands, ticks, 1),
                          at2R = replay({"duration=2.5"}, 2 * R, runs[0].commands, ticks, 1);
  const double same = largestDifference(runs[0].q, atR), moved = largestDifference(atR, at2R);
  std::printf("largest joint difference: R = %.0f Hz replayed %.3e rad, R against 2R %.3e rad; seeds' floor %.3e rad\n",
              R, same, moved, floor);
  EXPECT_GT(ticks, 2400u);  // 2.5 s of 1 kHz ticks (the run stops its last period short)
  EXPECT_EQ(same, 0.0);
  EXPECT_LT(moved, floor);
}

TEST(WinchDrives, PhysicsRateIsCheckedAtLoad) {
  // Not a whole multiple of the robot's 1 kHz, or too slow for the file's cables and drives.
  auto refused = [](const std::string& override, const std::string& says) {
    const Experiment ex = loadExperiment(paths::sourceDir() + kDrives, {override});
    try {
      RobotPlant plant(*ex.model, ex.plant, ex.sensing, ex.robot);
      plant.reset(ex.run.q0, VecX::Zero(ex.model->n), 1);
      ADD_FAILURE() << override << " was accepted";
    } catch (const ConfigError& error) {
      EXPECT_NE(std::string(error.what()).find(says), std::string::npos) << error.what();
    }
  };
  refused("robot.physics_rate=2500", "whole multiple");
  refused("robot.physics_rate=1000", "stable integration");
}

TEST(WinchDrives, PeriodInterpolationTakesTheWholeCommandPeriod) {
  // A command that arrives late (its target time 4 ms on): with period, the driver's reference
  // moves linearly from the previous target over the command's 10 ms, as a CSP drive; with
  // target_time it reaches the lengths at the target time and holds them.
  for (const char* how : {"period", "target_time"}) {
    const Experiment ex = loadExperiment(paths::sourceDir() + kDrives,
                                         {"robot.latency.command=0", std::string("robot.winch.interpolation=") + how});
    RobotPlant plant(*ex.model, ex.plant, ex.sensing, ex.robot);
    plant.reset(ex.run.q0, VecX::Zero(ex.model->n), 1);
    const VecX from = plant.cableLengths();
    Command c(*ex.model);
    c.lengths = from.array() - 1e-3;
    c.period = 0.01;
    c.targetTime = plant.time() + 0.004;
    plant.command(c, plant.time());
    const bool period = std::string(how) == "period";
    for (int k = 1; k <= 12; ++k) {
      ASSERT_TRUE(plant.tick());
      const double done = period ? std::min(k / 10.0, 1.0) : std::min(k / 4.0, 1.0);
      EXPECT_NEAR((from - plant.cableLengths()).maxCoeff(), 1e-3 * done, 1e-12) << how << ", tick " << k;
    }
  }
}

TEST(WinchDrives, TicksAllocateNothing) {
  // The real-time path: commands in, ticks with the drums integrated, samples out (the file's
  // latencies on, so the delay lines are exercised too).
  const Experiment ex = loadExperiment(paths::sourceDir() + kDrives, {"robot.settle_time=0.1"});
  RobotPlant plant(*ex.model, ex.plant, ex.sensing, ex.robot);
  plant.reset(ex.run.q0, VecX::Zero(ex.model->n), 1);
  Command c(*ex.model);
  Feedback fb(*ex.model);
  const VecX l0 = plant.cableLengths();
  c.period = 0.01;
  std::size_t commands = 0, ticks = 0, samples = 0;
  for (int k = 0; k < 200; ++k) {
    c.lengths = l0.array() - 1e-5 * (k % 10);
    std::size_t before = test::allocationCount();
    if (k % 10 == 0) plant.command(c, plant.time());
    commands += test::allocationCount() - before;
    before = test::allocationCount();
    const bool ok = plant.tick();
    ticks += test::allocationCount() - before;
    before = test::allocationCount();
    plant.sample(fb);
    samples += test::allocationCount() - before;
    EXPECT_TRUE(ok);
  }
  EXPECT_EQ(commands, 0u);
  EXPECT_EQ(ticks, 0u);
  EXPECT_EQ(samples, 0u);
}

TEST(WinchDrives, DriveKeysAreReadAndChecked) {
  const Experiment ex = loadExperiment(paths::sourceDir() + kDrives);
  EXPECT_TRUE(ex.robot.winch.drive.enabled);
  EXPECT_DOUBLE_EQ(ex.robot.winch.drive.gearRatio, 33.0);
  // J = 1.1e-6 * 33^2 + 2e-6; tau_max = 0.0234 * 2 * 33 * 0.75.
  EXPECT_NEAR(ex.robot.winch.drive.inertia(), 1.2e-3, 1e-6);
  EXPECT_NEAR(ex.robot.winch.drive.torqueMax(), 1.1583, 1e-4);
  // Without the key: the first-order winch, as before.
  EXPECT_FALSE(loadExperiment(paths::sourceDir() + kFirstOrder).robot.winch.drive.enabled);
  auto refused = [&](const std::string& file, const std::string& override, const std::string& says) {
    try {
      loadExperiment(paths::sourceDir() + file, {override});
      ADD_FAILURE() << override << " was accepted";
    } catch (const ConfigError& error) {
      EXPECT_NE(std::string(error.what()).find(says), std::string::npos) << error.what();
    }
  };
  refused(kDrives, "robot.winch.drive.gear_ratoi=10", "gear_ratoi");
  refused(kDrives, "robot.winch.drive.current_max=lots", "current_max");
  refused(kDrives, "robot.winch.drive.efficiency=1.5", "efficiency");
  refused(kDrives, "robot.winch.drive=3", "mapping");
  refused(kDrives, "robot.winch.tension_max=120", "tension_max");
}
