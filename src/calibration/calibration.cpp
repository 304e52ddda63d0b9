#include "trispace/calibration/calibration.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <random>

#include "trispace/base/errors.hpp"
#include "trispace/kinematics/kinematics.hpp"
#include "trispace/model/data.hpp"

namespace trispace {

namespace {

constexpr double kFdStep = 1e-6;  // m: central differences of the lengths in the attachment points

// The parameter set: every attachment coordinate, then one length offset per cable.
std::vector<CalibrationParameter> parameterSet(const Model& model, const CalibrationSettings& s) {
  std::vector<CalibrationParameter> out;
  const char* axes = "xyz";
  for (int i = 0; i < model.m; ++i) {
    const Cable& c = model.cables[static_cast<size_t>(i)];
    if (s.attachments)
      for (int j = 0; j < static_cast<int>(c.attachments.size()); ++j)
        for (int a = 0; a < 3; ++a) {
          CalibrationParameter p;
          p.name = c.name + ".attachment" + std::to_string(j) + "." + axes[a];
          p.cable = i;
          p.attachment = j;
          p.axis = a;
          p.prior = c.attachments[static_cast<size_t>(j)].location[a];
          out.push_back(p);
        }
    if (s.lengthOffsets) {
      CalibrationParameter p;
      p.name = c.name + ".length_offset";
      p.cable = i;
      out.push_back(p);
    }
  }
  return out;
}

class Problem {
 public:
  Problem(const Model& model, const CalibrationSamples& samples, const CalibrationSettings& settings)
      : prior_(model), work_(model), data_(work_), s_(samples), settings_(settings),
        params_(parameterSet(model, settings)) {
    N_ = static_cast<int>(samples.lengths.rows());
    n_ = model.n;
    m_ = model.m;
    rx_ = settings.useMocap ? static_cast<int>(samples.mocap.cols()) : 0;
    R_ = m_ + rx_;
    P_ = static_cast<int>(params_.size());
    delta_ = VecX::Zero(P_);
    q_ = samples.qInitial;
    sigma = VecX::Constant(R_, 1e-5);
    use_ = MatX::Ones(N_, m_);
    if (samples.tensions.cols() == m_)
      for (int k = 0; k < N_; ++k)
        for (int i = 0; i < m_; ++i)
          if (!(samples.tensions(k, i) >= settings.minTension)) use_(k, i) = 0.0;
    // A sample with no more readings than joints fixes its q and nothing else; with fewer, not
    // even q (it would wander in its null space): its readings are left out.
    for (int k = 0; k < N_; ++k)
      if (use_.row(k).sum() + rx_ <= n_) use_.row(k).setZero();
  }
  // Residuals that carry information: the taut cables' lengths and the mocap.
  double residualCount() const { return use_.sum() + static_cast<double>(N_) * rx_; }
  // Residuals beyond each sample's joint state (a sample with no more readings than joints fixes
  // its q and nothing else).
  double redundancy() const {
    double total = 0.0;
    for (int k = 0; k < N_; ++k) total += std::max(0.0, use_.row(k).sum() + rx_ - n_);
    return total;
  }
  int slack() const { return static_cast<int>(static_cast<double>(N_) * m_ - use_.sum()); }  // readings left out

  int P() const { return P_; }
  int N() const { return N_; }
  int R() const { return R_; }
  int rx() const { return rx_; }
  std::vector<CalibrationParameter>& params() { return params_; }
  VecX& delta() { return delta_; }
  MatX& q() { return q_; }
  VecX sigma;  // R: each row's residual standard deviation (one for the lengths, one for the mocap), m

  void apply(const VecX& delta) {
    for (int k = 0; k < P_; ++k) {
      const CalibrationParameter& p = params_[static_cast<size_t>(k)];
      if (p.attachment < 0) continue;
      work_.cables[static_cast<size_t>(p.cable)].attachments[static_cast<size_t>(p.attachment)].location[p.axis] =
          p.prior + delta[k];
    }
  }
  double offset(int cable, const VecX& delta) const {
    for (int k = 0; k < P_; ++k)
      if (params_[static_cast<size_t>(k)].attachment < 0 && params_[static_cast<size_t>(k)].cable == cable)
        return delta[k];
    return 0.0;
  }

