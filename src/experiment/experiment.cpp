#include "trispace/experiment/experiment.hpp"

namespace trispace {

Simulation Experiment::makeSimulation() const {
  return Simulation(model, trajectory, controller, plant, sensing, run);
}

}  // namespace trispace
