#pragma once
// An experiment: what one run is (a RunSetup: the model, the initial state, the trajectory, the
// controller and its parameters, the plant and its sensing, a seed), with its name, the simulated
// robot behind the online seam, what the online loop accepts from a robot, and optionally how to
// learn theta. Read from YAML by io/experiment_io.hpp (format: docs/experiment-format.md), which
// works out its defaults once (resolveRunDefaults).
//
// The layers below take the parts they need: a Simulation or an OnlineRunner the RunSetup, the
// search its LearningSettings, the watchdog its WatchdogSettings, the simulated robot its
// RobotSettings.

#include <string>

#include "trispace/learning/learning.hpp"
#include "trispace/online/watchdog.hpp"
#include "trispace/robots/sim/settings.hpp"
#include "trispace/sim/simulation.hpp"

namespace trispace {

struct Experiment : RunSetup {
  std::string name;
  std::string description;
  std::string sourcePath;     // the file it was read from
  RobotSettings robot;        // the simulated robot behind the online seam (`robot:`)
  WatchdogSettings watchdog;  // `online:`
  bool hasLearning = false;
  LearningSettings learning;

  // A simulation object for this experiment (one per worker thread).
  Simulation makeSimulation() const { return Simulation(*this); }
};

// Learns theta for the experiment with its learning settings (learnTheta of learning/).
LearningResult learnTheta(const Experiment& experiment, int jobs, const LearningCallback& progress = {},
                          EvaluationSharing* sharing = nullptr);

}  // namespace trispace
