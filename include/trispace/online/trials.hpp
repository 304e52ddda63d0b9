#pragma once
// Trials online (paper Section IX-B): the experiment's trajectory run again and again on a robot,
// the robot brought to its start before every trial by a smooth joint-space move sent through
// the Robot seam (so it works the same over ROS), each trial scored by the performance function
// of Section VI, and, when learning, theta updated between trials by the experiment's search
// (optimiseTheta; each theta it asks for is one online trial, one after the other). The online
// area sits above learning: it uses the search, learning knows nothing of robots.
//
// A session can resume: the trials already done are given back (read from DIR/trials.csv); the
// search is deterministic given its evaluations, so it asks for the same thetas again and is
// answered from the record until the record runs out, then the robot runs the rest.

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "trispace/learning/learning.hpp"
#include "trispace/online/online_runner.hpp"

namespace trispace {

struct TrialSettings {
  int trials = 1;                // trials to run in all (with those resumed)
  bool learn = false;            // update theta between trials (else every trial uses theta0)
  double returnDuration = 3.0;   // s: the joint-space move back to the start
  double settleDuration = 1.0;   // s: holding at the start before the next trial
};

inline constexpr double kTrialNaN = std::numeric_limits<double>::quiet_NaN();

// One trial, as trials.csv keeps it.
struct TrialRecord {
  int index = 0;       // 0-based
  int iteration = 0;   // the search's iteration that asked for it (0 without learning)
  VecX theta;
  bool success = false;
  std::string failureReason;
  double PE = 0, PC = 0, PD = 0;
  int steps = 0, plannedSteps = 0;
  double maxErrorNorm = 0;          // m (or the space's units): max_k ||e_k||
  double minCableForce = 0, maxCableForce = 0;  // N: over the trial's commands a*
  double rmseNorm = 0;              // ||rmse||
  double stepMeanUs = 0, stepP99Us = 0, stepMaxUs = 0;
  double P = 0;                     // eq (43) under the running-best normalisers after it (not in trials.csv)
  double scoreTimeUs = 0;           // the time to evaluate P from the finished trial
  double wallTimeS = 0;             // the trial's loop
  double returnErrorNorm = 0;       // rad: ||q_est - q0|| after the return move (NaN on the first)
  // Reference learning (learning.reference; empty/NaN without it; not in trials.csv).
  MatX correction;                  // r x planned steps: the u added to x_d in this trial
  double correctionMax = 0;         // max |u| over rows and samples
  double learnedPE = kTrialNaN;     // ||E||_F of the error learned from (estimate or mocap), not the truth
  double contraction = kTrialNaN;   // the largest estimated |Q (1 - L P)| over rows and the band, from the trial pairs so far
  VecX contractionPerRow;           // per operational row
  double contractionBandHz = kTrialNaN;
  // The run's own P_E (truth on the simulated robot, else the estimate) when P_E above is the
  // motion capture's (learning.tracking_error: mocap); NaN otherwise. Not in trials.csv.
  double runPE = kTrialNaN;
  // Whether the machine kept up (the trial's loop and feedback statistics; not in trials.csv, so a
  // resumed trial has zeros): periods late or lost, wake-up jitter, the feedback's age, refusals.
  int deadlineMisses = 0, overruns = 0, skippedPeriods = 0, staleEvents = 0;
  double jitterP99Us = 0, jitterMaxUs = 0, feedbackAgeMaxUs = 0;
  long long feedbackSamples = 0, feedbackRejected = 0, mocapFused = 0, logDropped = 0;
};

struct TrialSessionResult {
  std::vector<TrialRecord> trials;
  bool learned = false;
  // P of every trial, theta*, P0, P*: the search's result when learned, else scoreTrials.
  LearningResult scores;
  OnlineResult firstOnline;       // the loop and feedback statistics of the first trial run here
  // The session stopped before its end: feedback lost, or a stop requested (SIGINT, SIGTERM).
  // The trials finished so far are in `trials`; --resume continues from there.
  bool interrupted = false;
  std::string interruption;
};

struct TrialCallbacks {
  // After each trial (resumed ones are not repeated): the trials so far and their scores.
  std::function<void(const std::vector<TrialRecord>&, const LearningResult&)> afterTrial;
  // A trial's step recorder (a log file), or nullptr; called before the trial starts.
  std::function<RunRecorder*(int index)> recorderFor;
  std::function<void(int index)> trialDone;  // after its recorder's end()
};

// An Evaluation (the search's view) of a trial.
Evaluation trialEvaluation(const TrialRecord& trial);

// The trials scored without a search (scoreEvaluations): their P under the running-best
// normalisers of them all, the best after every swarm iteration's worth of trials.
LearningResult scoreTrials(const std::vector<TrialRecord>& trials, const LearningSettings& learning,
                           const VecX& theta0);

// Runs the session on `robot`, wherever it is (every trial begins with the move to the start).
// With learning.reference enabled, each successful trial's error (x_d minus the pose the
// controller knows: forward kinematics of its estimate, or the motion capture) updates the
// reference correction of the next (learning/reference_learning.hpp); a failed trial leaves it.
// Such a session does not resume (ConfigError: the correction is not in trials.csv).
// Throws ConfigError when a resumed record does not match the experiment (a different theta
// asked for).
TrialSessionResult runTrialSession(const RunSetup& setup, const LearningSettings& learning, Robot& robot,
                                   const OnlineSettings& online, const TrialSettings& settings,
                                   const std::vector<TrialRecord>& previous, const TrialCallbacks& callbacks = {});

// How a move back to the start ended.
struct ReturnMove {
  double errorNorm = std::numeric_limits<double>::quiet_NaN();  // |estimate - q| at the end; NaN: abandoned
  std::string abandoned;  // why it was abandoned (empty: it was not)
  double time = 0.0;      // s into the move when it ended
  bool done() const { return abandoned.empty(); }
};

// Moves the robot from where its feedback says it is to q over `duration` (a minimum-jerk
// joint-space path, as cable-length commands at the control rate), then holds for `settle`. A
// force-controlled robot (setup.plant.mode Force) is driven along the same path by joint-space
// computed torque (the joint baseline's gains, control.computed_torque.joint_kp / joint_kd) and
// the least-squares actuation within the bounds, from the feedback's forward kinematics.
// Abandoned, after sending a hold three times, when the feedback is lost (no valid sample for the
// watchdog's limit), the start's forward kinematics does not converge, a command is not taken or
// a stop is requested.
ReturnMove returnToStart(const RunSetup& setup, Robot& robot, const OnlineSettings& online, const VecX& q,
                         double duration, double settle);

}  // namespace trispace
