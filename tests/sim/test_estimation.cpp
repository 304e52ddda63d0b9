// State estimation against its own claims: forward kinematics' predicted covariance against the
// sample covariance of FK solutions over noisy lengths (Monte Carlo), its status on inconsistent
// lengths and unobservable poses, and allocation-free analysis.
#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/random_models.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/sim/estimation.hpp"

namespace trispace {
namespace {

// Robots with passive dofs and redundant cables: three shipped ones and a generated chain.
const std::vector<std::string>& estimationModels() {
  static const std::vector<std::string> names = {"bmarm", "spiderarm", "neck_8s", "generated/chain_n8"};
  return names;
}

VecX activeOf(const Model& model, const VecX& q) {
  VecX a(model.p);
  for (int j = 0; j < model.p; ++j) a[j] = q[model.activeDofs[j]];
  return a;
}

// The covariance analyse() predicts against the sample covariance of N FK solutions from noisy
// lengths and encoders. Compared whitened: with C the prediction and S the sample covariance,
// the eigenvalues of C^-1/2 S C^-1/2 are near 1 (sampling spread about 2 sqrt(n/N)), and the mean
// NEES e^T C^-1 e is n within its chi-square band (N samples: std sqrt(2n/N)).
TEST(ForwardKinematicsUncertainty, PredictedCovarianceMatchesMonteCarlo) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  const FkNoise noise{1e-5, 2e-4};
  const int N = 3000;
  for (const auto& name : estimationModels()) {
    const Model model = loadModelYaml(test::shippedModelPath(name));
    ForwardKinematicsSolver fk(model);
    Data data(model);
    const VecX q = model.qInitial + test::randomVector(rng, model.n, 0.05);
    updateCableKinematics(model, data, q);
    const VecX l = data.l;
    FkResult exact;
    exact.converged = true;
    fk.analyse(l, q, exact, noise);
    ASSERT_EQ(fk.uncertainty().status, FkStatus::Converged) << name;
    const MatX C = fk.covariance();
    ASSERT_TRUE(C.allFinite()) << name;
    MatX samples(model.n, N);
    for (int s = 0; s < N; ++s) {
      VecX ln = l, an = activeOf(model, q);
      for (int c = 0; c < model.m; ++c) ln[c] += noise.lengthStd * normal(rng);
      for (int j = 0; j < model.p; ++j) an[j] += noise.encoderStd * normal(rng);
      VecX est = q;
      const FkResult r = fk.solve(ln, an, est);
      ASSERT_TRUE(r.converged) << name;
      samples.col(s) = est - q;
    }
    const MatX S = samples * samples.transpose() / N;
    Eigen::LLT<MatX> llt(C);
    ASSERT_EQ(llt.info(), Eigen::Success) << name;
    const MatX Linv = llt.matrixL().solve(MatX::Identity(model.n, model.n));
    const VecX ev = Eigen::SelfAdjointEigenSolver<MatX>(Linv * S * Linv.transpose()).eigenvalues();
    const double spread = 3.0 * 2.0 * std::sqrt(static_cast<double>(model.n) / N);
    EXPECT_GT(ev.minCoeff(), 1.0 - spread) << name << ": " << ev.transpose();
    EXPECT_LT(ev.maxCoeff(), 1.0 + spread) << name << ": " << ev.transpose();
    const double nees = (Linv * samples).colwise().squaredNorm().mean();
    EXPECT_NEAR(nees, model.n, 4.0 * std::sqrt(2.0 * model.n / N)) << name;
    // The prediction is not the sample covariance of something else: a covariance twice too large
    // or too small would fail the same test.
    EXPECT_GT(std::abs(0.5 * nees - model.n), 4.0 * std::sqrt(2.0 * model.n / N)) << name;
  }
}

TEST(ForwardKinematicsUncertainty, StatusSaysWhatWentWrong) {
  const Model model = loadModelYaml(test::shippedModelPath("bmarm"));
  ForwardKinematicsSolver fk(model);
  Data data(model);
  const FkNoise noise{1e-5, 0.0};
  const VecX q = model.qInitial;
  updateCableKinematics(model, data, q);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  VecX l = data.l;
  for (int c = 0; c < model.m; ++c) l[c] += noise.lengthStd * normal(rng);
  VecX est = q;
  FkResult r = fk.solve(l, VecX(0), est);
  EXPECT_EQ(fk.analyse(l, est, r, noise).status, FkStatus::Converged);
  EXPECT_LT(fk.uncertainty().normalisedResidual, 10.0);
  EXPECT_GT(fk.uncertainty().reciprocalCondition, 1e-6);
  // One cable 1 mm off (100 sigma): no pose explains the lengths.
  l[2] += 1e-3;
  est = q;
  r = fk.solve(l, VecX(0), est);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(fk.analyse(l, est, r, noise).status, FkStatus::InconsistentLengths);
  // Stopped after one iteration far from the solution.
  ForwardKinematicsSettings one;
  one.maxIterations = 1;
  ForwardKinematicsSolver fk1(model, one);
  updateCableKinematics(model, data, q);
  est = q + VecX::Constant(model.n, 0.2);
  r = fk1.solve(data.l, VecX(0), est);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(fk1.analyse(data.l, est, r, noise).status, FkStatus::NotConverged);
  // Three cables for four passive joints: the pose is not fixed by the lengths.
  Model few;
  few.name = "bmarm_three_cables";
  few.links = model.links;
  few.cables.assign(model.cables.begin(), model.cables.begin() + 3);
  few.opSpaces = model.opSpaces;
  few.finalize();
  ForwardKinematicsSolver fk3(few);
  Data d3(few);
  updateCableKinematics(few, d3, few.qInitial);
  est = few.qInitial;
  r = fk3.solve(d3.l, VecX(0), est);
  EXPECT_EQ(fk3.analyse(d3.l, est, r, noise).status, FkStatus::NotObservable);
  EXPECT_LT(fk3.uncertainty().reciprocalCondition, 1e-12);
}

TEST(ForwardKinematicsUncertainty, AnalysisAllocatesNothing) {
  const Model model = loadModelYaml(test::shippedModelPath("spiderarm"));
  ForwardKinematicsSolver fk(model);
  Data data(model);
  updateCableKinematics(model, data, model.qInitial);
  const VecX l = data.l, a = activeOf(model, model.qInitial);
  VecX est = model.qInitial;
  const FkResult r = fk.solve(l, a, est);
  fk.analyse(l, est, r, {1e-5, 1e-4});
  const std::size_t before = test::threadAllocationCount();
  for (int k = 0; k < 10; ++k) fk.analyse(l, est, r, {1e-5, 1e-4});
  EXPECT_EQ(test::threadAllocationCount() - before, 0u);
}

}  // namespace
}  // namespace trispace
