#include "trispace/learning/excitation.hpp"

#include <Eigen/SVD>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "trispace/base/errors.hpp"
#include "trispace/calibration/identification.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/kinematics/kinematics.hpp"
#include "trispace/model/data.hpp"

namespace trispace {

namespace {

constexpr int kLimitRefinement = 20;
constexpr double kInfeasibleCost = 11.0;  // above 1 + log10(cond) for any cond below 1e10

// The regressor of one sample, column-scaled, into rows [k n, k n + n) of Ys; data.B is left valid.
void scaledRegressorRows(const Model& model, Data& data, const VecX& scale, const VecX& q, const VecX& qd,
                         const VecX& qdd, MatX& y, MatX& Ys, Eigen::Index k) {
  inertialRegressor(model, data, q, qd, qdd, y);
  Ys.middleRows(k * model.n, model.n) = y * scale.asDiagonal();
}

// The smallest singular value of J at the poses data holds.
double jacobianSigma(const Model& model, Data& data) {
  operationalPose(model, data);
  operationalJacobian(model, data);
  const Eigen::JacobiSVD<MatX> svd(data.J);
  return svd.singularValues().size() ? svd.singularValues().minCoeff() : 0.0;
}


// The joint coefficients of theta: a_jl and b_jl for l = 2..H, joint after joint; the first
// harmonic follows from the rest at the start.
FourierCoefficients coefficientsOf(const VecX& theta, const ExcitationSettings& s, const VecX& start) {
  const Eigen::Index n = start.size(), H = s.harmonics;
  FourierCoefficients c;
  c.period = s.period;
  c.a = MatX::Zero(n, H);
  c.b = MatX::Zero(n, H);
  Eigen::Index i = 0;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index l = 1; l < H; ++l) {
      c.a(j, l) = theta[i++];
      c.b(j, l) = theta[i++];
    }
  fourierRestAtStart(c, start);
  return c;
}

}  // namespace

ExcitationCheck checkExcitation(const Model& model, const Trajectory& joint, const ExcitationSettings& settings,
                                double step, int rank) {
  if (joint.dim() != model.n) throw ConfigError("excitation check: the trajectory's dim is not the model's n");
  ExcitationCheck out;
  out.rank = rank;
  out.minJacobianSigma = std::numeric_limits<double>::infinity();
  const int N = static_cast<int>(std::floor(joint.duration() / step)) + 1;
  out.samples = N;
  auto dist = makeTensionDistribution(settings.distribution, model);
  Data data(model);
  MatX q(N, model.n), qd(N, model.n), qdd(N, model.n);
  VecX qk(model.n), qdk(model.n), qddk(model.n), a(model.m + model.p);
  for (int k = 0; k < N; ++k) {
    joint.evaluate(k * step, qk, qdk, qddk);
    q.row(k) = qk.transpose();
    qd.row(k) = qdk.transpose();
    qdd.row(k) = qddk.transpose();
    for (int j = 0; j < model.n; ++j) {
      out.jointExcess = std::max({out.jointExcess, qk[j] - model.qMax[j], model.qMin[j] - qk[j]});
      out.speedExcess = std::max(out.speedExcess, std::abs(qdk[j]) - settings.maxJointSpeed);
    }
    // The generalized force the model needs, from its own dynamics (not the regressor).
    updateDynamics(model, data, qk, qdk);
    const VecX tau = data.M * qddk + data.C + data.G;
    if (dist->solve(data.B, tau, a) != DistributionStatus::Optimal) ++out.infeasibleSamples;
    out.minJacobianSigma = std::min(out.minJacobianSigma, jacobianSigma(model, data));
  }
  out.condition = regressorCondition(model, q, qd, qdd, rank);
  return out;
}

