#pragma once
// What one trajectory run is, offline (Simulation) or online (OnlineRunner): the model, the
// reference, the controller and its parameters, the plant and its length-mode prediction, the
// sensing, the rate, the start and the failure bounds, and the noise seed. An Experiment
// (experiment/) is a RunSetup with a name, the simulated robot, the watchdog and how to learn.

#include <cstdint>
#include <memory>

#include "trispace/control/controller.hpp"
#include "trispace/sim/estimation.hpp"
#include "trispace/sim/plant.hpp"
#include "trispace/trajectory/trajectory.hpp"

namespace trispace {

struct FailureSettings {
  double maxError = 0.1;  // bound on ||e|| (true tracking error, m and rad mixed as in x)
  int maxQpFailures = 5;  // consecutive steps without a QP solution
};

struct RunSettings {
  double frequency = 100.0;  // Hz: the control rate
  double duration = 0.0;     // s; 0 = the trajectory's duration
  VecX q0, qdot0;            // initial state (resolveRunDefaults: the model's q_initial, at rest)
  FailureSettings failure;
};

struct RunSetup {
  std::shared_ptr<const Model> model;
  std::shared_ptr<const Trajectory> trajectory;
  ControllerSettings controller;
  VecX theta0;  // [d; ln alpha; ln beta] (eq 24)
  PlantSettings plant;
  SensingSettings sensing;
  RunSettings run;
  std::uint64_t seed = 1;
};

// Fills what the run settings leave to the model (q0 = q_initial, qdot0 = 0) and checks what
// only the assembled setup can tell: a trajectory of the operational space's dimension, a positive
// rate, an initial state of n values, a step count within the limit. Throws ConfigError. Called
// when an experiment is loaded; every loop then reads the settings as they are.
void resolveRunDefaults(RunSetup& setup);
// A copy with its defaults resolved (for the loops, which also take setups made in code).
RunSetup withRunDefaults(RunSetup setup);

// The run's length: `duration` when positive, else the trajectory's.
double runDuration(const RunSettings& run, const Trajectory& trajectory);

// round(duration * frequency) control steps, at least 1; ConfigError past 1e8 (27 hours at 1 kHz).
int controlSteps(double duration, double frequency);

}  // namespace trispace