  // Whitened residuals r (R) at sample k, state q, and optionally A = dr/dq and B = dr/dp.
  void evaluate(int k, const VecX& q, const VecX& delta, VecX& r, MatX* A, MatX* B) {
    apply(delta);
    linkPoses(work_, data_, q);
    cableLengths(work_, data_);
    for (int i = 0; i < m_; ++i) r[i] = use_(k, i) * (data_.l[i] + offset(i, delta) - s_.lengths(k, i)) / sigma[i];
    if (A) {
      cableJacobian(work_, data_);
      A->topRows(m_) = use_.row(k).transpose().cwiseQuotient(sigma.head(m_)).asDiagonal() * data_.L;
    }
    if (rx_ > 0) {
      operationalPose(work_, data_);
      for (int j = 0; j < rx_; ++j) r[m_ + j] = (data_.x[j] - s_.mocap(k, j)) / sigma[m_ + j];
      if (A) {
        operationalJacobian(work_, data_);
        A->bottomRows(rx_) = sigma.tail(rx_).cwiseInverse().asDiagonal() * data_.J.topRows(rx_);
      }
    }
    if (!B) return;
    B->setZero(R_, P_);
    for (int p = 0; p < P_; ++p) {
      const CalibrationParameter& par = params_[static_cast<size_t>(p)];
      if (par.attachment < 0) {
        (*B)(par.cable, p) = use_(k, par.cable) / sigma[par.cable];
        continue;
      }
      Vec3& loc = work_.cables[static_cast<size_t>(par.cable)].attachments[static_cast<size_t>(par.attachment)].location;
      const double base = loc[par.axis];
      loc[par.axis] = base + kFdStep;
      cableLengths(work_, data_);
      const double up = data_.l[par.cable];
      loc[par.axis] = base - kFdStep;
      cableLengths(work_, data_);
      const double down = data_.l[par.cable];
      loc[par.axis] = base;
      (*B)(par.cable, p) = use_(k, par.cable) * (up - down) / (2.0 * kFdStep) / sigma[par.cable];
    }
  }

  double huberWeight(double e) const {
    const double a = std::abs(e), c = settings_.huber;
    return a <= c ? 1.0 : c / a;
  }
  double huberCost(double e) const {
    const double a = std::abs(e), c = settings_.huber;
    return a <= c ? 0.5 * e * e : c * a - 0.5 * c * c;
  }

  double cost(const MatX& q, const VecX& delta) {
    VecX r(R_);
    double total = 0.0;
    for (int k = 0; k < N_; ++k) {
      evaluate(k, q.row(k).transpose(), delta, r, nullptr, nullptr);
      for (int i = 0; i < R_; ++i) total += huberCost(r[i]);
    }
    return total;
  }

  // Fits every q_k alone at the given parameters (Gauss-Newton per sample).
  void fitStates(const VecX& delta) {
    VecX r(R_);
    MatX A(R_, n_);
    for (int k = 0; k < N_; ++k) {
      VecX q = q_.row(k).transpose();
      for (int it = 0; it < 20; ++it) {
        evaluate(k, q, delta, r, &A, nullptr);
        const VecX dq = (A.transpose() * A + 1e-12 * MatX::Identity(n_, n_)).ldlt().solve(-A.transpose() * r);
        q += dq;
        if (dq.norm() < 1e-13) break;
      }
      q_.row(k) = q.transpose();
    }
  }

  // Unweighted residual RMS per row (m), at the current state.
  VecX residualRms() {
    VecX r(R_), sum = VecX::Zero(R_), count = VecX::Zero(R_);
    for (int k = 0; k < N_; ++k) {
      evaluate(k, q_.row(k).transpose(), delta_, r, nullptr, nullptr);
      sum += r.cwiseAbs2();
      count.head(m_) += use_.row(k).transpose();
      count.tail(rx_).array() += 1.0;
    }
    return (sum.array() / count.array().max(1.0)).sqrt().matrix().cwiseProduct(sigma);
  }

  // The sensors' noise where the settings give it (the weights then come from the specification
  // and the variance factor checks it).
  void setKnownSigmas() {
    if (settings_.lengthStd > 0) sigma.head(m_).setConstant(settings_.lengthStd);
    if (settings_.mocapStd > 0) sigma.tail(rx_).setConstant(settings_.mocapStd);
  }

  // One noise level for the lengths and one for the mocap, from the residuals at the current
  // state over the readings used (one per row overfits: a row that q explains alone gets a
  // vanishing sigma and then a weight that swamps the others).
  void setGroupSigmas() {
    VecX r(R_);
    double sl = 0.0, sx = 0.0;
    for (int k = 0; k < N_; ++k) {
      evaluate(k, q_.row(k).transpose(), delta_, r, nullptr, nullptr);
      sl += r.head(m_).cwiseProduct(sigma.head(m_)).squaredNorm();
      sx += r.tail(rx_).cwiseProduct(sigma.tail(rx_)).squaredNorm();
    }
    sigma.head(m_).setConstant(std::max(1e-9, std::sqrt(sl / std::max(1.0, use_.sum()))));
    if (rx_ > 0) sigma.tail(rx_).setConstant(std::max(1e-9, std::sqrt(sx / (static_cast<double>(N_) * rx_))));
  }

