#pragma once
// What a trial session writes (`trispace run --trials N [--learn]`, docs/trials.md): DIR/trials.csv,
// one row per finished trial, appended as each ends, and DIR/learn.json (learn's keys plus
// `trials`), rewritten after every trial; --resume DIR reads trials.csv back.

#include <string>
#include <vector>

#include "trispace/experiment/experiment.hpp"
#include "trispace/io/json.hpp"
#include "trispace/online/trials.hpp"

namespace trispace {

// The header line of trials.csv for a model with n joints.
std::string trialsCsvHeader(int thetaSize);
std::string trialsCsvRow(const TrialRecord& trial);
// Reads DIR/trials.csv (empty when it does not exist). Throws ConfigError (file, line) when malformed.
std::vector<TrialRecord> readTrialsCsv(const std::string& path);

// learn.json of a session: learn's keys from the trials' scores (scoreTrials while it runs; the
// search's own result once it has finished) plus `trials` (one object per trial).
nlohmann::json trialSessionJson(const Experiment& experiment, const std::vector<TrialRecord>& trials,
                                const LearningResult& scores, bool finished, bool learning);

}  // namespace trispace
