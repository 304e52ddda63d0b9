#pragma once
// Experiment files (YAML; docs/experiment-format.md). Errors name the file, line and key; an
// override given as "key.path=value" (the CLI's --set) is applied before reading and named in
// any error it causes.

#include <string>
#include <vector>

#include "trispace/experiment/experiment.hpp"

namespace trispace {

// Reads an experiment; relative paths inside it (the model, a CASPR trajectory file) are taken
// from the file's directory. overrides: "control.alpha=1e-5", "initial_state.q=[0.1, 0, 0, 0]",
// "trajectory.points[2]=[0, 0.6, 0]".
Experiment loadExperiment(const std::string& path, const std::vector<std::string>& overrides = {});

// The same from text; baseDirectory resolves relative paths.
Experiment parseExperiment(const std::string& text, const std::string& sourceName, const std::string& baseDirectory,
                           const std::vector<std::string>& overrides = {});

// An experiment's `control` section on its own, for a controller built without an experiment
// (the Python API): the same keys, checks and located messages as inside an experiment file.
struct ControlSection {
  ControllerSettings settings;
  VecX theta0;               // from alpha, beta and d
  double frequency = 100.0;  // Hz
};
// text: a YAML mapping of control keys (empty text: every default).
ControlSection parseControlSection(const std::string& text, const std::string& sourceName, const Model& model);

}  // namespace trispace