  // The reduced (q-eliminated) normal equations at the current state with damping lambda:
  // S dp = -g; per sample it keeps U_k^-1 W_k and U_k^-1 b_k for the back-substitution.
  void schur(double lambda, MatX& S, VecX& g, std::vector<MatX>& UinvW, std::vector<VecX>& Uinvb) {
    S.setZero(P_, P_);
    g.setZero(P_);
    UinvW.resize(static_cast<size_t>(N_));
    Uinvb.resize(static_cast<size_t>(N_));
    VecX r(R_);
    MatX A(R_, n_), B(R_, P_);
    for (int k = 0; k < N_; ++k) {
      evaluate(k, q_.row(k).transpose(), delta_, r, &A, &B);
      for (int i = 0; i < R_; ++i) {
        const double w = std::sqrt(huberWeight(r[i]));
        r[i] *= w;
        A.row(i) *= w;
        B.row(i) *= w;
      }
      MatX U = A.transpose() * A;
      U.diagonal() += lambda * U.diagonal() + VecX::Constant(n_, 1e-12);
      const Eigen::LDLT<MatX> ldlt(U);
      const MatX W = A.transpose() * B;
      const VecX b = A.transpose() * r;
      UinvW[static_cast<size_t>(k)] = ldlt.solve(W);
      Uinvb[static_cast<size_t>(k)] = ldlt.solve(b);
      S += B.transpose() * B - W.transpose() * UinvW[static_cast<size_t>(k)];
      g += B.transpose() * r - W.transpose() * Uinvb[static_cast<size_t>(k)];
    }
  }

  const Model& work() {
    apply(delta_);
    return work_;
  }

