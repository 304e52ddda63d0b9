#include <algorithm>
#include <limits>

#include "internal.hpp"

namespace trispace {

double performance(const Evaluation& e, const Normalisers& n, const LearningSettings& s) {
  if (!e.success) {
    const double done = e.plannedSteps > 0 ? std::min(1.0, double(e.metrics.steps) / e.plannedSteps) : 0.0;
    return kFailurePenalty * (2.0 - done);
  }
  double p = 0.0;
  auto term = [&](double rho, double value, double star) {
    if (rho == 0.0) return;
    // A normaliser of 0 with a nonzero value (every other run had P_D = 0, say): large, finite,
    // and still below the failure penalty.
    if (star > 0.0) p += rho * value / star;
    else if (value > 0.0) p += 1e3 * rho;
  };
  term(s.rhoE, e.PE, n.E);
  term(s.rhoC, e.PC, n.C);
  term(s.rhoD, e.PD, n.D);
  return p;
}

Scorer::Scorer(const LearningSettings& settings, bool runningBest) : settings_(settings), running_(runningBest) {}

void Scorer::observe(const Evaluation& e) {
  if (!e.success || !running_) return;
  auto better = [&](double& best, double v) {
    if (!seen_ || v < best) best = v;
  };
  better(norm_.E, e.PE);
  better(norm_.C, e.PC);
  better(norm_.D, e.PD);
  seen_ = true;
}

double Scorer::P(const Evaluation& e) const { return performance(e, norm_, settings_); }

namespace detail {

void scoreAll(LearningResult& result, const Normalisers& normalisers, const LearningSettings& settings,
              const VecX& theta0, const std::vector<int>& evaluationsAfterIteration) {
  // Every P under the final normalisers, so that the history is one function of theta: the best
  // P after iteration i is the smallest P among the evaluations made by then.
  result.normalisers = normalisers;
  for (auto& e : result.evaluations) e.P = performance(e, normalisers, settings);
  // theta* is the best theta evaluated (the paper's theta_{i+1} = argmin_s P(theta_s)); P0 is the
  // initial theta's first run.
  const Evaluation* bestEvaluation = nullptr;
  for (const auto& e : result.evaluations)
    if (!bestEvaluation || e.P < bestEvaluation->P) bestEvaluation = &e;
  if (bestEvaluation) {
    result.thetaStar = bestEvaluation->theta;
    result.PStar = bestEvaluation->P;
  }
  for (const auto& e : result.evaluations) {
    if (e.theta == theta0) {
      result.P0 = e.P;
      break;
    }
  }
  result.PHistory.clear();
  double best = std::numeric_limits<double>::infinity();
  size_t k = 0;
  for (int count : evaluationsAfterIteration) {
    for (; k < static_cast<size_t>(count); ++k) best = std::min(best, result.evaluations[k].P);
    result.PHistory.push_back(best);
  }
}

}  // namespace detail

LearningResult scoreEvaluations(std::vector<Evaluation> evaluations, const LearningSettings& settings,
                                const VecX& theta0, int perIteration) {
  LearningResult result;
  result.theta0 = theta0;
  result.thetaStar = theta0;
  result.evaluations = std::move(evaluations);
  Scorer scorer(settings, true);
  for (const auto& e : result.evaluations) scorer.observe(e);
  std::vector<int> afterIteration;
  if (perIteration > 0)
    for (int n = perIteration; n <= static_cast<int>(result.evaluations.size()); n += perIteration)
      afterIteration.push_back(n);
  detail::scoreAll(result, scorer.normalisers(), settings, theta0, afterIteration);
  result.iterationsRun = static_cast<int>(afterIteration.size());
  result.stopReason = "running";
  for (const auto& e : result.evaluations) result.wallTimeS += e.wallTimeS;
  return result;
}

}  // namespace trispace
