// Trial sessions (online/trials.hpp): the return move brings the robot back to where a fresh one
// starts, and a resumed session asks for and gets what an uninterrupted one does.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "trispace/io/experiment_io.hpp"
#include "trispace/io/trials_io.hpp"
#include "trispace/robots/sim/sim_robot.hpp"
#include "trispace/online/trials.hpp"

using namespace trispace;

namespace {

// Table I row 3, shortened, without sensor noise: every trial on the ideal robot is deterministic.
Experiment shortStar(std::vector<std::string> extra = {}) {
  std::vector<std::string> o = {"duration=1.5", "sensing.length_noise_std=0"};
  o.insert(o.end(), extra.begin(), extra.end());
  return loadExperiment(paths::sourceDir() + "/experiments/bmarm_star_row3.yaml", o);
}

std::unique_ptr<SimulatedRobot> robotFor(const Experiment& ex) {
  auto r = std::make_unique<SimulatedRobot>(*ex.model, ex.plant, ex.sensing, ex.robot);
  r->reset(ex.run.q0, VecX::Zero(ex.model->n), ex.seed);
  return r;
}

OnlineSettings fast(SimulatedRobot& robot) {
  OnlineSettings s;
  s.realtime = false;
  s.simulation = &robot;
  return s;
}

// The simulated robot seen through a seam that can fall silent.
class Unreliable : public Robot {
 public:
  explicit Unreliable(SimulatedRobot& inner) : inner_(inner) {}
  bool next(Feedback& out) noexcept override {
    if (silentAfter_ >= 0 && samples_ >= silentAfter_) return false;
    if (!inner_.next(out)) return false;
    ++samples_;
    return true;
  }
  SendStatus send(const Command& c) noexcept override {
    lastHold_ = c.hold;
    ++sent_;
    const SendStatus status = inner_.send(c);
    return disconnectAfter_ >= 0 && sent_ > disconnectAfter_ ? SendStatus::Disconnected : status;
  }
  void setClockOrigin(Seconds origin) noexcept override { inner_.setClockOrigin(origin); }
  SimulatedRobot& inner_;
  int silentAfter_ = -1, disconnectAfter_ = -1, samples_ = 0, sent_ = 0;
  bool lastHold_ = false;
};

}  // namespace

TEST(Trials, AReturnMoveAbandonedWhenTheRobotFallsSilentEndsInAHold) {
  const Experiment ex = shortStar();
  auto inner = robotFor(ex);
  Unreliable robot(*inner);
  robot.silentAfter_ = 50;  // half a second into a 1 s move
  const ReturnMove back = returnToStart(ex, robot, fast(*inner), ex.run.q0, 1.0, 0.1);
  EXPECT_FALSE(back.done());
  EXPECT_TRUE(std::isnan(back.errorNorm));
  EXPECT_EQ(back.abandoned.rfind("no valid feedback for", 0), 0u) << back.abandoned;
  EXPECT_TRUE(robot.lastHold_);
  EXPECT_LT(robot.sent_, 60);  // stopped within the watchdog's limit, not at the move's end
}

namespace {
// Three trials of the short star, each after a 0.5 s move back and a 0.1 s settle (61 commands),
// on a robot that stops taking commands after `disconnectAfter` of them.
struct DisconnectedSession {
  TrialSessionResult result;
  int sent = 0;
  bool lastHold = false;
};
DisconnectedSession sessionDisconnectedAfter(int disconnectAfter) {
  const Experiment ex = shortStar();
  auto inner = robotFor(ex);
  Unreliable robot(*inner);
  robot.disconnectAfter_ = disconnectAfter;
  TrialSettings ts;
  ts.trials = 3;
  ts.returnDuration = 0.5;
  ts.settleDuration = 0.1;
  DisconnectedSession out;
  out.result = runTrialSession(ex, ex.learning, robot, fast(*inner), ts, {});
  out.sent = robot.sent_;
  out.lastHold = robot.lastHold_;
  return out;
}
}  // namespace

// A robot that fails during a trial (here it stops taking commands) ends the session there: the
// trial is not scored as the parameters' failure, and a resumed session runs it again.
TEST(Trials, ARobotThatFailsDuringATrialInterruptsTheSessionInsteadOfScoringIt) {
  // Trial 0 is 61 + 150 commands; trial 1's run starts after its own 61.
  const DisconnectedSession s = sessionDisconnectedAfter(61 + 150 + 61 + 50);
  const TrialSessionResult& r = s.result;
  EXPECT_TRUE(r.interrupted);
  EXPECT_NE(r.interruption.find("did not take the command"), std::string::npos) << r.interruption;
  ASSERT_EQ(r.trials.size(), 1u) << "the broken trial was scored";
  EXPECT_TRUE(r.trials[0].success);
  EXPECT_TRUE(s.lastHold);
}

// The robot dies during the move back to the start between two trials: the move is abandoned
// with a hold, and the session stops saying where and why.
TEST(Trials, ARobotThatDiesDuringTheReturnMoveBetweenTrialsStopsTheSession) {
  const DisconnectedSession s = sessionDisconnectedAfter(61 + 150 + 25);  // a quarter second into the second move
  const TrialSessionResult& r = s.result;
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.interruption.rfind("the move back to the start before trial 1 was abandoned", 0), 0u) << r.interruption;
  EXPECT_NE(r.interruption.find("did not take the command (disconnected)"), std::string::npos) << r.interruption;
  EXPECT_EQ(r.trials.size(), 1u);
  EXPECT_TRUE(s.lastHold);
  EXPECT_EQ(s.sent, 61 + 150 + 26 + 3) << "stopped at the first command not taken, then three holds";
}

