#pragma once
// What a learning run writes: DIR/learn.json, DIR/iterations.csv (one row per evaluation), and the
// runs before learning (theta0) and with theta* in DIR/before and DIR/after (log.csv and
// summary.json each). Format: docs/experiment-format.md.

#include <string>

#include "trispace/experiment/experiment.hpp"
#include "trispace/io/json.hpp"
#include "trispace/learning/learning.hpp"

namespace trispace {

struct LearnOutputs {
  LearningResult learning;
  RunResult before, after;  // full runs with theta0 and theta*, on the experiment's own noise seed
  bool learned = true;      // false: `before` only (runWithoutLearning); `after` and the search are empty
};

// The theta0 run alone, with its full log, for a study row that does not learn.
LearnOutputs runWithoutLearning(const Experiment& experiment);

// Throws ConfigError when the two full logs of learnAndCompare would not fit in the memory the
// machine has (sim/memory.hpp): checked before learning starts, not after hours of it.
void requireMemoryToLearn(const Experiment& experiment);

// Learns theta (each batch spread over processes by `sharing`, when given), then runs theta0 and
// theta* again with full logs (requireMemoryToLearn first).
LearnOutputs learnAndCompare(const Experiment& experiment, int jobs, const LearningCallback& progress = {},
                             EvaluationSharing* sharing = nullptr);

nlohmann::json learnSummary(const Experiment& experiment, const LearnOutputs& outputs);

void writeLearnOutputs(const std::string& directory, const Experiment& experiment, const LearnOutputs& outputs);

}  // namespace trispace
