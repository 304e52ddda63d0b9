#pragma once
// Writing `trispace excite`'s experiment (docs/calibration.md, "Excitation trajectory").

#include <string>

#include "trispace/trajectory/fourier.hpp"

namespace trispace {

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
