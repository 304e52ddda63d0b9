// The `learning:` section of an experiment file (learn_io.cpp writes what the learn command
// produces).
#include "experiment_sections.hpp"

#include "trispace/learning/learning.hpp"

namespace trispace::io {

namespace {

VecX readBound(const YamlNode& node, int size) {
  if (node.isScalar()) return VecX::Constant(size, node.asDouble());
  return node.asVector(size);
}
}  // namespace

void readLearning(const YamlNode& node, const Model& model, Experiment& ex) {
  node.allowKeys({"method", "iterations", "step", "min_step", "rho_ilc", "particles", "inertia", "phi_p", "phi_g",
                  "theta_min", "theta_max", "weights", "normalisation", "noise"});
  LearningSettings& l = ex.learning;
  ex.hasLearning = true;
  if (node.has("method")) {
    const std::string method = node["method"].asString();
    if (method == "pattern_search") l.method = LearningSettings::Method::PatternSearch;
    else if (method == "pso") l.method = LearningSettings::Method::ParticleSwarm;
    else node["method"].fail("unknown learning method '" + method + "' (expected pattern_search or pso)");
  }
  if (node.has("iterations")) l.iterations = readCount(node["iterations"]);
  if (node.has("step")) l.step = node["step"].asPositive();
  if (node.has("min_step")) l.minStep = node["min_step"].asPositive();
  if (node.has("rho_ilc")) {
    l.rhoIlc = node["rho_ilc"].asPositive();
    if (l.rhoIlc > 1.0) node["rho_ilc"].fail("rho_ilc must be in (0, 1]");
  }
  if (node.has("particles")) l.particles = readCount(node["particles"]);
  if (node.has("inertia")) l.inertia = node["inertia"].asDouble();
  if (node.has("phi_p")) l.phiP = node["phi_p"].asNonNegative();
  if (node.has("phi_g")) l.phiG = node["phi_g"].asNonNegative();
  const int dim = model.n + 2;
  if (node.has("theta_min")) l.thetaMin = readBound(node["theta_min"], dim);
  if (node.has("theta_max")) l.thetaMax = readBound(node["theta_max"], dim);
  if (l.thetaMin.size() > 0 && l.thetaMax.size() > 0) {
    for (int i = 0; i < dim; ++i)
      if (l.thetaMin[i] > l.thetaMax[i])
        node["theta_min"].fail("theta_min[" + std::to_string(i) + "] is above theta_max[" + std::to_string(i) + "]");
  }
  if (node.has("weights")) {
    const YamlNode w = node["weights"];
    w.allowKeys({"tracking", "cable", "direct"});
    if (w.has("tracking")) l.rhoE = w["tracking"].asNonNegative();
    if (w.has("cable")) l.rhoC = w["cable"].asNonNegative();
    if (w.has("direct")) l.rhoD = w["direct"].asNonNegative();
  }
  if (node.has("normalisation")) {
    const std::string n = node["normalisation"].asString();
    if (n == "initial") l.normalisation = LearningSettings::Normalisation::Initial;
    else if (n == "running_best") l.normalisation = LearningSettings::Normalisation::RunningBest;
    else if (n == "separate") l.normalisation = LearningSettings::Normalisation::Separate;
    else node["normalisation"].fail("unknown normalisation '" + n + "' (expected initial, running_best or separate)");
  }
  if (node.has("noise")) {
    const std::string n = node["noise"].asString();
    if (n == "common") l.noise = LearningSettings::Noise::Common;
    else if (n == "per_iteration") l.noise = LearningSettings::Noise::PerIteration;
    else if (n == "per_evaluation") l.noise = LearningSettings::Noise::PerEvaluation;
    else node["noise"].fail("unknown noise mode '" + n + "' (expected common, per_iteration or per_evaluation)");
  }
}

}  // namespace trispace::io
