#pragma once
// `trispace run ... --trials N [--learn] [--resume DIR]`: the trial session behind run's options.
#include <string>

#include "trispace/experiment/experiment.hpp"
#include "trispace/online/trials.hpp"

namespace trispace::cli {

struct TrialCliOptions {
  int trials = 0;
  bool learn = false;
  std::string resume;  // DIR to continue
  double returnTime = 3.0, settleTime = 1.0;
  bool quiet = false;
};

// Runs the session, writing DIR/trials.csv, DIR/learn.json and DIR/trial_NNN/log.csv; returns the
// exit code (0: every trial done; 4: interrupted, resume with --resume DIR).
int runTrials(const Experiment& experiment, Robot& robot, const OnlineSettings& settings,
              const TrialCliOptions& options, const std::string& directory, const std::string& robotKind);

}  // namespace trispace::cli
