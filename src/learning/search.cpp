// The searches over theta: pattern search (Algorithm 1) and particle swarm, and the box Theta.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "internal.hpp"
#include "trispace/base/errors.hpp"

namespace trispace {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

VecX project(const VecX& theta, const VecX& lower, const VecX& upper) {
  VecX out = theta;
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    if (lower[i] == upper[i]) out[i] = lower[i];  // a fixed coordinate (also -inf: beta = 0)
    else out[i] = std::min(upper[i], std::max(lower[i], out[i]));
  }
  return out;
}

struct Search {
  const BatchFunction& evaluate;
  const LearningSettings& s;
  std::uint64_t seed;
  VecX lower, upper;
  const LearningCallback& progress;
  std::vector<Evaluation>& all;
  double updateTimeTotalUs = 0;
  int updates = 0;

  std::vector<Evaluation> run(const std::vector<VecX>& thetas, int iteration) {
    std::vector<Evaluation> batch = evaluate(thetas, iteration);
    for (const auto& e : batch) all.push_back(e);
    return batch;
  }
};

// Algorithm 1 on a scorer; returns the incumbent after each iteration.
struct SearchOutcome {
  Evaluation best;
  std::vector<VecX> thetaHistory;
  std::vector<int> evaluationsAfterIteration;  // all.size() after each iteration
  int iterations = 0;
  std::string stopReason;
};

// What every search records after iteration i: the incumbent, the evaluations so far, progress.
void endIteration(Search& search, SearchOutcome& out, int i, int iterationBase, const VecX& incumbent, double bestP,
                  int plannedEvaluations) {
  ++search.updates;
  out.thetaHistory.push_back(incumbent);
  out.evaluationsAfterIteration.push_back(static_cast<int>(search.all.size()));
  out.iterations = i;
  if (search.progress) {
    LearningProgress pr;
    pr.iteration = iterationBase + i;
    pr.iterations = iterationBase + search.s.iterations;
    pr.evaluations = static_cast<int>(search.all.size());
    pr.plannedEvaluations = plannedEvaluations;
    pr.bestP = bestP;
    search.progress(pr);
  }
}

// `initial`: theta0's evaluation when it has been made already (it is not run again).
SearchOutcome patternSearch(Search& search, Scorer& scorer, const VecX& theta0, int iterationBase,
                            int plannedEvaluations, const Evaluation* initial = nullptr) {
  const LearningSettings& s = search.s;
  SearchOutcome out;
  Evaluation incumbent = initial ? *initial : search.run({theta0}, iterationBase)[0];
  scorer.observe(incumbent);
  double delta = s.step;
  std::vector<int> free;
  for (Eigen::Index j = 0; j < theta0.size(); ++j)
    if (search.lower[j] != search.upper[j]) free.push_back(static_cast<int>(j));
  out.stopReason = "iteration budget";
  for (int i = 1; i <= s.iterations; ++i) {
    const auto t0 = Clock::now();
    // Explore the neighbourhood: +delta and -delta on every free coordinate, and the incumbent
    // itself again (its run is one more sample of a noisy P).
    std::vector<VecX> candidates;
    for (int j : free) {
      for (double sign : {1.0, -1.0}) {
        VecX t = incumbent.theta;
        t[j] += sign * delta;
        candidates.push_back(project(t, search.lower, search.upper));
      }
    }
    candidates.push_back(incumbent.theta);
    search.updateTimeTotalUs += std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    std::vector<Evaluation> batch = search.run(candidates, iterationBase + i);
    const auto t1 = Clock::now();
    for (const auto& e : batch) scorer.observe(e);
    // The incumbent's fresh run (last in the batch) is what the neighbours are compared with.
    incumbent = batch.back();
    int bestIndex = -1;
    double bestP = kInf;
    for (size_t k = 0; k + 1 < batch.size(); ++k) {
      const double p = scorer.P(batch[k]);
      if (p < bestP) {
        bestP = p;
        bestIndex = static_cast<int>(k);
      }
    }
    // Accept the best neighbour when P_i* <= rho_ILC P*; otherwise halve the step.
    const double incumbentP = scorer.P(incumbent);
    if (bestIndex >= 0 && bestP <= s.rhoIlc * incumbentP && bestP < incumbentP) {
      incumbent = batch[bestIndex];
    } else {
      delta *= 0.5;
    }
    search.updateTimeTotalUs += std::chrono::duration<double, std::micro>(Clock::now() - t1).count();
    endIteration(search, out, i, iterationBase, incumbent.theta, scorer.P(incumbent), plannedEvaluations);
    if (delta < s.minStep) {
      out.stopReason = "step below min_step";
      break;
    }
  }
  out.best = incumbent;
  return out;
}

