#pragma once
// Writing `trispace excite`'s experiment (docs/calibration.md, "Excitation trajectory").

#include <string>

#include "trispace/experiment/experiment.hpp"
#include "trispace/learning/excitation.hpp"
#include "trispace/trajectory/fourier.hpp"

namespace trispace {

// `trispace excite`'s design for an experiment, as the CLI and the Python API make it.
struct ExcitationDesign {
  ExcitationSettings settings;  // as searched: the experiment's start, the method and iterations
  std::string method;           // pattern_search or pso
  int periods = 1;
  double checkStep = 1e-3;      // s: the grid the limits are checked on
  ExcitationResult result;
  ExcitationCheck check;        // of the series over `periods` periods on the check grid
  double seconds = 0.0;         // the search's wall time
};

// Designs the excitation for the experiment's model from its initial state (designExcitation),
// then checks it on the grid (checkExcitation). Throws ConfigError on a method other than
// pattern_search or pso, and on settings designExcitation refuses; not when the search ends on a
// violation (result.feasible is false: requireFeasible says so).
ExcitationDesign designExcitationFor(const Experiment& experiment, ExcitationSettings settings,
                                     const std::string& method, int iterations, int periods, double checkStep = 1e-3);

// The two lines `excite` prints: the condition numbers, the search, and the limits on the grid.
std::string excitationSummary(const Model& model, const ExcitationDesign& design);

// Throws ConfigError when the search found nothing within the limits, saying what to try.
void requireFeasible(const ExcitationDesign& design);

// Writes the experiment at experimentPath with the design as its trajectory (writeExcitationExperiment),
// its header naming the command's options and the summary. Throws as requireFeasible does first.
void writeExcitationDesign(const std::string& experimentPath, const Model& model, const ExcitationDesign& design,
                           const std::string& outputPath);

// The experiment file at experimentPath with its trajectory replaced by the joint Fourier series
// (type joint_fourier, over `periods` periods) and its initial state set to the series' start,
// at rest; a relative model path is rewritten relative to outputPath's directory. `header` goes
// first, as comment lines. Writes outputPath; throws ConfigError when either file cannot be read
// or written.
void writeExcitationExperiment(const std::string& experimentPath, const FourierCoefficients& coefficients, int periods,
                               const std::string& outputPath, const std::string& header);

// The joint Fourier series of an experiment whose trajectory is a joint_fourier (the joint
// trajectory the operational reference maps; the experiment is read and checked whole). Throws
// ConfigError naming the file and line when it is not.
JointFourier loadJointFourier(const std::string& experimentPath);

}  // namespace trispace
