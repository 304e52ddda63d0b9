#pragma once
// Kinematic calibration (docs/calibration.md): from samples of measured cable lengths (and,
// when there is one, motion capture of the operational pose), estimate each cable attachment
// point (base and link side) and each cable's length (homing) offset, jointly with the joint
// state q_k of every sample, by robust (Huber) Levenberg-Marquardt with the q_k eliminated by the
// Schur complement. Identifiability first: the SVD of the reduced (q-eliminated) information
// matrix at the prior says which parameter directions the data fix; the others are held at the
// prior and reported, never fitted.

#include <optional>
#include <string>
#include <vector>

#include "trispace/model/model.hpp"

namespace trispace {

struct CalibrationSamples {
  MatX lengths;     // N x m: measured cable lengths, m
  MatX mocap;       // N x r: motion capture of x (0 columns: none)
  MatX qInitial;    // N x n: a first guess of q (the controller's estimate)
  MatX tensions;    // N x m: measured tensions, N (0 columns: none); a slack cable's length is not used
  std::vector<std::string> sources;  // per sample: "file:line", for messages
};

struct CalibrationSettings {
  bool attachments = true;     // estimate the attachment points (base and link side)
  bool lengthOffsets = true;   // estimate one length offset per cable (measured = l(q) - offset)
  bool useMocap = true;        // use the mocap columns when there are some
  double minTension = 1.0;
  // m: the sensors' noise (standard deviation), for the weights; 0: estimated from the residuals
  // (then biased low, since each sample's q absorbs some of it).
  double lengthStd = 0.0, mocapStd = 0.0;     // N: with tensions, a cable below this is slack and its length unused
  double huber = 3.0;          // Huber threshold, in residual standard deviations
  // A direction is held (unidentifiable) when its singular value is below relativeRank times the
  // largest, or when the data would fix it no better than maxSigma (m).
  double relativeRank = 1e-7;
  double maxSigma = 5e-4;
  // m: how far the robot as built may be from the model, per attachment coordinate and per length
  // offset (one standard deviation: the build and homing tolerance). The held directions keep
  // this uncertainty, and it reaches the identified ones at second order; the covariance takes
  // it in by drawing it (considerDraws refits from the solution, seeded; docs/calibration.md).
  // 0: the held directions are taken as exact, and the covariance is the noise's alone.
  // The homing tolerance, when not given, is the build tolerance.
  double attachmentTolerance = 0.0;
  std::optional<double> offsetTolerance;
  int considerDraws = 30;
  unsigned considerSeed = 1;
  int maxIterations = 50;
  double tolerance = 1e-10;    // relative change of the cost that ends the iterations
};

struct CalibrationParameter {
  std::string name;            // "cable1.attachment0.x", "cable1.length_offset"
  int cable = 0, attachment = -1, axis = -1;  // attachment -1: the length offset
  double prior = 0.0, estimate = 0.0, sigma = 0.0;
  double noiseSigma = 0.0;     // the noise's part of sigma alone (sigma also holds the build tolerance's, when given)
  bool identifiable = false;   // the parameter alone lies in the identified subspace
};

struct CalibrationDirection {  // a held (unidentifiable) combination of parameters
  double singularValue = 0.0;  // relative to the largest
  double sigma = 0.0;          // m: how well the data would fix it (inf: not at all)
  VecX vector;                 // unit, over the parameters
};

struct CalibrationResult {
  std::vector<CalibrationParameter> parameters;
  std::vector<CalibrationDirection> held;
  MatX identified;             // P x k: orthonormal basis of the fitted subspace
  // P x P: the noise's (s^2 V (V^T S V)^-1 V^T), plus the build tolerance's through the held
  // directions (along them and, at second order, in V), when the settings give one.
  MatX covariance;
  MatX noiseCovariance;        // P x P: the noise's part alone
  VecX lengthRms, mocapRms;    // residuals per cable and per mocap coordinate, m (after the fit)
  VecX lengthRmsBefore, mocapRmsBefore;  // at the prior, with q fitted to it
  double lengthSigma = 0.0, mocapSigma = 0.0;  // the residual standard deviations the fit found
  int samples = 0, iterations = 0;
  double varianceFactor = 1.0; // s^2: the whitened residuals' variance at the end (about 1 when the noise model holds)
  int slackLengths = 0;        // length readings left out because their cable was slack
  bool converged = false;
  MatX q;                      // N x n: the fitted joint states
  Model model;                 // the corrected model (attachments moved)
};

// Throws ConfigError naming the problem: too few samples for the parameters, no excitation.
CalibrationResult calibrate(const Model& model, const CalibrationSamples& samples, const CalibrationSettings& settings);

}  // namespace trispace
