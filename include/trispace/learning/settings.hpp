#pragma once
// How theta is learned (paper Section VI): the experiment's `learning:` section
// (docs/experiment-format.md).

#include "trispace/model/model.hpp"

namespace trispace {

// Trial-to-trial learning of the operational reference (issue 26; docs/learning.md, "Reference
// learning"): u_{k+1} = Q (u_k + L e_k), the correction added to x_d(t) in trial k + 1, from trial
// k's error e_k = x_d - x as the controller knows x (its estimate, or the motion capture).
struct ReferenceLearningSettings {
  bool enabled = false;
  VecX gain;              // L per operational row (r); a scalar in the file applies to every row
  int lead = 0;           // samples: L e_k(t + lead Ts), a phase lead that offsets the loop's delay
  double qCutoffHz = 2.0; // Q: the zero-phase (forward-backward) 2nd-order Butterworth's cutoff
  enum class Source { Estimate, Mocap } source = Source::Estimate;
  // With theta learning: the correction carries on across theta changes (false), or restarts
  // from zero whenever theta changes (true).
  bool resetOnTheta = false;
};

struct LearningSettings {
  enum class Method { PatternSearch, ParticleSwarm } method = Method::PatternSearch;
  int iterations = 15;
  // Pattern search (Algorithm 1).
  double step = 1.0;       // delta_theta
  double minStep = 1e-3;   // stop when delta falls below
  double rhoIlc = 1.0;     // accept when P_i* <= rho_ILC P*
  // Particle swarm.
  int particles = 6;
  double inertia = 0.73, phiP = 1.5, phiG = 1.5;
  // The box Theta (n + 2 each; empty: d in [-5, 5], ln alpha and ln beta within +-5 of theta0).
  VecX thetaMin, thetaMax;
  // Performance function (eq 43).
  double rhoE = 1.0, rhoC = 1.0, rhoD = 1.0;
  enum class Normalisation { RunningBest, Separate, Initial } normalisation = Normalisation::RunningBest;
  // Sensor noise across evaluations: the same stream for every evaluation (common: P is then a
  // fixed function of theta, as Algorithm 1 assumes), one stream per iteration (the candidates of
  // an iteration are compared on the same noise, repetitions differ), or one per evaluation.
  // Streams are keyed by (seed, iteration or evaluation), never by the thread.
  enum class Noise { Common, PerIteration, PerEvaluation } noise = Noise::Common;
  ReferenceLearningSettings reference;  // `learning.reference`; off unless given
  // Where a trial session's P_E comes from (`learning.tracking_error`): the run's own error (the
  // simulated robot's true pose; over a real robot, the estimate from its encoders), or the motion
  // capture of the operational point (the last frame held), for a robot whose encoders do not see
  // all of its error. Only `trispace run --trials` uses it (offline learning scores the truth).
  enum class TrackingError { Run, Mocap } trackingError = TrackingError::Run;
};

}  // namespace trispace
