#include "trispace/io/learn_io.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>

#include "trispace/io/run_io.hpp"
#include "trispace/sim/memory.hpp"

namespace trispace {

namespace {

void requireLogMemory(const Simulation& sim, const Experiment& experiment) {
  requireMemory(2 * runLogBytes(sim), experiment.sourcePath + ": learning " + experiment.name +
                                          ": the full logs before and after learning");
}

}  // namespace

void requireMemoryToLearn(const Experiment& experiment) { requireLogMemory(experiment.makeSimulation(), experiment); }

LearnOutputs learnAndCompare(const Experiment& experiment, int jobs, const LearningCallback& progress,
                             EvaluationSharing* sharing) {
  Simulation sim = experiment.makeSimulation();
  requireLogMemory(sim, experiment);
  LearnOutputs out;
  out.learning = learnTheta(experiment, jobs, progress, sharing);
  out.before = sim.run(out.learning.theta0, experiment.seed, true);
  out.after = sim.run(out.learning.thetaStar, experiment.seed, true);
  return out;
}

LearnOutputs runWithoutLearning(const Experiment& experiment) {
  Simulation sim = experiment.makeSimulation();
  requireLogMemory(sim, experiment);
  LearnOutputs out;
  out.learned = false;
  out.learning.theta0 = out.learning.thetaStar = experiment.theta0;
  out.learning.P0 = out.learning.PStar = std::numeric_limits<double>::quiet_NaN();
  out.before = sim.run(experiment.theta0, experiment.seed, true);
  return out;
}

nlohmann::json learnSummary(const Experiment& experiment, const LearnOutputs& outputs) {
  const LearningResult& l = outputs.learning;
  const LearningSettings& s = experiment.learning;
  nlohmann::json j;
  j["experiment"] = experiment.name;
  j["method"] = s.method == LearningSettings::Method::PatternSearch ? "pattern_search" : "pso";
  j["normalisation"] = s.normalisation == LearningSettings::Normalisation::RunningBest ? "running_best"
                       : s.normalisation == LearningSettings::Normalisation::Separate  ? "separate"
                                                                                        : "initial";
  j["normalisers"] = {{"P_E", l.normalisers.E}, {"P_C", l.normalisers.C}, {"P_D", l.normalisers.D}};
  j["weights"] = {{"rho_e", s.rhoE}, {"rho_c", s.rhoC}, {"rho_d", s.rhoD}};
  j["theta0"] = toJson(l.theta0);
  j["theta_star"] = toJson(l.thetaStar);
  j["P0"] = toJson(l.P0);
  j["P_star"] = toJson(l.PStar);
  nlohmann::json history = nlohmann::json::array();
  for (double p : l.PHistory) history.push_back(toJson(p));
  j["P_history"] = history;
  j["evaluations"] = l.evaluations.size();
  j["iterations"] = l.iterationsRun;
  j["stop_reason"] = l.stopReason;
  j["wall_time_s"] = l.wallTimeS;
  double evalTime = 0.0;
  for (const auto& e : l.evaluations) evalTime += e.wallTimeS;
  j["evaluation_time_s"] = l.evaluations.empty() ? 0.0 : evalTime / static_cast<double>(l.evaluations.size());
  j["theta_update_time_us"] = l.updateTimeUs;
  j["before"] = runSummary(experiment, l.theta0, outputs.before);
  j["learned"] = outputs.learned;
  j["after"] = outputs.learned ? runSummary(experiment, l.thetaStar, outputs.after) : nlohmann::json(nullptr);
  return j;
}

void writeLearnOutputs(const std::string& directory, const Experiment& experiment, const LearnOutputs& outputs) {
  createOutputDirectory(directory);
  writeJson(directory + "/learn.json", learnSummary(experiment, outputs));
  const LearningResult& l = outputs.learning;
  if (!outputs.learned) {  // theta0's run only: no search to write
    writeRunOutputs(directory + "/before", experiment, l.theta0, outputs.before);
    return;
  }
  std::ofstream csv(directory + "/iterations.csv");
  if (!csv) throw ConfigError(SourceLocation{directory + "/iterations.csv", 0, 0, ""}, "cannot write file");
  csv << std::setprecision(10) << "iteration,evaluation,success,P,P_E,P_C,P_D,best_P";
  for (Eigen::Index i = 0; i < l.theta0.size(); ++i) csv << ",theta_" << (i + 1);
  csv << "\n";
  double best = std::numeric_limits<double>::infinity();
  for (const auto& e : l.evaluations) {
    best = std::min(best, e.P);
    csv << e.iteration << "," << e.index << "," << (e.success ? 1 : 0) << "," << e.P << "," << e.PE << "," << e.PC
        << "," << e.PD << "," << best;
    for (Eigen::Index i = 0; i < e.theta.size(); ++i) csv << "," << e.theta[i];
    csv << "\n";
  }
  writeRunOutputs(directory + "/before", experiment, l.theta0, outputs.before);
  writeRunOutputs(directory + "/after", experiment, l.thetaStar, outputs.after);
}

}  // namespace trispace