ExcitationResult designExcitation(const Model& model, const ExcitationSettings& settings) {
  const int n = model.n, H = settings.harmonics, P = kInertialParameters * model.numLinks();
  if (H < 2) throw ConfigError("excite: harmonics must be at least 2 (the first is fixed by the rest at the start)");
  if (!(settings.period > 0.0)) throw ConfigError("excite: the period must be positive");
  if (settings.samples * n < 2 * P)
    throw ConfigError("excite: " + std::to_string(settings.samples) + " samples of " + std::to_string(n) +
                      " joints are too few for " + std::to_string(P) + " inertial parameters");
  if (!(settings.maxJointSpeed > 0.0)) throw ConfigError("excite: the joint speed limit must be positive");
  if (!(settings.jointMargin >= 0.0 && settings.jointMargin < 0.5) || !(settings.tensionMargin >= 0.0 && settings.tensionMargin < 0.5))
    throw ConfigError("excite: the margins must lie in [0, 0.5)");
  const VecX start = settings.start.size() ? settings.start : model.qInitial;
  if (start.size() != n) throw ConfigError("excite: the start has " + std::to_string(start.size()) + " joints, the model " + std::to_string(n));
  VecX lo(n), hi(n);
  for (int j = 0; j < n; ++j) {
    const double range = model.qMax[j] - model.qMin[j], margin = settings.jointMargin * range;
    lo[j] = model.qMin[j] + margin;
    hi[j] = model.qMax[j] - margin;
    if (!(start[j] >= lo[j] && start[j] <= hi[j]))
      throw ConfigError("excite: the start q[" + std::to_string(j) + "] = " + std::to_string(start[j]) +
                        " lies outside the joint limits less their margin [" + std::to_string(lo[j]) + ", " +
                        std::to_string(hi[j]) + "]");
  }
  // The narrowed tension bounds (the joint efforts keep theirs).
  VecX aMin = model.aMin, aMax = model.aMax;
  for (int i = 0; i < model.m; ++i) {
    const double margin = settings.tensionMargin * (model.fMax[i] - model.fMin[i]);
    aMin[i] = model.fMin[i] + margin;
    aMax[i] = model.fMax[i] - margin;
  }
  auto dist = makeTensionDistribution(settings.distribution, model.n, aMin, aMax);
  const int rank = structuralRank(model, settings.seed);
  const VecX scale = inertialParameterScale(model), pi0 = inertialParameters(model);
  Data data(model);
  MatX y, Ys(settings.samples * n, P);
  VecX q(n), qd(n), qdd(n), a(model.m + model.p);

  // cost = 1 + log10(cond) when every limit holds; else 11 + that + 100 (the mean violation: the
  // joints' and speeds' excess relative to range and limit, the fraction of samples without
  // feasible tensions, J's singular value short of its bound), so any feasible trajectory beats
  // every infeasible one.
  auto cost = [&](const VecX& theta, double& condition) {
    JointFourier traj(coefficientsOf(theta, settings, start));
    double violation = 0.0;
    // The joint and speed limits and the singularities on a grid kLimitRefinement times finer (a
    // peak between the samples would pass unseen: a 100-sample grid missed an elbow crossing
    // straight, sigma_min(J) 1e-6); the regressor and the tensions at the samples.
    for (int i = 0; i < settings.samples * kLimitRefinement; ++i) {
      traj.evaluate(i * settings.period / (settings.samples * kLimitRefinement), q, qd, qdd);
      for (int j = 0; j < n; ++j) {
        violation += std::max({0.0, q[j] - hi[j], lo[j] - q[j]}) / (model.qMax[j] - model.qMin[j]) / kLimitRefinement;
        violation += std::max(0.0, std::abs(qd[j]) - settings.maxJointSpeed) / settings.maxJointSpeed / kLimitRefinement;
      }
      linkPoses(model, data, q);
      violation += std::max(0.0, settings.minJacobianSigma - jacobianSigma(model, data)) / settings.minJacobianSigma /
                   kLimitRefinement;
    }
    for (int k = 0; k < settings.samples; ++k) {
      traj.evaluate(k * settings.period / settings.samples, q, qd, qdd);
      scaledRegressorRows(model, data, scale, q, qd, qdd, y, Ys, k);
      const VecX tau = y * pi0;
      if (dist->solve(data.B, tau, a) != DistributionStatus::Optimal) violation += 1.0;
    }
    violation /= settings.samples;
    condition = conditionNumber(Ys, rank);
    const double c = std::isfinite(condition) ? 1.0 + std::log10(condition) : 1e3;
    return violation > 0.0 ? kInfeasibleCost + c + 100.0 * violation : c;
  };

  const int dim = 2 * n * (H - 1);
  std::mt19937_64 rng(settings.seed);
  std::normal_distribution<double> g(0.0, settings.initialAmplitude);
  VecX theta0(dim);
  for (int i = 0; i < dim; ++i) theta0[i] = g(rng);
  const VecX lower = VecX::Constant(dim, -settings.maxJointSpeed), upper = VecX::Constant(dim, settings.maxJointSpeed);
  ExcitationResult out;
  out.rank = rank;
  const BatchFunction evaluate = [&](const std::vector<VecX>& thetas, int iteration) {
    std::vector<Evaluation> batch;
    for (const VecX& t : thetas) {
      Evaluation e;
      e.index = out.evaluations++;
      e.iteration = iteration;
      e.theta = t;
      e.success = true;
      e.plannedSteps = 1;
      double condition = 0.0;
      e.PE = cost(t, condition);
      if (e.index == 0) out.initialCondition = condition;
      batch.push_back(std::move(e));
    }
    return batch;
  };
  LearningSettings search = settings.search;
  search.rhoC = search.rhoD = 0.0;
  search.normalisation = LearningSettings::Normalisation::RunningBest;
  out.search = optimiseTheta(search, theta0, lower, upper, false, settings.seed, evaluate);
  out.coefficients = coefficientsOf(out.search.thetaStar, settings, start);
  out.cost = cost(out.search.thetaStar, out.condition);
  out.feasible = out.cost < kInfeasibleCost;
  return out;
}

}  // namespace trispace
