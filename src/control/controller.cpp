#include "trispace/control/controller.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "trispace/dynamics/dynamics.hpp"
#include "trispace/model/linalg.hpp"
#include "trispace/model/spatial.hpp"

namespace trispace {

const char* stepStatusName(StepStatus status) {
  switch (status) {
    case StepStatus::Ok: return "ok";
    case StepStatus::QpInfeasible: return "qp_infeasible";
    case StepStatus::QpMaxIterations: return "qp_max_iterations";
    case StepStatus::QpFailed: return "qp_failed";
    case StepStatus::InvalidInput: return "invalid_input";
    case StepStatus::NumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

StepOutput::StepOutput(const Model& model)
    : qdd(VecX::Zero(model.n)),
      a(VecX::Zero(model.m + model.p)),
      e(VecX::Zero(model.r)),
      edot(VecX::Zero(model.r)),
      x(VecX::Zero(model.r)) {}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// h = scale P^T P for the reduced QP's Hessian, from Pt = P^T: the lower triangle by axpys down
// Pt's contiguous columns, then mirrored, so h is symmetric to the bit and costs half the full
// product (the SpiderArm's 14 x 14 from 14 x 12). Never allocates.
void gramOfRows(const MatX& pt, double scale, MatX& h) noexcept {
  const Eigen::Index rows = pt.rows(), cols = pt.cols(), ps = pt.outerStride(), hs = h.outerStride();
  const double* P = pt.data();
  double* H = h.data();
  for (Eigen::Index j = 0; j < rows; ++j) {
    double* hj = H + j * hs;
    for (Eigen::Index i = j; i < rows; ++i) hj[i] = 0.0;
    for (Eigen::Index k = 0; k < cols; ++k) {
      const double* pk = P + k * ps;
      const double pjk = pk[j];
      for (Eigen::Index i = j; i < rows; ++i) hj[i] += pk[i] * pjk;
    }
    for (Eigen::Index i = j; i < rows; ++i) hj[i] *= scale;
  }
  for (Eigen::Index j = 0; j < rows; ++j)
    for (Eigen::Index i = j + 1; i < rows; ++i) H[j + i * hs] = H[i + j * hs];
}

VecX orDefault(const VecX& v, int size, double value, const char* name) {
  if (v.size() == 0) return VecX::Constant(size, value);
  if (v.size() != size)
    throw ConfigError(std::string("controller.") + name + ": expected " + std::to_string(size) + " values, got " +
                      std::to_string(v.size()));
  if (!v.allFinite() || (v.array() <= 0.0).any())
    throw ConfigError(std::string("controller.") + name + ": every value must be positive and finite");
  return v;
}

// Rows of operational space s: [first, first + position rows) are positions, then 3 orientation
// rows unless it is a position space.
int positionRows(const OperationalSpace& op) {
  if (op.kind == OpSpaceKind::Orientation) return 0;
  return op.dim() - (op.kind == OpSpaceKind::Pose ? 3 : 0);
}

}  // namespace

VecX restingActuation(const Model& model) {
  VecX a(model.m + model.p);
  for (int i = 0; i < a.size(); ++i) a[i] = std::min(model.aMax[i], std::max(model.aMin[i], 0.0));
  return a;
}

ControllerSettings withSharedDefaults(const Model& model, const ControllerSettings& settings) {
  if (model.r == 0) throw ConfigError("controller: the model has no operational space to track");
  if (!(settings.pinvEpsilon > 0.0) || !(settings.pinvDamping > 0.0))
    throw ConfigError("controller.pinv: epsilon and damping must be positive");
  ControllerSettings s = settings;
  s.kp = orDefault(settings.kp, model.r, 200.0, "kp");
  s.kd = orDefault(settings.kd, model.r, 28.0, "kd");
  s.wq = orDefault(settings.wq, model.n, 1.0, "wq");
  s.wa = orDefault(settings.wa, model.m + model.p, 1.0, "wa");
  return s;
}

Vec3 rotationLog(const Mat3& r) {
  Eigen::Quaterniond q(r);
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();  // small angle: log ~ 2 v
  return (2.0 * std::atan2(s, q.w()) / s) * q.vec();
}

Vec3 orientationError(const Vec3& eulerDesired, const Mat3& actual) {
  return rotationLog(eulerXYZToRotation(eulerDesired) * actual.transpose());
}

void operationalError(const Model& model, const Data& data, const VecX& xDesired, Eigen::Ref<VecX> e) {
  for (size_t s = 0; s < model.opSpaces.size(); ++s) {
    const OperationalSpace& op = model.opSpaces[s];
    const int start = model.opRowStart[s];
    const int pos = positionRows(op);
    for (int i = start; i < start + pos; ++i) e[i] = xDesired[i] - data.x[i];
    if (op.kind != OpSpaceKind::Position)
      e.segment<3>(start + pos) = orientationError(xDesired.segment<3>(start + pos), data.R[op.link - 1]);
  }
}

ReactiveController::ReactiveController(const Model& model, const ControllerSettings& settings)
    : model_(model),
      settings_(withSharedDefaults(model, settings)),
      data_(model),
      manipulability_(model, true),
      problem_(model.n + model.m + model.p, model.n, 3),
      solver_(model.n + model.m + model.p, model.n, 3, settings.qp),
      result_(model.n + model.m + model.p, model.n, 3),
      reduced_(model.m + model.p, 0, 3),
      reducedSolver_(model.m + model.p, 0, 3, settings.qp),
      reducedResult_(model.m + model.p, 0, 3),
      Pt_(MatX::Zero(model.m + model.p, model.n)),
      g_(VecX::Zero(model.n)),
      target_(VecX::Zero(model.n)),
      lastFeasible_(restingActuation(model)),
      wqInv_(VecX::Zero(model.n)),
      b_(VecX::Zero(model.r)),
      y_(VecX::Zero(model.n)),
      dy_(VecX::Zero(model.n)),
      qddT_(VecX::Zero(model.n)),
      qddA_(VecX::Zero(model.n)),
      tmpN_(VecX::Zero(model.n)),
      pinv_(model.r, model.n, settings.pinvEpsilon, settings.pinvDamping) {
  if (!(settings.nullSpaceKp >= 0.0) || !(settings.nullSpaceKd >= 0.0) || !std::isfinite(settings.nullSpaceKp) ||
      !std::isfinite(settings.nullSpaceKd))
    throw ConfigError("controller.null_space: kp and kd must be finite and >= 0");
  wqInv_ = settings_.wq.cwiseInverse();

  if (settings.manipulability.common.enabled) {
    if (static_cast<int>(manipulability_.cableDofs().size()) >= model.m)
      throw ConfigError("controller.manipulability: K(q) needs more cables (m = " + std::to_string(model.m) +
                        ") than cable-driven dofs (" + std::to_string(manipulability_.cableDofs().size()) + ")");
    terms_.push_back(std::make_unique<ManipulabilityTerm>(model, settings.manipulability));
    manipulabilityIsTerm_ = true;
  }
  if (settings.interference.common.enabled) {
    auto term = std::make_unique<InterferenceTerm>(model, settings.interference);
    interference_ = term.get();
    terms_.push_back(std::move(term));
  }
  if (settings.jointLimits.common.enabled) terms_.push_back(std::make_unique<JointLimitTerm>(model, settings.jointLimits));

  // Constant parts of the QP: qdd is free, a is bounded.
  const int n = model.n;
  problem_.lb.head(n).setConstant(-kInf);
  problem_.ub.head(n).setConstant(kInf);
  problem_.lb.tail(model.m + model.p) = model.aMin;
  problem_.ub.tail(model.m + model.p) = model.aMax;
  problem_.H.setZero();
  problem_.c.setZero();
  reduced_.lb = model.aMin;
  reduced_.ub = model.aMax;
  // The full QP costs about n (n + m + p)^2 per step to take in its n equalities; the reduced one
  // n (m + p)^2 to form P^T P and (m + p)^3 / 3 to factorise it. The reduced one wins for robots
  // with few cables per dof (BMArm, SpiderArm), the full one for many (the 8S neck): measured in
  // docs/performance.md.
  const double nv = model.n + model.m + model.p, na = model.m + model.p;
  switch (settings.qpFormulation) {
    case QpFormulation::Automatic: reducedQp_ = n * na * na + na * na * na / 3.0 < n * nv * nv; break;
    case QpFormulation::Full: reducedQp_ = false; break;
    case QpFormulation::Reduced: reducedQp_ = true; break;
  }
  lastProblem_ = reducedQp_ ? &reduced_ : &problem_;
  lastResult_ = reducedQp_ ? &reducedResult_ : &result_;
}

VecX ReactiveController::defaultTheta(const Model& model, double alpha, double beta) {
  VecX theta = VecX::Zero(model.n + 2);
  theta[model.n] = std::log(alpha);
  theta[model.n + 1] = beta > 0.0 ? std::log(beta) : -kInf;
  return theta;
}

void ReactiveController::reset() {
  warm_ = reducedWarm_ = false;
  solver_.resetWarmStart();
  reducedSolver_.resetWarmStart();
  manipulability_.resetWarmStart();
  for (auto& term : terms_) term->reset();
  lastAlpha_ = lastBeta_ = -1.0;
  lastFeasible_ = restingActuation(model_);
}

void operationalPdLaw(const Model& model, const Data& d, const Reference& ref, const VecX& kp, const VecX& kd,
                      Eigen::Ref<VecX> e, Eigen::Ref<VecX> edot, Eigen::Ref<VecX> b) {
  // Row by row; orientation rows work with rotation vectors and angular velocities.
  operationalError(model, d, ref.x, e);
  for (size_t s = 0; s < model.opSpaces.size(); ++s) {
    const OperationalSpace& op = model.opSpaces[s];
    const int start = model.opRowStart[s];
    const int pos = positionRows(op);
    for (int i = start; i < start + pos; ++i) {
      edot[i] = ref.xd[i] - d.Jtask.row(i).dot(d.qdot);
      b[i] = ref.xdd[i] - d.Jtaskdot_qdot[i];
    }
    if (op.kind != OpSpaceKind::Position) {
      const int o = start + pos;
      const Vec3 eta = ref.x.segment<3>(o), etaDot = ref.xd.segment<3>(o), etaDdot = ref.xdd.segment<3>(o);
      const Mat3 E = eulerXYZRateMatrix(eta);
      const Vec3 wd = E * etaDot;
      const Vec3 wdDot = E * etaDdot + eulerXYZRateMatrixDot(eta, etaDot) * etaDot;
      edot.segment<3>(o) = wd - d.Jtask.middleRows<3>(o) * d.qdot;
      b.segment<3>(o) = wdDot - d.Jtaskdot_qdot.segment<3>(o);
    }
  }
  b += kd.cwiseProduct(edot) + kp.cwiseProduct(e);
}

bool beginStep(const Model& model, StepOutput& out) noexcept {
  out.hardRows = 0;
  out.hardRowMask = 0;
  out.qpIterations = 0;
  out.activeBounds = 0;
  // An output sized for another model cannot even receive the fallback.
  return out.qdd.size() == model.n && out.a.size() == model.m + model.p && out.e.size() == model.r &&
         out.edot.size() == model.r && out.x.size() == model.r;
}

StepStatus finishStep(std::chrono::steady_clock::time_point start, StepStatus status, StepOutput& out) noexcept {
  out.status = status;
  out.stepTimeUs = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  return status;
}

bool validStepInputs(const Model& model, const VecX& q, const VecX& qdot, const Reference& ref, double Ts) noexcept {
  const int n = model.n;
  const bool sizesOk = q.size() == n && qdot.size() == n && ref.x.size() == model.r && ref.xd.size() == model.r &&
                       ref.xdd.size() == model.r;
  return sizesOk && q.allFinite() && qdot.allFinite() && ref.x.allFinite() && ref.xd.allFinite() &&
         ref.xdd.allFinite() && std::isfinite(Ts) && Ts > 0.0;
}

bool updateModelChecked(const Model& model, Data& data, const VecX& q, const VecX& qdot) noexcept {
  updateModel(model, data, q, qdot);
  return data.M.allFinite() && data.x.allFinite() && data.Mllt.info() == Eigen::Success;
}

void fallbackActuation(const Model& model, Data& data, const VecX& lastFeasible, StepStatus status, bool modelValid,
                       StepOutput& out) noexcept {
  out.status = status;
  out.a = lastFeasible.cwiseMax(model.aMin).cwiseMin(model.aMax);
  if (modelValid) {
    forwardDynamics(model, data, out.a, out.qdd);
    if (!out.qdd.allFinite()) out.qdd.setZero();
  } else {
    // Nothing of this step could be computed: no stale diagnostics either.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.qdd.setZero();
    out.e.setConstant(nan);
    out.edot.setConstant(nan);
    out.x.setConstant(nan);
    out.manipulability = out.minDistance = out.gt = out.gf = out.ga = nan;
  }
}

DampedPseudoInverse::DampedPseudoInverse(int r, int n, double epsilon, double damping)
    : epsilon_(epsilon),
      damping_(damping),
      Jw_(MatX::Zero(r, n)),
      JWJ_(MatX::Zero(r, r)),
      work_(r, r),
      vectors_(r, r),
      values_(r),
      tmp_(VecX::Zero(r)),
      llt_(r) {}

void DampedPseudoInverse::factor(const MatX& J, const VecX& wInv) noexcept {
  Jw_ = J * wInv.asDiagonal();
  JWJ_.noalias() = Jw_.lazyProduct(J.transpose());
  // sigma_min < epsilon exactly when J W^-1 J^T - epsilon^2 I is not positive definite: one small
  // Cholesky decides, and the eigen-decomposition is needed only near a singularity.
  const double eps2 = epsilon_ * epsilon_;
  work_ = JWJ_;
  work_.diagonal().array() -= eps2;
  llt_.compute(work_);
  if (llt_.info() != Eigen::Success) {
    work_ = JWJ_;
    symmetricEigen(work_, values_, vectors_);
    const double sigmaMin = std::sqrt(std::max(0.0, values_[0]));
    if (sigmaMin < epsilon_) {
      const double ratio = sigmaMin / epsilon_;
      JWJ_.diagonal().array() += damping_ * damping_ * (1.0 - ratio * ratio);
    }
  }
  llt_.compute(JWJ_);
}

void DampedPseudoInverse::apply(const VecX& b, VecX& y) noexcept {
  tmp_ = b;
  llt_.solveInPlace(tmp_);
  y.noalias() = Jw_.transpose() * tmp_;
}

void DampedPseudoInverse::subtractRangePart(const MatX& J, const VecX& v, VecX& out) noexcept {
  tmp_.noalias() = J * v;
  llt_.solveInPlace(tmp_);
  out.noalias() -= Jw_.transpose() * tmp_;
}

void ReactiveController::trackingTarget(const Reference& ref, const VecX& theta, StepOutput& out) noexcept {
  const Model& model = model_;
  Data& d = data_;
  out.x = d.x;
  // The PD law b (eq 18), then y = W^-1 J^T (J W^-1 J^T + lambda^2 I)^-1 b (eqs 20, 22).
  operationalPdLaw(model, d, ref, settings_.kp, settings_.kd, out.e, out.edot, b_);
  pinv_.factor(d.Jtask, wqInv_);
  pinv_.apply(b_, y_);
  // qdd_T = y + (I - J_W+ J) D y (eq 23), and the null-space stabilisation when it is on.
  dy_ = theta.head(model.n).cwiseProduct(y_);
  if (settings_.nullSpaceKp != 0.0 || settings_.nullSpaceKd != 0.0) {
    dy_.noalias() -= settings_.nullSpaceKd * d.qdot;
    dy_.noalias() -= settings_.nullSpaceKp * (d.q - model.qInitial);
  }
  qddT_ = y_ + dy_;
  pinv_.subtractRangePart(d.Jtask, dy_, qddT_);
}

void ReactiveController::fallback(StepStatus status, bool modelValid, StepOutput& out) noexcept {
  fallbackActuation(model_, data_, lastFeasible_, status, modelValid, out);
}

qp::Status ReactiveController::solveReduced(double alpha, double beta, int n) noexcept {
  // qdd = P a - g from M qdd + C + G = B a, with the factor of M the model update computed.
  // Held transposed, Pt = B^T M^-1 ((m + p) x n): the solve and the products below then run down
  // contiguous columns of m + p entries.
  Pt_ = data_.B.transpose();
  choleskySolveRightInPlace(data_.Mllt.matrixLLT(), Pt_);
  g_ = data_.C + data_.G;
  choleskySolveInPlace(data_.Mllt.matrixLLT(), g_);
  // ||qdd - qdd_T||^2 + beta ||qdd - qdd_A||^2 = (1 + beta) ||qdd - target||^2 + const, with
  // target = (qdd_T + beta qdd_A) / (1 + beta); substituted: 1/2 a^T H a + c^T a with
  // H = 2 (1 + beta) P^T P + 2 alpha W_a and c = -2 (1 + beta) P^T (g + target).
  target_ = qddT_;
  if (beta > 0.0) target_ += beta * qddA_;
  target_ /= 1.0 + beta;
  gramOfRows(Pt_, 2.0 * (1.0 + beta), reduced_.H);
  reduced_.H.diagonal() += (2.0 * alpha) * settings_.wa;
  tmpN_ = g_ + target_;
  reduced_.c.noalias() = Pt_ * tmpN_;
  reduced_.c *= -2.0 * (1.0 + beta);
  // Hard rows on qdd, A_q qdd <= b, become (A_q P) a <= b + A_q g.
  reduced_.nin = problem_.nin;
  for (int i = 0; i < problem_.nin; ++i) {
    reduced_.Ain.row(i).transpose().noalias() = Pt_ * problem_.Ain.row(i).head(n).transpose();
    reduced_.bin[i] = problem_.bin[i] + problem_.Ain.row(i).head(n).dot(g_);
  }
  lastProblem_ = &reduced_;
  lastResult_ = &reducedResult_;
  return reducedSolver_.solve(reduced_, reducedResult_, reducedWarm_);
}

qp::Status ReactiveController::solveFull(double alpha, double beta, int n) noexcept {
  // 1/2 z^T H z + c^T z equals V of eq (21) up to a constant. H only changes with theta; the
  // solver then refactorises it, otherwise it reuses the factor.
  if (alpha != lastAlpha_ || beta != lastBeta_) {
    problem_.H.setZero();
    problem_.H.diagonal().head(n).setConstant(2.0 * (1.0 + beta));
    problem_.H.diagonal().tail(model_.m + model_.p) = 2.0 * alpha * settings_.wa;
    lastAlpha_ = alpha;
    lastBeta_ = beta;
  }
  problem_.c.head(n) = -2.0 * qddT_;
  if (beta > 0.0) problem_.c.head(n) -= 2.0 * beta * qddA_;
  problem_.Aeq.leftCols(n) = data_.M;
  problem_.Aeq.rightCols(model_.m + model_.p) = -data_.B;
  problem_.beq = -data_.C - data_.G;
  lastProblem_ = &problem_;
  lastResult_ = &result_;
  return solver_.solve(problem_, result_, warm_);
}

StepStatus ReactiveController::step(const VecX& q, const VecX& qdot, const Reference& ref, const VecX& theta, double Ts,
                                    StepOutput& out) noexcept {
  const auto start = std::chrono::steady_clock::now();
  const Model& model = model_;
  const int n = model.n, na = model.m + model.p;
  auto finish = [&](StepStatus status) { return finishStep(start, status, out); };

  if (!beginStep(model, out)) return finish(StepStatus::InvalidInput);
  const bool finite = validStepInputs(model, q, qdot, ref, Ts) && theta.size() == n + 2 &&
                      theta.head(n + 1).allFinite() && !std::isnan(theta[n + 1]) && theta[n + 1] < 700.0;
  // alpha must keep H within the QP's conditioning: alpha / (1 + beta) in [1e-12, 1e12].
  const double alpha = finite ? std::exp(theta[n]) : 0.0;
  const double beta = finite ? std::exp(theta[n + 1]) : 0.0;  // 0 when ln beta = -inf
  if (!finite || !(alpha >= 1e-12 * (1.0 + beta) && alpha <= 1e12)) {
    fallback(StepStatus::InvalidInput, false, out);
    return finish(StepStatus::InvalidInput);
  }

  if (!updateModelChecked(model, data_, q, qdot)) {
    fallback(StepStatus::InvalidInput, false, out);
    return finish(StepStatus::InvalidInput);
  }

  trackingTarget(ref, theta, out);

  // Avoidance: the avoiding acceleration (eqs 32, 36) and the hard rows (eq 30).
  qddA_.setZero();
  problem_.nin = 0;
  for (size_t t = 0; t < terms_.size(); ++t) {
    AvoidanceTerm& term = *terms_[t];
    term.evaluate(model, data_);
    const AvoidanceState& st = term.state();
    if (beta > 0.0 && st.weight > 0.0) {
      tmpN_ = term.common().k1 * st.gradient - data_.qdot;
      qddA_ += (st.weight / Ts) * tmpN_;
    }
    // A hard row needs a direction: with dh/dq = 0 it would read 0 <= -rate, never feasible.
    if (st.hardActive && problem_.nin < problem_.Ain.rows() && st.gradient.squaredNorm() > 1e-24) {
      const int row = problem_.nin++;
      problem_.Ain.row(row).head(n) = -Ts * st.gradient.transpose();
      problem_.Ain.row(row).tail(na).setZero();
      problem_.bin[row] = st.gradient.dot(data_.qdot) - term.common().hardRate;
      out.hardRowMask |= 1u << t;
    }
  }
  out.hardRows = problem_.nin;
  out.manipulability = manipulabilityIsTerm_            ? terms_.front()->state().h
                       : settings_.monitorManipulability ? manipulability_.evaluate(model, data_, false)
                                                         : std::numeric_limits<double>::quiet_NaN();
  out.minDistance = interference_ ? interference_->state().h : std::numeric_limits<double>::quiet_NaN();
  // A term the QP would receive as NaN or inf is not a QP failure: say what failed, and keep the
  // last feasible actuation.
  if (!pinv_.ok() || !qddT_.allFinite() || !qddA_.allFinite() || !data_.C.allFinite() ||
      !data_.G.allFinite() || !data_.B.allFinite() ||
      !problem_.Ain.topRows(problem_.nin).allFinite() || !problem_.bin.head(problem_.nin).allFinite()) {
    warm_ = reducedWarm_ = false;
    fallback(StepStatus::NumericalFailure, true, out);
    out.gt = out.gf = out.ga = std::numeric_limits<double>::quiet_NaN();
    return finish(StepStatus::NumericalFailure);
  }

  // The QP: the reduced one over a when it is the cheaper (reducedQp_), and then the full one
  // over [qdd; a] only when the reduced one is too badly conditioned for the solver (a tiny alpha
  // against a large M^-1 B: refused as InvalidInput, or cycling to MaxIterations).
  qp::Status qs = reducedQp_ ? solveReduced(alpha, beta, n) : solveFull(alpha, beta, n);
  if (reducedQp_ && (qs == qp::Status::InvalidInput || qs == qp::Status::MaxIterations)) qs = solveFull(alpha, beta, n);
  const VecX& z = lastResult_->z;
  out.qpIterations = lastResult_->iterations;
  const bool full = usedFullQp();
  // "Optimal" is checked against what the step promises: on a badly conditioned problem (huge
  // velocities or beta) the solver can return a z that visibly misses the equations of motion or
  // the actuation bounds (found by tests/control/test_controller_stress.cpp). That is a failed QP.
  auto solutionHolds = [&]() noexcept {
    const auto a = z.tail(na);
    const double zMax = std::max(out.qdd.lpNorm<Eigen::Infinity>(), a.lpNorm<Eigen::Infinity>());
    tmpN_.noalias() = data_.M * out.qdd;
    tmpN_.noalias() -= data_.B * a;
    tmpN_ += data_.C;
    tmpN_ += data_.G;
    for (int i = 0; i < n; ++i) {
      const double rowNorm = data_.M.row(i).lpNorm<1>() + data_.B.row(i).lpNorm<1>();
      if (std::abs(tmpN_[i]) > 1e-6 * std::max({1.0, std::abs(data_.C[i] + data_.G[i]), rowNorm * zMax})) return false;
    }
    for (int i = 0; i < na; ++i) {
      const double lo = model.aMin[i], hi = model.aMax[i], zi = a[i];
      if (zi < lo - 1e-8 * std::max(1.0, std::abs(lo)) || zi > hi + 1e-8 * std::max(1.0, std::abs(hi))) return false;
    }
    return true;
  };
  const bool finiteZ = z.allFinite();
  if (finiteZ) {
    if (full) {
      out.qdd = z.head(n);
    } else {
      out.qdd.noalias() = Pt_.transpose() * z;
      out.qdd -= g_;
    }
  }
  bool& warm = full ? warm_ : reducedWarm_;
  if (qs != qp::Status::Optimal || !finiteZ || !solutionHolds()) {
    warm = false;
    const StepStatus status = qs == qp::Status::Infeasible      ? StepStatus::QpInfeasible
                              : qs == qp::Status::MaxIterations ? StepStatus::QpMaxIterations
                                                                : StepStatus::QpFailed;
    fallback(status, true, out);
  } else {
    warm = true;
    // Exactly inside the bounds (the solver meets them to round-off).
    out.a = z.tail(na).cwiseMax(model.aMin).cwiseMin(model.aMax);
    lastFeasible_ = out.a;
    out.status = StepStatus::Ok;
    for (int i = 0; i < na; ++i)
      if (out.a[i] <= model.aMin[i] || out.a[i] >= model.aMax[i]) ++out.activeBounds;
  }

  out.gt = (out.qdd - qddT_).squaredNorm();
  out.gf = out.a.dot(settings_.wa.cwiseProduct(out.a));
  out.ga = (out.qdd - qddA_).squaredNorm();
  return finish(out.status);
}

}  // namespace trispace
