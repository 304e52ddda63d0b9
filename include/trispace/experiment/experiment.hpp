#pragma once
// An experiment: a model, an initial state, a trajectory, the controller and its parameters, the
// plant and its sensing, a seed, and optionally how to learn theta. Read from YAML by
// io/experiment_io.hpp (format: docs/experiment-format.md).

#include <memory>
#include <string>

#include "trispace/sim/runner.hpp"

namespace trispace {

// How theta is learned (paper Section VI); the learning/ area reads it.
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

// What the online runner accepts from a robot (online/watchdog.hpp; the experiment's `online:`).
struct WatchdogSettings {
  double maxAgePeriods = 2.0;     // feedback older than this many control periods is stale
  double startupTimeout = 5.0;    // s: how long to wait for the first valid sample
  VecX lengthMin, lengthMax;      // m per cable (empty: 0 and the longest the cable can be)
  double jointMargin = 0.1;       // active joints: accepted within their range widened by this fraction
};

struct Experiment {
  std::string name;
  std::string description;
  std::string sourcePath;  // the file it was read from
  std::shared_ptr<const Model> model;
  std::shared_ptr<const Trajectory> trajectory;
  ControllerSettings controller;
  VecX theta0;  // [d; ln alpha; ln beta] (eq 24)
  PlantSettings plant;
  SensingSettings sensing;
  RunSettings run;
  RobotSettings robot;        // the simulated robot behind the online seam (`robot:`)
  WatchdogSettings watchdog;  // `online:`
  std::uint64_t seed = 1;
  bool hasLearning = false;
  LearningSettings learning;

  // A simulation object for this experiment (one per worker thread).
  Simulation makeSimulation() const;
};

}  // namespace trispace
