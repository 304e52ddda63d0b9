#pragma once
// Excitation trajectories for dynamic identification (docs/calibration.md, "Excitation
// trajectory"): the coefficients of a joint Fourier series (trajectory/fourier.hpp) chosen to
// minimise the condition number of the stacked, column-scaled inertial regressor over one period,
// subject to the joint limits, a joint speed limit, a distance from singularities and cable
// tensions feasible along the path
// (the model's own dynamics, tensions within [f_min, f_max] narrowed by a margin, by the exact
// tension distribution). The search is the library's pattern search (or particle swarm) of
// learning/, on the cost log10(cond) + a penalty per violation.

#include <cstdint>
#include <vector>

#include "trispace/control/tension_distribution.hpp"
#include "trispace/learning/learning.hpp"
#include "trispace/learning/settings.hpp"
#include "trispace/trajectory/fourier.hpp"

namespace trispace {

struct ExcitationSettings {
  int harmonics = 4;         // H per joint
  double period = 10.0;      // s
  int samples = 100;         // per period, where the cost (condition and limits) is evaluated
  Eigen::VectorXd start;     // q(0) (empty: the model's q_initial)
  double jointMargin = 0.15;     // fraction of each joint's range kept clear at both limits
  double maxJointSpeed = 1.0;    // rad/s (or m/s), every joint (the model gives no speed limit)
  double tensionMargin = 0.1;    // fraction of [f_min, f_max] kept clear at both bounds
  // The smallest singular value of the operational Jacobian J kept along the path (m/rad): the
  // controller tracks the path's forward kinematics, and through a singularity (BMArm's straight
  // elbow) it follows the other branch, not the series.
  double minJacobianSigma = 0.05;
  DistributionMethod distribution = DistributionMethod::MinInfinityNorm;  // exact: Infeasible is proved
  double initialAmplitude = 0.05;  // rad/s: the seeded random start's coefficient spread
  // The search: method, iterations, step (rad/s) and min_step of learning's settings.
  LearningSettings search = defaultSearch();
  std::uint64_t seed = 1;

  static LearningSettings defaultSearch() {
    LearningSettings s;
    s.iterations = 60;
    s.step = 0.1;
    s.minStep = 1e-3;
    s.rhoC = s.rhoD = 0.0;  // the cost goes in P_E alone
    return s;
  }
};

// What a trajectory does to the identification and to the limits, on a grid.
struct ExcitationCheck {
  double condition = 0.0;        // sigma_1 / sigma_r of the column-scaled stacked regressor
  int rank = 0;                  // r: the model's structural rank (identifiable combinations)
  double jointExcess = 0.0;      // the largest step beyond [q_min, q_max] (0 within; no margin)
  double speedExcess = 0.0;      // the largest |qdot| beyond maxJointSpeed
  int infeasibleSamples = 0;     // samples where no tension in [f_min, f_max] (no margin) exists
  double minJacobianSigma = 0.0; // the smallest singular value of J along the path
  int samples = 0;
};

// The condition and the limits of a joint trajectory, sampled every `step` seconds over its
// duration: joint limits as the model gives them, the speed limit of the settings, tensions
// within the model's [f_min, f_max] (the margins are the design's, not checked here).
ExcitationCheck checkExcitation(const Model& model, const Trajectory& joint, const ExcitationSettings& settings,
                                double step, int rank);

struct ExcitationResult {
  FourierCoefficients coefficients;
  double initialCondition = 0.0, condition = 0.0;  // on the design grid, at the start and the end
  double cost = 0.0;
  bool feasible = false;  // every limit held on the design grid (else the cost is the least violation found)
  int rank = 0;
  int evaluations = 0;
  LearningResult search;
};

// Throws ConfigError on settings that cannot work (harmonics < 2, samples too few for the
// parameters, a start outside the limits' margins).
ExcitationResult designExcitation(const Model& model, const ExcitationSettings& settings);

}  // namespace trispace
