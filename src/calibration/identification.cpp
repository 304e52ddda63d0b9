#include "trispace/calibration/identification.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "trispace/base/errors.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/model/spatial.hpp"

namespace trispace {

namespace {

constexpr int kP = kInertialParameters;

// The spatial inertia at the world origin ([angular; linear] rows, as data.Iworld) of the
// parameters (m, h = m c, Io about the link origin), all in the link frame at pose (R, o).
// Linear in (m, h, Io): Io_w = R Io R^T - m [o][o] - [o][Rh] - [Rh][o].
Mat6 spatialInertia(double m, const Vec3& h, const Mat3& Io, const Mat3& R, const Vec3& o) {
  const Mat3 ox = skew(o), hx = skew(R * h);
  Mat6 I;
  I.topLeftCorner<3, 3>() = R * Io * R.transpose() - m * ox * ox - ox * hx - hx * ox;
  const Mat3 mc = skew(m * o + R * h);
  I.topRightCorner<3, 3>() = mc;
  I.bottomLeftCorner<3, 3>() = -mc;
  I.bottomRightCorner<3, 3>() = m * Mat3::Identity();
  return I;
}

void unpack(const Eigen::Ref<const VecX>& p, double& m, Vec3& h, Mat3& Io) {
  m = p[0];
  h = p.segment<3>(1);
  Io << p[4], p[7], p[8], p[7], p[5], p[9], p[8], p[9], p[6];
}

void pack(double m, const Vec3& h, const Mat3& Io, Eigen::Ref<VecX> p) {
  p[0] = m;
  p.segment<3>(1) = h;
  p[4] = Io(0, 0), p[5] = Io(1, 1), p[6] = Io(2, 2), p[7] = Io(0, 1), p[8] = Io(0, 2), p[9] = Io(1, 2);
}

// Log-Cholesky (Rucker & Wensing 2022): the pseudo-inertia J = [S h; h^T m], S = tr(Io)/2 1 - Io
// (the second moment of the mass), is U U^T with U upper triangular,
//   U = e^alpha [e^d1 s12 s13 t1; 0 e^d2 s23 t2; 0 0 e^d3 t3; 0 0 0 1],
// theta = [alpha, d1, d2, d3, s12, s23, s13, t1, t2, t3]. Every theta gives J positive definite:
// a positive mass, and an inertia about the com that is positive definite (and physical).
Eigen::Matrix4d pseudoInertia(const Eigen::Ref<const VecX>& p) {
  double m;
  Vec3 h;
  Mat3 Io;
  unpack(p, m, h, Io);
  Eigen::Matrix4d J;
  J.topLeftCorner<3, 3>() = 0.5 * Io.trace() * Mat3::Identity() - Io;
  J.topRightCorner<3, 1>() = h;
  J.bottomLeftCorner<1, 3>() = h.transpose();
  J(3, 3) = m;
  return J;
}

void fromLogCholesky(const Eigen::Ref<const VecX>& t, Eigen::Ref<VecX> p) {
  Eigen::Matrix4d U = Eigen::Matrix4d::Zero();
  U(0, 0) = std::exp(t[1]), U(1, 1) = std::exp(t[2]), U(2, 2) = std::exp(t[3]), U(3, 3) = 1.0;
  U(0, 1) = t[4], U(1, 2) = t[5], U(0, 2) = t[6];
  U(0, 3) = t[7], U(1, 3) = t[8], U(2, 3) = t[9];
  U *= std::exp(t[0]);
  const Eigen::Matrix4d J = U * U.transpose();
  const Mat3 S = J.topLeftCorner<3, 3>();
  pack(J(3, 3), J.topRightCorner<3, 1>(), S.trace() * Mat3::Identity() - S, p);
}

// theta of a physical parameter vector (J positive definite); false when it is not.
bool toLogCholesky(const Eigen::Ref<const VecX>& p, Eigen::Ref<VecX> t) {
  const Eigen::Matrix4d J = pseudoInertia(p);
  // U U^T with U upper triangular: the Cholesky factor of J with rows and columns reversed.
  const Eigen::Matrix4d Jr = J.reverse();
  Eigen::LLT<Eigen::Matrix4d> llt(Jr);
  if (llt.info() != Eigen::Success) return false;
  const Eigen::Matrix4d L = llt.matrixL();
  const Eigen::Matrix4d U = L.reverse();
  for (int i = 0; i < 4; ++i)
    if (!(U(i, i) > 0.0)) return false;
  const double e = U(3, 3);
  t[0] = std::log(e);
  t[1] = std::log(U(0, 0) / e), t[2] = std::log(U(1, 1) / e), t[3] = std::log(U(2, 2) / e);
  t[4] = U(0, 1) / e, t[5] = U(1, 2) / e, t[6] = U(0, 2) / e;
  t[7] = U(0, 3) / e, t[8] = U(1, 3) / e, t[9] = U(2, 3) / e;
  return true;
}

// A length scale per link: how far its mass lies from its origin (at least 5 cm).
double linkLength(const Link& link) { return std::max({link.end.norm(), link.com.norm(), 0.05}); }

}  // namespace

VecX inertialParameters(const Model& model) {
  VecX pi(kP * model.numLinks());
  for (int k = 0; k < model.numLinks(); ++k) {
    const Link& l = model.links[static_cast<size_t>(k)];
    const Mat3 cx = skew(l.com);
    pack(l.mass, l.mass * l.com, l.inertia - l.mass * cx * cx, pi.segment<kP>(kP * k));
  }
  return pi;
}

Model withInertialParameters(const Model& model, const VecX& pi) {
  if (pi.size() != kP * model.numLinks())
    throw ModelError("inertial parameters: expected " + std::to_string(kP * model.numLinks()) + " values, got " +
                     std::to_string(pi.size()));
  Model out = model;
  for (int k = 0; k < model.numLinks(); ++k) {
    Link& l = out.links[static_cast<size_t>(k)];
    double m;
    Vec3 h;
    Mat3 Io;
    unpack(pi.segment<kP>(kP * k), m, h, Io);
    if (!(m > 0.0)) throw ModelError("link '" + l.name + "': identified mass " + std::to_string(m) + " is not positive");
    l.mass = m;
    l.com = h / m;
    const Mat3 cx = skew(l.com);
    l.inertia = Io + m * cx * cx;
    l.inertia = 0.5 * (l.inertia + l.inertia.transpose()).eval();
    if (!inertiaIsPositiveSemiDefinite(l.inertia))
      throw ModelError("link '" + l.name + "': the identified inertia about the centre of mass is not positive semi-definite");
  }
  return out;
}

VecX inertialParameterScale(const Model& model) {
  VecX scale(kP * model.numLinks());
  for (int k = 0; k < model.numLinks(); ++k) {
    const Link& l = model.links[static_cast<size_t>(k)];
    const double m = std::max(l.mass, 1e-3), len = linkLength(l);
    scale[kP * k] = m;
    scale.segment<3>(kP * k + 1).setConstant(m * len);
    scale.segment<6>(kP * k + 4).setConstant(m * len * len);
  }
  return scale;
}

std::vector<std::string> inertialParameterNames(const Model& model) {
  static const char* names[kP] = {"m", "mcx", "mcy", "mcz", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"};
  std::vector<std::string> out;
  for (const Link& l : model.links)
    for (const char* n : names) out.push_back(l.name + "." + n);
  return out;
}

void inertialRegressor(const Model& model, Data& data, ConstVecRef q, ConstVecRef qdot, ConstVecRef qdd, MatX& Y) {
  updateDynamics(model, data, q, qdot);
  inverseDynamics(model, data, qdd);  // fills data.accel (gravity included, through the base)
  Y.setZero(model.n, kP * model.numLinks());
  for (int k = 0; k < model.numLinks(); ++k) {
    const Mat3& R = data.R[static_cast<size_t>(k)];
    const Vec3& o = data.o[static_cast<size_t>(k)];
    const Vec6& a = data.accel[static_cast<size_t>(k)];
    const Vec6& V = data.V[static_cast<size_t>(k)];
    for (int j = 0; j < kP; ++j) {
      VecX e = VecX::Zero(kP);
      e[j] = 1.0;
      double m;
      Vec3 h;
      Mat3 Io;
      unpack(e, m, h, Io);
      const Mat6 I = spatialInertia(m, h, Io, R, o);
      const Vec6 f = I * a + crossForce(V, I * V);
      for (int i : model.linkSupport[static_cast<size_t>(k)]) Y(i, kP * k + j) = data.S.col(i).dot(f);
    }
  }
}

void savitzkyGolay(const MatX& x, double dt, int window, int order, MatX& value, MatX& rate, MatX& accel) {
  if (window < 3 || window % 2 == 0) throw ConfigError("savitzky-golay: the window must be odd and at least 3, got " + std::to_string(window));
  if (order < 2 || order >= window) throw ConfigError("savitzky-golay: the order must be at least 2 and below the window");
  const int h = window / 2;
  // The least-squares fit of a polynomial in s = (t - t_centre)/dt over the window: its
  // coefficients are a fixed linear map of the samples (the pseudo-inverse of the Vandermonde
  // matrix); value, rate and acceleration at the centre are rows 0, 1 and 2 (times 1, 1/dt, 2/dt^2).
  MatX A(window, order + 1);
  for (int r = 0; r < window; ++r)
    for (int c = 0; c <= order; ++c) A(r, c) = std::pow(static_cast<double>(r - h), c);
  const MatX P = A.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::RowVectorXd w0 = P.row(0), w1 = P.row(1) / dt, w2 = 2.0 * P.row(2) / (dt * dt);
  const Eigen::Index N = x.rows();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  value.setConstant(N, x.cols(), nan);
  rate.setConstant(N, x.cols(), nan);
  accel.setConstant(N, x.cols(), nan);
  for (Eigen::Index i = h; i + h < N; ++i) {
    const auto block = x.middleRows(i - h, window);
    value.row(i) = w0 * block;
    rate.row(i) = w1 * block;
    accel.row(i) = w2 * block;
  }
}

namespace {

// The regressor stacked over the rows of (q, qdot, qdd), its columns scaled by inertialParameterScale.
MatX scaledRegressor(const Model& model, const MatX& q, const MatX& qdot, const MatX& qdd) {
  const VecX scale = inertialParameterScale(model);
  Data data(model);
  MatX y, Ys(q.rows() * model.n, kP * model.numLinks());
  for (Eigen::Index k = 0; k < q.rows(); ++k) {
    inertialRegressor(model, data, q.row(k).transpose(), qdot.row(k).transpose(), qdd.row(k).transpose(), y);
    Ys.middleRows(k * model.n, model.n) = y * scale.asDiagonal();
  }
  return Ys;
}

}  // namespace

double conditionNumber(const MatX& Ys, int rank) {
  const Eigen::JacobiSVD<MatX> svd(Ys);
  const VecX& s = svd.singularValues();
  if (rank < 1 || rank > s.size() || !(s[rank - 1] > 0.0)) return std::numeric_limits<double>::infinity();
  return s[0] / s[rank - 1];
}

int structuralRank(const Model& model, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  const int N = 400;
  MatX q(N, model.n), qd(N, model.n), qdd(N, model.n);
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < model.n; ++j) {
      q(k, j) = model.qMin[j] + u(rng) * (model.qMax[j] - model.qMin[j]);
      qd(k, j) = g(rng);
      qdd(k, j) = g(rng);
    }
  const Eigen::JacobiSVD<MatX> svd(scaledRegressor(model, q, qd, qdd));
  const VecX& s = svd.singularValues();
  int r = 0;
  while (r < s.size() && s[r] > 1e-9 * s[0]) ++r;
  return r;
}

double regressorCondition(const Model& model, const MatX& q, const MatX& qdot, const MatX& qdd, int rank) {
  return conditionNumber(scaledRegressor(model, q, qdot, qdd), rank);
}

VecX baseValues(const IdentificationResult& result, const VecX& pi) {
  VecX v(static_cast<Eigen::Index>(result.base.size()));
  const VecX s = pi.cwiseQuotient(result.scale);
  for (size_t i = 0; i < result.base.size(); ++i) v[static_cast<Eigen::Index>(i)] = result.base[i].vector.dot(s);
  return v;
}

IdentificationResult identifyInertia(const Model& model, const IdentificationSamples& samples,
                                     const IdentificationSettings& settings) {
  const int n = model.n, L = model.numLinks(), P = kP * L;
  const Eigen::Index N = samples.q.rows();
  if (samples.tensions.cols() != model.m || samples.qdot.rows() != N || samples.qdd.rows() != N ||
      samples.tensions.rows() != N || (model.p > 0 && samples.efforts.rows() != N))
    throw ConfigError("identify: the samples do not match model " + model.name);
  // Each sample gives n equations; ask for at least ten per parameter.
  if (N * n < 10 * P)
    throw ConfigError("identify: too few samples: " + std::to_string(N) + " samples of " + std::to_string(n) +
                      " joints for " + std::to_string(P) + " inertial parameters (at least " +
                      std::to_string((10 * P + n - 1) / n) + ")");
  // No excitation: a pose that never changes fixes only the gravity terms at that pose, which
  // is no identification of inertia.
  {
    const double range = (samples.q.colwise().maxCoeff() - samples.q.colwise().minCoeff()).maxCoeff();
    if (!(range > 1e-3))
      throw ConfigError("identify: no excitation: no joint moves by more than " + std::to_string(range) +
                        " over the samples (" + (samples.sources.empty() ? std::string("") : samples.sources.front()) +
                        " on); identification needs a run that moves the joints (an excitation trajectory)");
  }
  // The stacked regressor and the measured generalized forces tau = B a.
  MatX Y(N * n, P);
  VecX tau(N * n);
  {
    Data data(model);
    MatX y;
    VecX a(model.m + model.p);
    for (Eigen::Index k = 0; k < N; ++k) {
      inertialRegressor(model, data, samples.q.row(k).transpose(), samples.qdot.row(k).transpose(),
                        samples.qdd.row(k).transpose(), y);
      a.head(model.m) = samples.tensions.row(k).transpose();
      if (model.p > 0) a.tail(model.p) = samples.efforts.row(k).transpose();
      Y.middleRows(k * n, n) = y;
      tau.segment(k * n, n) = data.B * a;
    }
  }
  IdentificationResult res;
  res.samples = static_cast<int>(N);
  const VecX pi0 = inertialParameters(model);
  res.scale = inertialParameterScale(model);
  // Weights: per joint, the residual standard deviation of an unweighted least-squares fit.
  auto perJointRms = [&](const VecX& pi) {
    const VecX r = Y * pi - tau;
    VecX rms = VecX::Zero(n);
    for (Eigen::Index k = 0; k < N; ++k) rms += r.segment(k * n, n).cwiseAbs2();
    return VecX((rms / static_cast<double>(N)).cwiseSqrt());
  };
  res.rmsBefore = perJointRms(pi0);
  const MatX Ys = Y * res.scale.asDiagonal();
  res.structuralRank = structuralRank(model);
  res.condition = conditionNumber(Ys, res.structuralRank);
  {
    const VecX ls = Ys.completeOrthogonalDecomposition().solve(tau);
    res.jointSigma = perJointRms(res.scale.cwiseProduct(ls));
    const double floor = 1e-9 * std::max(1.0, res.jointSigma.maxCoeff());
    for (int i = 0; i < n; ++i) res.jointSigma[i] = std::max(res.jointSigma[i], floor);
  }
  MatX A = Ys;
  VecX b = tau;
  for (Eigen::Index k = 0; k < N; ++k)
    for (int i = 0; i < n; ++i) {
      A.row(k * n + i) /= res.jointSigma[i];
      b[k * n + i] /= res.jointSigma[i];
    }
  // Identifiability: the SVD of the weighted, column-scaled regressor. A direction of singular
  // value s is fixed to 1/s (in scaled units, one standard deviation of unit-variance residuals).
  Eigen::JacobiSVD<MatX> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const VecX& sv = svd.singularValues();
  const MatX& V = svd.matrixV();
  if (!(sv[0] > 0.0)) throw ConfigError("identify: no excitation: the regressor is zero (the joints never move and gravity does no work)");
  std::vector<int> id, held;
  for (int i = 0; i < P; ++i) {
    const bool ok = sv[i] > settings.relativeRank * sv[0] && 1.0 / sv[i] < settings.maxRelativeSigma;
    (ok ? id : held).push_back(i);
  }
  // The cluster-robust covariance of the combinations in Vid (columns) given residuals r: the
  // residuals are not independent from sample to sample (the differentiation window smooths
  // them, and the arm's motion errors last longer), so not (V^T A^T A V)^-1 but the sandwich
  // H^-1 (sum_b g_b g_b^T) H^-1 over contiguous batches of settings.covarianceBatch windows,
  // g_b = (A V)_b^T r_b.
  const Eigen::Index batch = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(settings.covarianceBatch) * settings.window);
  const int batches = static_cast<int>((N + batch - 1) / batch);
  auto robustCovariance = [&](const MatX& AV, const VecX& rw) {
    const Eigen::Index k = AV.cols();
    const MatX Hinv = (AV.transpose() * AV).ldlt().solve(MatX::Identity(k, k));
    MatX meat = MatX::Zero(k, k);
    for (Eigen::Index k0 = 0; k0 < N; k0 += batch) {
      const Eigen::Index rows = std::min(batch, N - k0) * n;
      const VecX g = AV.middleRows(k0 * n, rows).transpose() * rw.segment(k0 * n, rows);
      meat += g * g.transpose();
    }
    return MatX(Hinv * meat * Hinv * (static_cast<double>(batches) / std::max(1, batches - 1)));
  };
  const VecX s0 = pi0.cwiseQuotient(res.scale);
  // The white-noise sigma 1/s chooses a first set; then every combination whose robust sigma at
  // the least-squares solution (held at the prior) exceeds maxRelativeSigma is held too, until
  // none does.
  for (int pass = 0; pass < P && !id.empty(); ++pass) {
    MatX Vp(P, static_cast<Eigen::Index>(id.size()));
    for (size_t i = 0; i < id.size(); ++i) Vp.col(static_cast<Eigen::Index>(i)) = V.col(id[i]);
    const MatX AVp = A * Vp;
    const VecX z = (AVp.transpose() * AVp).ldlt().solve(AVp.transpose() * (b - A * s0));
    const MatX cz = robustCovariance(AVp, A * (s0 + Vp * z) - b);
    std::vector<int> keep;
    for (size_t i = 0; i < id.size(); ++i)
      (std::sqrt(cz(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i))) < settings.maxRelativeSigma ? keep : held).push_back(id[i]);
    if (keep.size() == id.size()) break;
    id = keep;
  }
  std::sort(held.begin(), held.end());
  if (id.empty())
    throw ConfigError("identify: no excitation: no combination of the inertial parameters is fixed to " +
                      std::to_string(settings.maxRelativeSigma * 100.0) + " % of its scale by these samples");
  if (batches < 2 * static_cast<int>(id.size()))
    throw ConfigError("identify: too few samples for the covariance: " + std::to_string(batches) + " batches of " +
                      std::to_string(batch) + " samples for " + std::to_string(id.size()) +
                      " identified combinations (at least " + std::to_string(2 * id.size()) + ")");
  const int K = static_cast<int>(id.size());
  MatX Vid(P, K), Vh(P, P - K);
  for (int i = 0; i < K; ++i) Vid.col(i) = V.col(id[static_cast<size_t>(i)]);
  for (int i = 0; i < P - K; ++i) Vh.col(i) = V.col(held[static_cast<size_t>(i)]);
  // The data term compressed by QR: |A s - b|^2 = |R s - c|^2 + const, s = pi / scale.
  Eigen::HouseholderQR<MatX> qr(A);
  const MatX R = qr.matrixQR().topRows(P).triangularView<Eigen::Upper>();
  const VecX c = (qr.householderQ().transpose() * b).head(P);
  // The held combinations: a prior term, settings.heldWeight times the weakest identified
  // direction's singular value. Where the prior's held values and the data's identified ones
  // make a physical whole, they stay at the prior; where not, the held ones give way first (the
  // data do not see them), rather than the constraint pulling the identified ones off the data.
  const double wPrior = settings.heldWeight * sv[id.back()];
  auto residual = [&](const VecX& theta, VecX& r) {
    VecX pi(P);
    for (int k = 0; k < L; ++k) fromLogCholesky(theta.segment<kP>(kP * k), pi.segment<kP>(kP * k));
    const VecX s = pi.cwiseQuotient(res.scale);
    r.resize(P + (P - K));
    r.head(P) = R * s - c;
    r.tail(P - K) = wPrior * Vh.transpose() * (s - s0);
  };
  // The unconstrained least squares on the identified subspace (the held combinations at the
  // prior). When it is physical, it is the constrained minimum too; else Levenberg-Marquardt on
  // the log-Cholesky parameters finds the closest physical one, from the prior.
  const MatX AV = A * Vid;
  const VecX zls = (AV.transpose() * AV).ldlt().solve(AV.transpose() * (b - A * s0));
  const VecX sls = s0 + Vid * zls;
  const VecX pils = sls.cwiseProduct(res.scale);
  VecX theta(P);
  bool lsPhysical = true;
  for (int k = 0; k < L; ++k) lsPhysical = lsPhysical && toLogCholesky(pils.segment<kP>(kP * k), theta.segment<kP>(kP * k));
  if (!lsPhysical)
    for (int k = 0; k < L; ++k)
      if (!toLogCholesky(pi0.segment<kP>(kP * k), theta.segment<kP>(kP * k)))
        throw ConfigError("identify: link '" + model.links[static_cast<size_t>(k)].name +
                          "' of the prior model has no positive-definite pseudo-inertia (a point mass or a "
                          "zero principal moment): give it some inertia to start from");
  VecX r, rTry;
  residual(theta, r);
  double cost = r.squaredNorm(), lambda = 1e-3;
  MatX Jac(r.size(), P);
  for (int it = 0; it < settings.maxIterations; ++it) {
    res.iterations = it + 1;
    for (int j = 0; j < P; ++j) {  // central differences: pi(theta) is smooth, and cheap
      const double step = 1e-6 * std::max(1.0, std::abs(theta[j]));
      VecX tp = theta, tm = theta, rp, rm;
      tp[j] += step;
      tm[j] -= step;
      residual(tp, rp);
      residual(tm, rm);
      Jac.col(j) = (rp - rm) / (2.0 * step);
    }
    const MatX H = Jac.transpose() * Jac;
    const VecX g = Jac.transpose() * r;
    bool accepted = false;
    for (int tries = 0; tries < 30 && !accepted; ++tries) {
      MatX Hd = H;
      Hd.diagonal() += lambda * (H.diagonal().array() + 1e-12).matrix();
      const VecX step = Hd.ldlt().solve(-g);
      const VecX tnew = theta + step;
      residual(tnew, rTry);
      const double cnew = rTry.squaredNorm();
      if (std::isfinite(cnew) && cnew <= cost) {
        const double rel = (cost - cnew) / std::max(cost, 1e-300);
        theta = tnew;
        r = rTry;
        cost = cnew;
        lambda = std::max(lambda / 3.0, 1e-12);
        accepted = true;
        if (rel < settings.tolerance) res.converged = true;
      } else {
        lambda *= 4.0;
      }
    }
    if (!accepted || res.converged) {
      res.converged = true;  // no step lowers the cost: a (constrained) minimum
      break;
    }
  }
  VecX pi(P);
  for (int k = 0; k < L; ++k) fromLogCholesky(theta.segment<kP>(kP * k), pi.segment<kP>(kP * k));
  res.unconstrainedDistance = (Vid.transpose() * (pi.cwiseQuotient(res.scale) - sls)).norm();
  res.rmsAfter = perJointRms(pi);
  // Variance factor: the whitened residuals' variance, over N n - K degrees of freedom.
  const VecX rw = A * pi.cwiseQuotient(res.scale) - b;
  res.varianceFactor = rw.squaredNorm() / static_cast<double>(std::max<Eigen::Index>(1, N * n - K));
  // Covariance of the identified combinations, cluster-robust, at the solution.
  const MatX covZ = robustCovariance(AV, rw);
  res.covariance = res.scale.asDiagonal() * (Vid * covZ * Vid.transpose()) * res.scale.asDiagonal();
  res.baseCovariance = covZ;
  const std::vector<std::string> names = inertialParameterNames(model);
  const MatX projHeld = Vh * Vh.transpose();
  for (int j = 0; j < P; ++j) {
    InertialParameter p;
    p.name = names[static_cast<size_t>(j)];
    p.link = j / kP, p.index = j % kP;
    p.prior = pi0[j], p.estimate = pi[j], p.sigma = std::sqrt(std::max(0.0, res.covariance(j, j)));
    p.identifiable = projHeld.row(j).norm() < 1e-6;
    res.parameters.push_back(p);
  }
  const VecX s = pi.cwiseQuotient(res.scale);
  for (int i = 0; i < P; ++i) {
    BaseParameter bp;
    bp.vector = V.col(i);
    bp.singularValue = sv[i] / sv[0];
    bp.prior = bp.vector.dot(s0);
    bp.estimate = bp.vector.dot(s);
    bp.unconstrained = bp.vector.dot(sls);
    bp.sigma = std::sqrt(res.varianceFactor) / sv[i];  // held: what white residuals would give
    const auto at = std::find(id.begin(), id.end(), i);
    const bool isId = at != id.end();
    if (isId) {
      const Eigen::Index j = at - id.begin();
      bp.sigma = std::sqrt(covZ(j, j));
    }
    (isId ? res.base : res.held).push_back(bp);
  }
  res.model = withInertialParameters(model, pi);
  return res;
}

}  // namespace trispace
