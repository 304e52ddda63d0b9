#include "trispace/sim/run_setup.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "trispace/base/errors.hpp"

namespace trispace {

void resolveRunDefaults(RunSetup& setup) {
  if (!setup.model) throw ConfigError("simulation: no model");
  if (!setup.trajectory) throw ConfigError("simulation: no trajectory");
  const Model& model = *setup.model;
  if (setup.trajectory->dim() != model.r)
    throw ConfigError("simulation: the trajectory has " + std::to_string(setup.trajectory->dim()) +
                      " dimensions but the model's operational space has r = " + std::to_string(model.r));
  RunSettings& run = setup.run;
  if (!(run.frequency > 0.0) || !std::isfinite(run.frequency))
    throw ConfigError("simulation: the control frequency must be positive");
  if (run.q0.size() == 0) run.q0 = model.qInitial;
  if (run.qdot0.size() == 0) run.qdot0 = VecX::Zero(model.n);
  if (run.q0.size() != model.n || run.qdot0.size() != model.n)
    throw ConfigError("simulation: the initial state needs n = " + std::to_string(model.n) + " values");
  (void)controlSteps(runDuration(run, *setup.trajectory), run.frequency);
}

RunSetup withRunDefaults(RunSetup setup) {
  resolveRunDefaults(setup);
  return setup;
}

double runDuration(const RunSettings& run, const Trajectory& trajectory) {
  return run.duration > 0.0 ? run.duration : trajectory.duration();
}

int controlSteps(double duration, double frequency) {
  const double steps = duration * frequency;
  if (!(steps <= 1e8)) {
    std::ostringstream what;  // %g: 1e300 s is not three hundred digits
    what << "simulation: " << duration << " s at " << frequency << " Hz is more than 1e8 control steps";
    throw ConfigError(what.str());
  }
  return std::max(1, static_cast<int>(std::llround(steps)));
}

}  // namespace trispace