 private:
  const Model& prior_;
  Model work_;
  Data data_;
  const CalibrationSamples& s_;
  CalibrationSettings settings_;
  std::vector<CalibrationParameter> params_;
  int N_ = 0, n_ = 0, m_ = 0, rx_ = 0, R_ = 0, P_ = 0;
  VecX delta_;
  MatX q_;
  MatX use_;  // N x m: 1 where the cable was taut (its length measures the geometry), else 0
};

double pooled(const VecX& v) { return v.size() ? std::sqrt(v.squaredNorm() / static_cast<double>(v.size())) : 0.0; }

// Levenberg-Marquardt over (q_k, p) with p restricted to span(V); returns iterations done.
int solve(Problem& pb, const MatX& V, const CalibrationSettings& settings, bool& converged) {
  double lambda = 1e-4;
  double cost = pb.cost(pb.q(), pb.delta());
  MatX S;
  VecX g;
  std::vector<MatX> UinvW;
  std::vector<VecX> Uinvb;
  converged = false;
  int it = 0;
  for (; it < settings.maxIterations; ++it) {
    pb.schur(lambda, S, g, UinvW, Uinvb);
    bool accepted = false;
    for (int tries = 0; tries < 12 && !accepted; ++tries) {
      VecX dp = VecX::Zero(pb.P());
      if (V.cols() > 0) {
        MatX Sr = V.transpose() * S * V;
        Sr.diagonal() += lambda * Sr.diagonal();
        dp = V * Sr.ldlt().solve(-V.transpose() * g);
      }
      MatX q = pb.q();
      for (int k = 0; k < pb.N(); ++k)
        q.row(k) -= (Uinvb[static_cast<size_t>(k)] + UinvW[static_cast<size_t>(k)] * dp).transpose();
      const VecX delta = pb.delta() + dp;
      const double next = pb.cost(q, delta);
      if (std::isfinite(next) && next <= cost) {
        pb.q() = q;
        pb.delta() = delta;
        const double change = (cost - next) / std::max(cost, 1e-300);
        cost = next;
        lambda = std::max(1e-12, lambda * 0.1);
        accepted = true;
        if (change < settings.tolerance) {
          converged = true;
          return it + 1;
        }
      } else {
        lambda *= 10.0;
        // The schur blocks were damped with the old lambda: rebuild them with the new one.
        pb.schur(lambda, S, g, UinvW, Uinvb);
      }
    }
    if (!accepted) {  // no step lowers the cost: at a minimum to working precision
      converged = true;
      return it + 1;
    }
  }
  return it;
}

// The fit with the held directions moved by `held` (in parameter space, along H): from the
// solution, with the held part set and V fitted again. Returns the parameters it ends at.
VecX heldShifted(Problem& pb, const MatX& V, const MatX& H, const VecX& solution, const MatX& qSolution,
                 const VecX& held, const CalibrationSettings& settings) {
  pb.delta() = solution + H * (H.transpose() * held);
  pb.q() = qSolution;
  pb.fitStates(pb.delta());
  bool converged = false;
  solve(pb, V, settings, converged);
  return pb.delta();
}

}  // namespace

CalibrationResult calibrate(const Model& model, const CalibrationSamples& samples, const CalibrationSettings& settings) {
  const int N = static_cast<int>(samples.lengths.rows());
  if (samples.lengths.cols() != model.m || samples.qInitial.rows() != N || samples.qInitial.cols() != model.n)
    throw ConfigError("calibration: the samples do not match the model (" + std::to_string(model.m) + " cables, " +
                      std::to_string(model.n) + " joints)");
  const double offsetTolerance = settings.offsetTolerance.value_or(settings.attachmentTolerance);
  if (!(settings.attachmentTolerance >= 0.0) || !(offsetTolerance >= 0.0) || settings.considerDraws < 0)
    throw ConfigError("calibration: the build and homing tolerances and the consider draws must not be negative");
  Problem pb(model, samples, settings);
  const int P = pb.P();
  if (P == 0) throw ConfigError("calibration: no parameters chosen (attachments and length offsets both off)");
  const int redundancy = static_cast<int>(pb.redundancy());
  if (redundancy < 2 * P)
    throw ConfigError("calibration: too few samples: " + std::to_string(N) + " samples give " +
                      std::to_string(redundancy) + " residuals beyond their joint states (slack cables' lengths left out), fewer than twice the " +
                      std::to_string(P) + " parameters");
  double range = 0.0;
  for (int j = 0; j < model.n; ++j) range = std::max(range, samples.qInitial.col(j).maxCoeff() - samples.qInitial.col(j).minCoeff());
  if (range < 1e-2)
    throw ConfigError("calibration: no excitation: no joint moved more than " + std::to_string(range) +
                      " (rad or m) over the samples; the data cannot separate the parameters");

  CalibrationResult res;
  res.samples = N;
  res.slackLengths = pb.slack();
  // At the prior: q fitted to it, the residuals the model's errors leave.
  pb.fitStates(pb.delta());
  {
    const VecX rms = pb.residualRms();
    res.lengthRmsBefore = rms.head(model.m);
    res.mocapRmsBefore = rms.tail(pb.rx());
    pb.setGroupSigmas();
    pb.setKnownSigmas();
  }

  // The identified subspace at the current point: eigenvectors of the undamped reduced
  // information matrix that the rank (and, once the noise is known, the sigma bound) keep.
  auto identify = [&](bool sigmaBound, MatX& V, Eigen::SelfAdjointEigenSolver<MatX>& eig) {
    MatX S;
    VecX g;
    std::vector<MatX> a;
    std::vector<VecX> b;
    pb.schur(0.0, S, g, a, b);
    eig.compute(0.5 * (S + S.transpose()));
    const double top = std::max(eig.eigenvalues().maxCoeff(), 1e-300);
    std::vector<int> keep;
    for (int i = 0; i < P; ++i) {
      const double ev = eig.eigenvalues()[i];
      const bool ranked = ev > settings.relativeRank * settings.relativeRank * top;
      const bool fixed = !sigmaBound || (ev > 0 && 1.0 / std::sqrt(ev) <= settings.maxSigma);
      if (ranked && fixed) keep.push_back(i);
    }
    V.resize(P, static_cast<Eigen::Index>(keep.size()));
    for (size_t c = 0; c < keep.size(); ++c) V.col(static_cast<Eigen::Index>(c)) = eig.eigenvectors().col(keep[c]);
  };

  // Pass 1 with the noise guessed from the prior's residuals; pass 2 with the noise pass 1 left.
  MatX V;
  Eigen::SelfAdjointEigenSolver<MatX> eig;
  identify(false, V, eig);
  bool converged = false;
  res.iterations = solve(pb, V, settings, converged);
  pb.setGroupSigmas();  // the noise as pass 1 left it (biased low: each q_k absorbs some of it)
  pb.setKnownSigmas();
  pb.delta().setZero();  // held directions return to the prior; fit again from it
  pb.q() = samples.qInitial;
  pb.fitStates(pb.delta());
  identify(true, V, eig);
  if (V.cols() == 0)
    throw ConfigError("calibration: no excitation: the data fix no parameter direction to " +
                      std::to_string(settings.maxSigma * 1e3) + " mm");
  res.iterations += solve(pb, V, settings, converged);
  res.converged = converged;

  // Covariance in the identified subspace, scaled by the whitened residual variance.
  MatX S;
  VecX g;
  std::vector<MatX> a;
  std::vector<VecX> b;
  pb.schur(0.0, S, g, a, b);
  const double dof = std::max(1.0, pb.redundancy() - static_cast<double>(V.cols()));
  const double s2 = 2.0 * pb.cost(pb.q(), pb.delta()) / dof;
  res.identified = V;
  res.varianceFactor = s2;
  // The held directions: the eigenvectors at the prior outside V.
  const double top = std::max(eig.eigenvalues().maxCoeff(), 1e-300);
  for (int i = 0; i < P; ++i) {
    const VecX v = eig.eigenvectors().col(i);
    if ((V.transpose() * v).norm() > 0.5) continue;
    CalibrationDirection d;
    const double ev = eig.eigenvalues()[i];
    d.singularValue = std::sqrt(std::max(0.0, ev / top));
    d.sigma = ev > 0 ? std::sqrt(s2 / ev) : std::numeric_limits<double>::infinity();
    d.vector = v;
    res.held.push_back(d);
  }
  MatX H(P, static_cast<Eigen::Index>(res.held.size()));
  for (size_t c = 0; c < res.held.size(); ++c) H.col(static_cast<Eigen::Index>(c)) = res.held[c].vector;
  const MatX Sr = V.transpose() * S * V;
  const Eigen::LDLT<MatX> SrLdlt(Sr);
  res.noiseCovariance = s2 * V * SrLdlt.solve(MatX::Identity(V.cols(), V.cols())) * V.transpose();
  // The consider part (docs/calibration.md). The held directions stay at the prior, while the
  // robot as built is off it there by its build tolerance. At the prior H and V are S-orthogonal
  // by construction, so that error reaches the identified estimate only at second order, through
  // the coupling at the solution (the fit moved along V) and the curvature along H alike: a
  // linear consider term explains part of it only. So it is drawn (a parametric bootstrap): each
  // draw moves the held directions by an error from the tolerance and fits V again from the
  // solution; the draws' second moment is the part the noise's covariance does not hold.
  VecX tolerance(P);
  for (int k = 0; k < P; ++k)
    tolerance[k] = pb.params()[static_cast<size_t>(k)].attachment < 0 ? offsetTolerance : settings.attachmentTolerance;
  res.covariance = res.noiseCovariance;
  if (H.cols() > 0 && tolerance.maxCoeff() > 0.0 && settings.considerDraws > 0) {
    std::mt19937_64 rng(settings.considerSeed);
    std::normal_distribution<double> normal(0.0, 1.0);
    const VecX solution = pb.delta();
    const MatX qSolution = pb.q();
    MatX moment = MatX::Zero(P, P);
    for (int d = 0; d < settings.considerDraws; ++d) {
      VecX e(P);
      for (int k = 0; k < P; ++k) e[k] = tolerance[k] * normal(rng);
      const VecX shift = heldShifted(pb, V, H, solution, qSolution, e, settings) - solution;
      moment += shift * shift.transpose();
    }
    pb.delta() = solution;
    pb.q() = qSolution;
    res.covariance += moment / settings.considerDraws;
  }
  auto& params = pb.params();
  for (int k = 0; k < P; ++k) {
    CalibrationParameter& p = params[static_cast<size_t>(k)];
    p.estimate = p.prior + pb.delta()[k];
    p.sigma = std::sqrt(std::max(0.0, res.covariance(k, k)));
    p.noiseSigma = std::sqrt(std::max(0.0, res.noiseCovariance(k, k)));
    p.identifiable = (V.transpose() * VecX::Unit(P, k)).squaredNorm() > 0.999;
  }
  res.parameters = params;
  const VecX rms = pb.residualRms();
  res.lengthRms = rms.head(model.m);
  res.mocapRms = rms.tail(pb.rx());
  res.lengthSigma = pooled(pb.sigma.head(model.m));
  res.mocapSigma = pooled(pb.sigma.tail(pb.rx()));
  res.q = pb.q();
  res.model = pb.work();
  return res;
}

}  // namespace trispace
