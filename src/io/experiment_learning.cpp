// The `learning:` section of an experiment file (learn_io.cpp writes what the learn command
// produces).
#include "experiment_sections.hpp"

#include <cmath>

#include "trispace/learning/learning.hpp"

namespace trispace::io {

namespace {

VecX readBound(const YamlNode& node, int size) {
  if (node.isScalar()) return VecX::Constant(size, node.asDouble());
  return node.asVector(size);
}
// learning.reference: the reference correction learned between trials (docs/learning.md).
void readReferenceLearning(const YamlNode& node, const Model& model, Experiment& ex) {
  node.allowKeys({"gain", "lead", "q_cutoff_hz", "error", "reset_on_theta"});
  ReferenceLearningSettings& r = ex.learning.reference;
  r.enabled = true;
  if (!node.has("gain")) node.fail("learning.reference needs a gain (a number, or one per operational row)");
  const YamlNode g = node["gain"];
  r.gain = g.isScalar() ? VecX::Constant(model.r, g.asNonNegative()) : g.asVector(model.r);
  for (Eigen::Index i = 0; i < r.gain.size(); ++i)
    if (!(r.gain[i] >= 0.0) || r.gain[i] > 2.0)
      g.fail("each reference-learning gain must be in [0, 2] (above 2, |1 - L P| > 1 at the loop's unit gain)");
  if (node.has("lead")) {
    const double lead = node["lead"].asNonNegative();
    if (lead != std::floor(lead) || lead > 1000) node["lead"].fail("lead is a whole number of samples in [0, 1000]");
    r.lead = static_cast<int>(lead);
  }
  if (node.has("q_cutoff_hz")) {
    r.qCutoffHz = node["q_cutoff_hz"].asPositive();
    const double nyquist = 0.5 * ex.run.frequency;
    if (!(r.qCutoffHz < nyquist))
      node["q_cutoff_hz"].fail("the Q-filter's cutoff must be below half the control rate (" + std::to_string(nyquist) +
                              " Hz)");
  }
  if (node.has("error")) {
    const std::string e = node["error"].asString();
    if (e == "estimate") r.source = ReferenceLearningSettings::Source::Estimate;
    else if (e == "mocap") {
      if (!ex.robot.sensors.mocap)
        node["error"].fail("error: mocap needs a motion capture on the robot (robot.mocap)");
      r.source = ReferenceLearningSettings::Source::Mocap;
    }
    else node["error"].fail("unknown error source '" + e + "' (expected estimate or mocap)");
  }
  if (node.has("reset_on_theta")) r.resetOnTheta = node["reset_on_theta"].asBool();
}

}  // namespace

void readLearning(const YamlNode& node, const Model& model, Experiment& ex) {
  node.allowKeys({"method", "iterations", "step", "min_step", "rho_ilc", "particles", "inertia", "phi_p", "phi_g",
                  "theta_min", "theta_max", "weights", "normalisation", "noise", "reference", "tracking_error"});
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
  if (node.has("reference")) readReferenceLearning(node["reference"], model, ex);
  if (node.has("tracking_error")) {
    const std::string e = node["tracking_error"].asString();
    if (e == "run") l.trackingError = LearningSettings::TrackingError::Run;
    else if (e == "mocap") {
      if (!ex.robot.sensors.mocap)
        node["tracking_error"].fail("tracking_error: mocap needs a motion capture on the robot (robot.mocap)");
      l.trackingError = LearningSettings::TrackingError::Mocap;
    }
    else node["tracking_error"].fail("unknown tracking error source '" + e + "' (expected run or mocap)");
  }
}

}  // namespace trispace::io
