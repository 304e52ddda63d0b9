#pragma once
// Dynamic identification (docs/calibration.md, "Dynamic identification"): the links' masses,
// centres of mass and inertias from joint states and measured tensions (and active efforts).
// The rigid-body dynamics M qdd + C + G = B a is linear in the ten standard parameters of each
// link, pi_k = [m, m c, I about the link origin] (link frame):
//   tau = Y(q, qdot, qdd) pi,   tau measured as B(q) a.
// Identifiability first: the SVD of the stacked, weighted and column-scaled regressor says which
// combinations of pi (the base parameters) the data fix; the others are held at the prior by a
// stiff prior term and reported, never fitted. The fit is physically consistent by construction:
// each link's pseudo-inertia is U U^T with U upper triangular in the log-Cholesky parameters of
// Rucker & Wensing (2022), so the mass is positive and the inertia about the centre of mass
// positive definite (and satisfies the triangle inequalities); Levenberg-Marquardt on the
// weighted residuals.

#include <cstdint>
#include <string>
#include <vector>

#include "trispace/model/data.hpp"
#include "trispace/kinematics/kinematics.hpp"

namespace trispace {

constexpr int kInertialParameters = 10;  // per link

// The ten standard parameters of every link, link after link:
// [m, m cx, m cy, m cz, Ixx, Iyy, Izz, Ixy, Ixz, Iyz], I about the link origin in the link frame
// (tensor entries, Ixy = I(0, 1)).
VecX inertialParameters(const Model& model);
// The model with its links' parameters set from pi (com = h / m, inertia moved to the com).
// Throws ModelError when a link's mass is not positive or its inertia about the com not
// positive semi-definite.
Model withInertialParameters(const Model& model, const VecX& pi);
// The scale each parameter is compared in: per link its mass, its mass times its length (the
// first moments) and its mass times its length squared (the inertias); the length is how far the
// link's mass lies from its origin, at least 5 cm.
VecX inertialParameterScale(const Model& model);
// "upper_arm.m", "upper_arm.mcx", ..., "upper_arm.Iyz".
std::vector<std::string> inertialParameterNames(const Model& model);

// Y (n x 10 numLinks) with M qdd + C + G = Y pi at (q, qdot, qdd). Uses data as scratch
// (updateDynamics at (q, qdot), then the Newton-Euler accelerations); data.B is left valid.
void inertialRegressor(const Model& model, Data& data, ConstVecRef q, ConstVecRef qdot, ConstVecRef qdd, MatX& Y);

// Zero-phase Savitzky-Golay differentiation of uniformly sampled rows (each column a signal):
// a least-squares polynomial of `order` over a centred window of `window` (odd) samples, its
// value, first and second derivative at the centre. Rows within window/2 of either end are
// not computed (left as NaN).
void savitzkyGolay(const MatX& x, double dt, int window, int order, MatX& value, MatX& rate, MatX& accel);

struct IdentificationSamples {
  MatX q, qdot, qdd;  // N x n: the estimate and its zero-phase derivatives
  MatX tensions;      // N x m: measured (and smoothed alike), N
  MatX efforts;       // N x p: active efforts (N or N m)
  std::vector<std::string> sources;  // per sample: "file:line"
};

struct IdentificationSettings {
  int window = 11;        // samples of the Savitzky-Golay window (odd)
  // s: how long after the joint state the logged tensions are centred (a load cell whose
  // converter averages, robot.sensors.load_cells.average: its averaging length). The tension of
  // row k + delay / dt is paired with the state of row k, and with the acceleration of the same
  // window, the second difference of q over +-delay (docs/calibration.md); 0: instantaneous
  // tensions, paired with the Savitzky-Golay acceleration.
  double tensionDelay = 0.0;
  int order = 3;          // its polynomial order
  // A combination is held (unidentifiable) when its singular value, in the column-scaled
  // regressor, is below relativeRank times the largest, or when the data fix it no better than
  // maxRelativeSigma (one standard deviation, relative to the parameter scale).
  double relativeRank = 1e-4;
  double maxRelativeSigma = 0.05;
  // The held combinations' prior term, relative to the weakest identified singular value
  // (docs/calibration.md: with 1e3, the physical constraint pulled a fixed combination 8 sigma off).
  double heldWeight = 1e-2;
  int covarianceBatch = 1;   // windows per batch of the cluster-robust covariance
  int maxIterations = 1000;
  double tolerance = 1e-12;  // relative change of the cost that ends the iterations
};

struct InertialParameter {
  std::string name;
  int link = 0, index = 0;  // 0-based link, 0..9 within it
  double prior = 0.0, estimate = 0.0, sigma = 0.0;
  bool identifiable = false;  // the parameter alone lies in the identified subspace
};

struct BaseParameter {  // an identified combination: value = vector . (pi / scale)
  VecX vector;          // unit, over the scaled parameters
  double singularValue = 0.0;  // relative to the largest
  double prior = 0.0, estimate = 0.0, sigma = 0.0;
  double unconstrained = 0.0;  // the least-squares value before the physical-consistency constraint
};

struct IdentificationResult {
  std::vector<InertialParameter> parameters;
  std::vector<BaseParameter> base;  // the identified combinations
  std::vector<BaseParameter> held;  // the held ones (estimate = prior; sigma: what the data would give)
  VecX scale;                       // per parameter: the scale the combinations are taken in
  MatX covariance;                  // P x P, of pi (the identified subspace's; zero along the held)
  MatX baseCovariance;              // K x K, of the identified combinations (base order)
  VecX rmsBefore, rmsAfter;         // per joint, of tau - Y pi, at the prior and at the estimate
  VecX jointSigma;                  // per joint: the residual standard deviation used as weight
  double varianceFactor = 1.0;
  // How well the run excites the model: the condition number of the column-scaled regressor
  // (unweighted) over the structurally identifiable combinations (structuralRank).
  double condition = 0.0;
  int structuralRank = 0;
  double unconstrainedDistance = 0.0;  // |pi_lm - pi_ls| in scaled units: 0 unless a constraint acts
  int samples = 0, iterations = 0;
  bool converged = false;
  Model model;  // the corrected model
};

// The number of base (identifiable) combinations of the model's inertial parameters: the rank of
// the column-scaled regressor stacked over 400 random states (seeded), at 1e-9 of the largest
// singular value.
int structuralRank(const Model& model, std::uint64_t seed = 1);

// The condition number sigma_1 / sigma_rank of a stacked, column-scaled regressor Ys (infinity
// when sigma_rank is zero), and of the one over the samples (rows of q, qdot, qdd): how well a
// run excites the base combinations (docs/calibration.md, "Excitation trajectory").
double conditionNumber(const MatX& Ys, int rank);
double regressorCondition(const Model& model, const MatX& q, const MatX& qdot, const MatX& qdd, int rank);

// Base combinations of pi, given a scale: value = V^T (pi / scale).
VecX baseValues(const IdentificationResult& result, const VecX& pi);

// Throws ConfigError naming the problem: too few samples, no excitation (nothing identifiable).
IdentificationResult identifyInertia(const Model& model, const IdentificationSamples& samples,
                                     const IdentificationSettings& settings);

}  // namespace trispace
