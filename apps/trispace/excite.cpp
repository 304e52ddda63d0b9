// trispace excite EXPERIMENT.yaml -o excitation.yaml: an excitation trajectory for dynamic
// identification (docs/calibration.md, "Excitation trajectory"): a joint Fourier series whose
// coefficients minimise the condition number of the inertial regressor within the joint, speed
// and tension limits, written as the experiment with its trajectory replaced.
#include <iomanip>
#include <iostream>

#include "cli_util.hpp"
#include "commands.hpp"
#include "trispace/io/excitation_io.hpp"
#include "trispace/io/experiment_io.hpp"

namespace trispace::cli {

namespace {

struct ExciteOptions {
  std::string experiment, output;
  std::vector<std::string> overrides;
  ExcitationSettings settings;
  int periods = 1;
  std::string method = "pattern_search";
  int iterations = ExcitationSettings::defaultSearch().iterations;
  double checkStep = 1e-3;
};

}  // namespace

void registerExcite(CLI::App& app) {
  auto o = std::make_shared<ExciteOptions>();
  auto* cmd = app.add_subcommand(
      "excite", "Design an excitation trajectory for `identify`: a joint Fourier series minimising the condition "
                "number of the inertial regressor within joint, speed and tension limits (docs/calibration.md)");
  cmd->add_option("experiment", o->experiment, "Experiment file: its model, initial state (the start) and the rest of the run")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "The experiment written, with the excitation as its trajectory")->required();
  addOverridesOption(cmd, o->overrides, "a field of the experiment read");
  ExcitationSettings& s = o->settings;
  cmd->add_option("--harmonics", s.harmonics, "Harmonics per joint")->capture_default_str();
  cmd->add_option("--period", s.period, "Period of the series (s)")->capture_default_str();
  cmd->add_option("--periods", o->periods, "Periods the trajectory runs")->capture_default_str();
  cmd->add_option("--samples", s.samples, "Samples per period where the cost is evaluated")->capture_default_str();
  cmd->add_option("--max-speed", s.maxJointSpeed, "Joint speed limit (rad/s)")->capture_default_str();
  cmd->add_option("--joint-margin", s.jointMargin, "Fraction of each joint's range kept clear at both limits")
      ->capture_default_str();
  cmd->add_option("--tension-margin", s.tensionMargin, "Fraction of [f_min, f_max] kept clear at both bounds")
      ->capture_default_str();
  cmd->add_option("--min-jacobian-sigma", s.minJacobianSigma,
                  "Smallest singular value of the operational Jacobian kept along the path (away from singularities)")
      ->capture_default_str();
  cmd->add_option("--method", o->method, "pattern_search or pso")->capture_default_str();
  cmd->add_option("--iterations", o->iterations, "Search iterations")->capture_default_str();
  cmd->add_option("--seed", s.seed, "Seed of the random start (and of the swarm)")->capture_default_str();
  cmd->callback([o] {
    const Experiment ex = loadExperiment(o->experiment, o->overrides);
    const ExcitationDesign d = designExcitationFor(ex, o->settings, o->method, o->iterations, o->periods, o->checkStep);
    std::cout << excitationSummary(*ex.model, d) << "designed in " << std::setprecision(3) << d.seconds << " s\n";
    writeExcitationDesign(o->experiment, *ex.model, d, o->output);
    std::cout << "wrote " << o->output << "\n";
  });
}

}  // namespace trispace::cli
