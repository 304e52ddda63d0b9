#pragma once
// Sensing and state estimation (paper Section IV-D, Fig. 2): cable-length feedback with additive
// white Gaussian noise, active-joint encoders, forward kinematics from the cable lengths, and a
// velocity estimate. All allocation-free after construction.

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cstdint>
#include <memory>
#include <random>

#include "trispace/model/data.hpp"
#include "trispace/sim/kalman.hpp"

namespace trispace {

struct ForwardKinematicsSettings {
  int maxIterations = 30;
  double tolerance = 1e-13;      // m: done when ||s1(q) - l|| falls below it (exact lengths)
  double stepTolerance = 1e-11;  // done when the step falls below it (noisy, inconsistent lengths)
  double damping = 1e-9;         // initial Levenberg-Marquardt damping (relative to max diag J^T J)
};

struct FkResult {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;  // ||s1(q) - l|| at the returned q
};

// What forward kinematics can say about the pose it returned, judged against the sensors' noise.
enum class FkStatus {
  Converged,            // a least-squares pose, its residual what the noise explains
  NotConverged,         // the iteration stopped without reaching a minimum
  InconsistentLengths,  // a minimum, but its residual far above what the noise explains
  NotObservable,        // the passive joints' cable Jacobian is (numerically) rank-deficient
};
const char* fkStatusName(FkStatus status);

// The noise forward kinematics is judged against: the std of each cable length and of each active
// joint's encoder (the active joints are set to their encoder values).
struct FkNoise {
  double lengthStd = 0.0;   // m
  double encoderStd = 0.0;  // rad or m
};

// The linearised uncertainty of a forward-kinematics pose (ForwardKinematicsSolver::analyse).
struct FkUncertainty {
  FkStatus status = FkStatus::NotConverged;
  // lambda_min / lambda_max of Jp^T Jp (Jp: the passive columns of L); 1 with no passive dof.
  double reciprocalCondition = 0.0;
  // ||s1(q) - l||^2 / (sigma_l^2 (m - n_passive)): about 1 when the noise explains the residual
  // (its chi-square mean); NaN with sigma_l = 0 or no redundancy.
  double normalisedResidual = 0.0;
};

struct FkAnalysisSettings {
  double minReciprocalCondition = 1e-12;  // below it: NotObservable
  // Above this normalised residual: InconsistentLengths. With consistent lengths it is chi2(k)/k,
  // k = m - n_passive, which passes 10 with probability 1.6e-3 at k = 1 and < 1e-9 at k >= 8.
  double maxNormalisedResidual = 10.0;
};

// q from cable lengths: minimises ||s1(q) - l||^2 over the passive dofs (the active ones are
// fixed to given values) by Levenberg-Marquardt, warm-started at the q passed in.
class ForwardKinematicsSolver {
 public:
  ForwardKinematicsSolver(const Model& model, const ForwardKinematicsSettings& settings = {});
  FkResult solve(const VecX& lengths, const VecX& activeValues, VecX& q) noexcept;
  // The pose q (a result of solve() from `lengths`) judged against the noise: its status and the
  // covariance of q (covariance()), linearised at q. With dq_p = G (dl - La dq_a),
  // G = (Jp^T Jp)^-1 Jp^T: cov(q_p) = G (sigma_l^2 I + sigma_e^2 La La^T) G^T = sigma_l^2
  // (Jp^T Jp)^-1 + ..., which is (J^T R^-1 J)^-1 for the passive dofs when the encoders are exact;
  // cov(q_a) = sigma_e^2 I; cov(q_p, q_a) = -sigma_e^2 G La. Allocation-free.
  const FkUncertainty& analyse(const VecX& lengths, const VecX& q, const FkResult& result, const FkNoise& noise,
                               const FkAnalysisSettings& settings = {}) noexcept;
  // n x n, in the model's dof order; NaN where the pose is NotObservable.
  const MatX& covariance() const { return covariance_; }
  const FkUncertainty& uncertainty() const { return uncertainty_; }
  const std::vector<int>& passiveDofs() const { return passive_; }

