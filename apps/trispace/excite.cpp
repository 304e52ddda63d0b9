// trispace excite EXPERIMENT.yaml -o excitation.yaml: an excitation trajectory for dynamic
// identification (docs/calibration.md, "Excitation trajectory"): a joint Fourier series whose
// coefficients minimise the condition number of the inertial regressor within the joint, speed
// and tension limits, written as the experiment with its trajectory replaced.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli_util.hpp"
#include "commands.hpp"
#include "trispace/io/excitation_io.hpp"
#include "trispace/io/experiment_io.hpp"
#include "trispace/learning/excitation.hpp"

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
    const Model& model = *ex.model;
    ExcitationSettings s = o->settings;
    s.start = ex.run.q0.size() ? ex.run.q0 : model.qInitial;
    s.search.iterations = o->iterations;
    if (o->method == "pso") s.search.method = LearningSettings::Method::ParticleSwarm;
    else if (o->method != "pattern_search") throw ConfigError("--method: expected pattern_search or pso, got '" + o->method + "'");
    const auto t0 = std::chrono::steady_clock::now();
    const ExcitationResult r = designExcitation(model, s);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const JointFourier joint(r.coefficients, o->periods);
    const ExcitationCheck check = checkExcitation(model, joint, s, o->checkStep, r.rank);
    std::ostringstream msg;
    msg << std::setprecision(4) << "excitation for " << model.name << ": " << r.rank
        << " identifiable combinations; condition number " << r.initialCondition << " (seeded start) -> "
        << r.condition << " on the design grid (" << s.samples << " samples per period), " << check.condition
        << " on a " << o->checkStep * 1e3 << " ms grid over " << o->periods << " period(s); " << r.evaluations
        << " evaluations (cost " << r.cost << "), " << r.search.iterationsRun << " iterations (" << r.search.stopReason
        << ")\n"
        << "limits on the " << o->checkStep * 1e3 << " ms grid: joint excess " << check.jointExcess
        << ", speed excess " << check.speedExcess << ", samples without feasible tensions "
        << check.infeasibleSamples << " of " << check.samples << ", smallest singular value of J "
        << check.minJacobianSigma << "\n";
    std::cout << msg.str() << "designed in " << std::setprecision(3) << seconds << " s\n";
    if (!r.feasible)
      throw ConfigError("excite: no trajectory within the limits was found (the search ended at cost " +
                        std::to_string(r.cost) + ", a violation); the seeded start may already violate them: "
                        "try another --seed, a shorter --period or fewer --harmonics, or wider limits");
    std::ostringstream header;
    header << "Excitation trajectory for " << model.name << ", written by trispace excite " << o->experiment
           << "\n(--seed " << s.seed << " --harmonics " << s.harmonics << " --period " << s.period << " --periods "
           << o->periods << " --max-speed " << s.maxJointSpeed << " --joint-margin " << s.jointMargin
           << " --tension-margin " << s.tensionMargin << " --min-jacobian-sigma " << s.minJacobianSigma << " --samples "
           << s.samples << " --method " << o->method << " --iterations " << o->iterations
           << "; docs/calibration.md, \"Excitation trajectory\"):\n"
           << msg.str();
    writeExcitationExperiment(o->experiment, r.coefficients, o->periods, o->output, header.str());
    std::cout << "wrote " << o->output << "\n";
  });
}

}  // namespace trispace::cli