TEST(Trials, ReturnMoveRestoresTheStartSoTheNextTrialRepeatsTheFirst) {
  const Experiment ex = shortStar();
  auto robot = robotFor(ex);
  TrialSettings ts;
  ts.trials = 3;
  ts.returnDuration = 2.0;
  ts.settleDuration = 0.2;
  const TrialSessionResult r = runTrialSession(ex, ex.learning, *robot, fast(*robot), ts, {});
  ASSERT_EQ(r.trials.size(), 3u);
  EXPECT_FALSE(r.interrupted);
  for (const auto& t : r.trials) EXPECT_TRUE(t.success) << t.failureReason;
  // The trial ends away from the start (the star's first segments), the move brings it back.
  for (int k = 1; k < 3; ++k) {
    EXPECT_LT(r.trials[k].returnErrorNorm, 1e-9);
    EXPECT_NEAR(r.trials[k].PE, r.trials[0].PE, 1e-9 * r.trials[0].PE);
    EXPECT_NEAR(r.trials[k].PC, r.trials[0].PC, 1e-9 * r.trials[0].PC);
  }
}

// A force-controlled robot (plant.mode: force) takes forces and efforts, not lengths: the move
// back tracks the joint path with computed torque. Started 5 cm and 0.1 rad away and moving, the
// arm ends at the start; commanded by lengths only, it would fall on its pretension.
TEST(Trials, ReturnMoveBringsAForceControlledRobotBackToTheStart) {
  const Experiment ex = shortStar({"plant.mode=force"});
  auto robot = robotFor(ex);
  VecX away = ex.run.q0;
  for (int i = 0; i < ex.model->n; ++i) away[i] += (i % 2 ? -0.05 : 0.05);
  robot->reset(away, VecX::Constant(ex.model->n, 0.02), ex.seed);
  const ReturnMove back = returnToStart(ex, *robot, fast(*robot), ex.run.q0, 1.0, 0.5);
  ASSERT_TRUE(back.done()) << back.abandoned;
  EXPECT_LT(back.errorNorm, 1e-3);
  VecX q(ex.model->n), qdot(ex.model->n);
  robot->groundTruth(q, qdot);
  EXPECT_LT((q - ex.run.q0).norm(), 1e-3) << "the true arm is elsewhere";
  EXPECT_LT(qdot.norm(), 1e-2) << "and still moving";
}

// Then a session runs there as in length mode: every trial begins alike.
TEST(Trials, ForceModeSessionRepeatsTheFirstTrial) {
  const Experiment ex = shortStar({"plant.mode=force"});
  auto robot = robotFor(ex);
  TrialSettings ts;
  ts.trials = 2;
  ts.returnDuration = 1.0;
  ts.settleDuration = 0.5;
  const TrialSessionResult r = runTrialSession(ex, ex.learning, *robot, fast(*robot), ts, {});
  ASSERT_FALSE(r.interrupted) << r.interruption;
  ASSERT_EQ(r.trials.size(), 2u);
  for (const auto& t : r.trials) EXPECT_TRUE(t.success) << t.failureReason;
  EXPECT_LT(r.trials[1].returnErrorNorm, 1e-3);
  EXPECT_NEAR(r.trials[1].PE, r.trials[0].PE, 0.02 * r.trials[0].PE);
}

TEST(Trials, LearningLowersPAndAResumedSessionContinuesTheSameSearch) {
  const Experiment ex = shortStar({"learning.method=pso", "learning.particles=3", "learning.iterations=2"});
  TrialSettings ts;
  ts.trials = 6;
  ts.learn = true;
  ts.returnDuration = 1.0;
  ts.settleDuration = 0.1;
  auto robot = robotFor(ex);
  const TrialSessionResult full = runTrialSession(ex, ex.learning, *robot, fast(*robot), ts, {});
  ASSERT_TRUE(full.learned);
  ASSERT_EQ(full.trials.size(), 6u);
  // The search moved: it asked for thetas other than theta0.
  int moved = 0;
  for (const auto& t : full.trials) moved += (t.theta - ex.theta0).norm() > 1e-9 ? 1 : 0;
  EXPECT_GT(moved, 0);
  // trials.csv round trip, then a new session (a new robot) from the first four.
  const std::string path = ::testing::TempDir() + "/trispace_trials.csv";
  {
    std::ofstream csv(path);
    csv << trialsCsvHeader(static_cast<int>(ex.theta0.size())) << "\n";
    for (int k = 0; k < 4; ++k) csv << trialsCsvRow(full.trials[k]) << "\n";
  }
  const std::vector<TrialRecord> previous = readTrialsCsv(path);
  ASSERT_EQ(previous.size(), 4u);
  auto fresh = robotFor(ex);
  const TrialSessionResult resumed = runTrialSession(ex, ex.learning, *fresh, fast(*fresh), ts, previous);
  ASSERT_EQ(resumed.trials.size(), 6u);
  for (int k = 4; k < 6; ++k) {
    EXPECT_LT((resumed.trials[k].theta - full.trials[k].theta).norm(), 1e-12) << k;
    EXPECT_NEAR(resumed.trials[k].PE, full.trials[k].PE, 1e-9 * full.trials[k].PE) << k;
  }
  EXPECT_NEAR(resumed.scores.PStar, full.scores.PStar, 1e-9 * full.scores.PStar);
  // A record that does not belong to this search is refused.
  std::vector<TrialRecord> wrong = previous;
  wrong[1].theta[0] += 0.5;
  auto other = robotFor(ex);
  EXPECT_THROW(runTrialSession(ex, ex.learning, *other, fast(*other), ts, wrong), ConfigError);
}