 private:
  const Model& model_;
  ForwardKinematicsSettings settings_;
  Data data_;
  std::vector<int> passive_;
  MatX Jp_, JtJ_;
  VecX residual_, step_, grad_, qTrial_, lTrial_;
  Eigen::LLT<MatX> llt_;
  // analyse()
  Eigen::SelfAdjointEigenSolver<MatX> eig_;
  MatX G_, GLa_, covariance_;
  FkUncertainty uncertainty_;
};

enum class EstimatorType {
  FiniteDifference,  // q by forward kinematics, qdot by a backward difference (optionally low-passed)
  Kalman,            // the extended Kalman filter over [q; qdot] (JointStateKalmanFilter)
};

struct SensingSettings {
  bool perfect = false;          // estimate = the true state (no sensing, no FK)
  EstimatorType estimator = EstimatorType::FiniteDifference;
  KalmanSettings kalman;         // with EstimatorType::Kalman
  // The arm's own sensors the filter fuses (joint encoders, motion capture, a gyro; from the
  // experiment's robot section). The finite difference uses none of them.
  ArmSensing arm;
  double lengthNoiseStd = 0.0;   // m, additive white Gaussian noise on each cable length
  double encoderNoiseStd = 0.0;  // rad or m, on each active joint
  // Velocity: backward difference of the estimated q, low-pass filtered with this cut-off
  // (first order; 0 = no filter).
  double velocityCutoffHz = 0.0;
  ForwardKinematicsSettings fk;
};

// The sensors of a robot: cable lengths with additive white Gaussian noise and active-joint
// encoders with their own, drawn from one stream (lengths first, then encoders, every sample).
class Sensor {
 public:
  Sensor(const Model& model, const SensingSettings& settings);
  void reset(std::uint64_t seed);
  // A sample at the true state qTrue: m lengths and p active-joint values.
  void measure(const VecX& qTrue, VecX& lengths, VecX& active) noexcept;

 private:
  const Model& model_;
  SensingSettings settings_;
  Data data_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// Why a run stops when the state estimate failed (StateEstimator::failureReason()).
inline constexpr const char* kForwardKinematicsFailure =
    "state estimation: forward kinematics from the cable lengths did not converge";
inline constexpr const char* kKalmanFailure =
    "state estimation: the Kalman filter's update failed numerically (innovation covariance not positive "
    "definite, or a non-finite state)";

// The state estimate from measured cable lengths and encoders, by the estimator the settings name.
// FiniteDifference: q by forward kinematics (warm-started at the last estimate) and qdot by
// differencing, optionally low-pass filtered. The difference spans at least minVelocityGap
// seconds (0 unless set): a sample that comes sooner after the last one the velocity was taken
// from moves q only, since the sensors' noise divided by a short gap would swamp the velocity
// (online, samples may come a millisecond apart).
// Kalman: the filter predicts over each sample's own interval, which weighs a sample that comes
// soon after the last as little as it deserves; the minimum gap plays no part.
class StateEstimator {
 public:
  StateEstimator(const Model& model, const SensingSettings& settings);
  // Starts a run at the known initial state.
  void reset(const VecX& q0, const VecX& qdot0);
  // A new sample taken dt after the previous one. Returns false when forward kinematics did not
  // converge, or the filter failed numerically (the estimate is then kept finite).
  bool estimate(const VecX& lengths, const VecX& active, double dt, const ArmSample& arm = {}) noexcept;
  // The controller's commanded acceleration, the Kalman filter's process input for the next
  // sample (the finite difference ignores it).
  void setCommandedAcceleration(const VecX& qdd) noexcept {
    if (kalman_) kalman_->setInput(qdd);
  }
  // Why estimate() returned false, for the run's failure.
  const char* failureReason() const { return kalman_ ? kKalmanFailure : kForwardKinematicsFailure; }
  // The filter, with EstimatorType::Kalman (and not perfect sensing); else null.
  const JointStateKalmanFilter* kalman() const { return kalman_.get(); }
  // Perfect sensing: the estimate is the true state.
  void setExact(const VecX& q, const VecX& qdot);
  void setMinVelocityGap(double seconds) { minVelocityGap_ = seconds; }

  const VecX& q() const { return q_; }
  const VecX& qdot() const { return qdot_; }
  const FkResult& lastFk() const { return fkResult_; }

 private:
  SensingSettings settings_;
  ForwardKinematicsSolver fk_;
  VecX q_, qdot_, qPrev_;
  VecX qBase_;                  // where the next velocity difference starts...
  double sinceBase_ = 0.0;      // ...and the time since
  double minVelocityGap_ = 0.0;
  FkResult fkResult_;
  std::unique_ptr<JointStateKalmanFilter> kalman_;
};

}  // namespace trispace