SearchOutcome particleSwarm(Search& search, Scorer& scorer, const VecX& theta0, int iterationBase,
                            int plannedEvaluations) {
  const LearningSettings& s = search.s;
  const int dim = static_cast<int>(theta0.size());
  std::mt19937_64 rng(detail::splitmix(search.seed ^ 0x5053'4f00ull));  // "PSO"
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  VecX span = search.upper - search.lower;
  for (int j = 0; j < dim; ++j)
    if (!std::isfinite(span[j])) span[j] = 0.0;
  // Particle 0 starts at theta0 (so the swarm can only improve on it), the others uniformly in Theta.
  std::vector<VecX> x(s.particles, project(theta0, search.lower, search.upper)), v(s.particles, VecX::Zero(dim));
  for (int k = 0; k < s.particles; ++k) {
    for (int j = 0; j < dim; ++j) {
      if (span[j] == 0.0) continue;
      if (k > 0) x[k][j] = search.lower[j] + u01(rng) * span[j];
      v[k][j] = (2.0 * u01(rng) - 1.0) * span[j];
    }
  }
  std::vector<Evaluation> personal(s.particles);
  Evaluation global;
  bool haveGlobal = false;
  SearchOutcome out;
  out.stopReason = "iteration budget";
  for (int i = 1; i <= s.iterations; ++i) {
    std::vector<Evaluation> batch = search.run(x, iterationBase + i);
    const auto t0 = Clock::now();
    for (const auto& e : batch) scorer.observe(e);
    for (int k = 0; k < s.particles; ++k) {
      if (i == 1 || scorer.P(batch[k]) < scorer.P(personal[k])) personal[k] = batch[k];
      if (!haveGlobal || scorer.P(personal[k]) < scorer.P(global)) {
        global = personal[k];
        haveGlobal = true;
      }
    }
    // Velocity and position update; positions are projected onto Theta and the velocity
    // component that pushed out is stopped.
    for (int k = 0; k < s.particles; ++k) {
      for (int j = 0; j < dim; ++j) {
        if (span[j] == 0.0) continue;
        const double rp = u01(rng), rg = u01(rng);
        v[k][j] = s.inertia * v[k][j] + s.phiP * rp * (personal[k].theta[j] - x[k][j]) +
                  s.phiG * rg * (global.theta[j] - x[k][j]);
        x[k][j] += v[k][j];
        if (x[k][j] < search.lower[j] || x[k][j] > search.upper[j]) v[k][j] = 0.0;
      }
      x[k] = project(x[k], search.lower, search.upper);
    }
    search.updateTimeTotalUs += std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    endIteration(search, out, i, iterationBase, global.theta, scorer.P(global), plannedEvaluations);
  }
  out.best = global;
  return out;
}

}  // namespace

void learningBounds(const LearningSettings& s, const VecX& t0, VecX& lower, VecX& upper) {
  const int n = static_cast<int>(t0.size()) - 2;
  lower = s.thetaMin;
  upper = s.thetaMax;
  if (lower.size() == 0) {
    lower.resize(n + 2);
    lower.head(n).setConstant(-5.0);
    lower[n] = t0[n] - 5.0;
    lower[n + 1] = t0[n + 1] - 5.0;
  }
  if (upper.size() == 0) {
    upper.resize(n + 2);
    upper.head(n).setConstant(5.0);
    upper[n] = t0[n] + 5.0;
    upper[n + 1] = t0[n + 1] + 5.0;
  }
  // beta = 0 (avoidance off) stays off: ln beta is fixed at -inf.
  if (std::isinf(t0[n + 1]) && t0[n + 1] < 0) lower[n + 1] = upper[n + 1] = -kInf;
  for (int j = 0; j < n + 2; ++j) {
    if (lower[j] > upper[j])
      throw ConfigError("learning: theta_min[" + std::to_string(j) + "] is above theta_max[" + std::to_string(j) + "]");
    if (lower[j] != upper[j] && (t0[j] < lower[j] || t0[j] > upper[j]))
      throw ConfigError("learning: theta0[" + std::to_string(j) + "] = " + std::to_string(t0[j]) +
                        " lies outside [theta_min, theta_max] = [" + std::to_string(lower[j]) + ", " +
                        std::to_string(upper[j]) + "] (ln alpha and ln beta are logarithms)");
  }
}

LearningResult optimiseTheta(const LearningSettings& s, const VecX& theta0, const VecX& lower, const VecX& upper,
                             bool hasDirectActuation, std::uint64_t seed, const BatchFunction& evaluate,
                             const LearningCallback& progress) {
  const auto start = Clock::now();
  LearningResult result;
  result.theta0 = theta0;
  Search search{evaluate, s, seed, lower, upper, progress, result.evaluations};

  const bool pso = s.method == LearningSettings::Method::ParticleSwarm;
  const int free = static_cast<int>((search.lower.array() != search.upper.array()).count());
  const int perIteration = pso ? s.particles : 2 * free + 1;
  const VecX start0 = project(theta0, search.lower, search.upper);
  result.theta0 = start0;  // a coordinate fixed by the box takes its fixed value
  int planned = pso ? s.particles * s.iterations : 1 + perIteration * s.iterations;

  const bool running = s.normalisation == LearningSettings::Normalisation::RunningBest;
  Scorer scorer(s, running);
  int iterationBase = 0;
  std::optional<Evaluation> initial;
  if (s.normalisation == LearningSettings::Normalisation::Initial) {
    // The initial run sets the scale: P(theta0) = rho_e + rho_c + rho_d.
    initial = search.run({start0}, 0)[0];
    if (!initial->success)
      throw ConfigError("learning: the run with the initial theta fails (" + initial->failureReason +
                        "); 'initial' normalisation needs it to succeed");
    scorer.setFixed({initial->PE, initial->PC, initial->PD});
  } else if (s.normalisation == LearningSettings::Normalisation::Separate) {
    // The paper's Section VI-B: P_E*, P_C*, P_D* are the minima found first by a pattern search
    // on each index alone.
    const int searches = hasDirectActuation ? 3 : 2;
    planned += searches * (1 + (2 * free + 1) * s.iterations);
    Normalisers found;
    for (int c = 0; c < searches; ++c) {
      LearningSettings single = s;
      single.rhoE = c == 0 ? 1.0 : 0.0;
      single.rhoC = c == 1 ? 1.0 : 0.0;
      single.rhoD = c == 2 ? 1.0 : 0.0;
      Search sub{evaluate, single, seed, search.lower, search.upper, progress, result.evaluations};
      Scorer plain(single, false);  // normalisers 1: the raw index
      const size_t firstOfSearch = result.evaluations.size();
      const SearchOutcome o = patternSearch(sub, plain, start0, iterationBase, planned);
      double best = kInf;
      for (size_t k = firstOfSearch; k < result.evaluations.size(); ++k) {
        const Evaluation& e = result.evaluations[k];
        if (e.success) best = std::min(best, c == 0 ? e.PE : c == 1 ? e.PC : e.PD);
      }
      if (!std::isfinite(best))
        throw ConfigError("learning: no successful run in the search for the normaliser of " +
                          std::string(c == 0 ? "P_E" : c == 1 ? "P_C" : "P_D"));
      (c == 0 ? found.E : c == 1 ? found.C : found.D) = best;
      iterationBase += o.iterations + 1;
    }
    if (!hasDirectActuation) found.D = 0.0;
    scorer.setFixed(found);
  }
  const SearchOutcome outcome =
      pso ? particleSwarm(search, scorer, start0, iterationBase, planned)
          : patternSearch(search, scorer, start0, iterationBase, planned, initial ? &*initial : nullptr);

  detail::scoreAll(result, scorer.normalisers(), s, start0, outcome.evaluationsAfterIteration);
  result.thetaHistory = outcome.thetaHistory;
  result.iterationsRun = outcome.iterations;
  result.stopReason = outcome.stopReason;
  result.updateTimeUs = search.updates > 0 ? search.updateTimeTotalUs / search.updates : 0.0;
  result.wallTimeS = seconds(start);
  return result;
}

}  // namespace trispace
