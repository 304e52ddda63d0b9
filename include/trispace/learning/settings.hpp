#pragma once
// How theta is learned (paper Section VI): the experiment's `learning:` section
// (docs/experiment-format.md).

#include "trispace/model/model.hpp"

namespace trispace {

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
};

}  // namespace trispace
