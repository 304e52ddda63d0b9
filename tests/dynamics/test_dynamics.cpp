// Dynamics: M symmetric positive definite; C and G against the Lagrangian (finite differences of
// M and of the potential energy); inverse and forward dynamics consistent; energy conserved by
// a passive multilink swinging under gravity; no allocation in a model update.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "support/alloc_counter.hpp"
#include "support/random_models.hpp"
#include "trispace/dynamics/dynamics.hpp"

namespace trispace {
namespace {

// Link inertias with zero principal moments that no joint motion needs: a rod turned about y but
// not about its own x axis, a forearm on a U_XZ joint with only Ixx (its Rz moves its centre of
// mass), and a point mass on a T_XYZ slider. M is positive definite everywhere.
Model semiDefiniteModel() {
  Model model;
  model.name = "semi-definite";
  auto add = [&](const char* name, int parent, JointType type, const Vec3& location, const Vec3& com, const Mat3& inertia) {
    Link link;
    link.name = name;
    link.parent = parent;
    link.joint.type = type;
    link.joint.location = location;
    const int nd = jointDofs(type);
    link.joint.qInitial = VecX::Zero(nd);
    link.joint.qMin = VecX::Constant(nd, -1.5);
    link.joint.qMax = VecX::Constant(nd, 1.5);
    link.mass = 0.7;
    link.com = com;
    link.inertia = inertia;
    model.links.push_back(link);
  };
  add("rod", 0, JointType::R_Y, Vec3::Zero(), Vec3(0.3, 0, 0), Vec3(0, 0.02, 0.02).asDiagonal());
  add("forearm", 1, JointType::U_XZ, Vec3(0.6, 0, 0), Vec3(0.2, 0, 0), Vec3(0.01, 0, 0).asDiagonal());
  add("point", 0, JointType::T_XYZ, Vec3(0, 0, 1), Vec3::Zero(), Mat3::Zero());
  model.finalize();
  return model;
}

std::vector<Model> testModels() {
  std::vector<Model> models;
  models.push_back(semiDefiniteModel());
  std::mt19937 rng(21);
  for (int type = 0; type < kJointTypeCount; ++type)
    models.push_back(test::randomModel(rng, 3, type));
  for (int i = 0; i < 4; ++i) models.push_back(test::randomModel(rng, 6));
  for (const auto& name : test::shippedModels()) models.push_back(loadModelYaml(test::shippedModelPath(name)));
  return models;
}

TEST(MassMatrix, SymmetricPositiveDefinite) {
  std::mt19937 rng(1);
  for (const Model& model : testModels()) {
    Data data(model);
    for (int s = 0; s < 20; ++s) {
      updateModel(model, data, test::randomState(rng, model), VecX::Zero(model.n));
      EXPECT_LT((data.M - data.M.transpose()).norm(), 1e-14 * data.M.norm());
      Eigen::SelfAdjointEigenSolver<MatX> eig(data.M);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << model.name;
    }
  }
}

// C_i = sum_jk (dM_ij/dq_k - 1/2 dM_jk/dq_i) qd_j qd_k and G = dV/dq, by central differences.
TEST(BiasForces, MatchLagrangian) {
  std::mt19937 rng(2);
  const double h = 1e-6;
  for (const Model& model : testModels()) {
    Data data(model), plus(model), minus(model);
    for (int s = 0; s < 10; ++s) {
      const VecX q = test::randomState(rng, model);
      const VecX qd = test::randomVector(rng, model.n, 1.0);
      updateModel(model, data, q, qd);
      std::vector<MatX> dM(model.n);
      VecX dV(model.n);
      for (int k = 0; k < model.n; ++k) {
        VecX qp = q, qm = q;
        qp[k] += h;
        qm[k] -= h;
        updateModel(model, plus, qp, qd);
        updateModel(model, minus, qm, qd);
        dM[k] = (plus.M - minus.M) / (2 * h);
        dV[k] = (potentialEnergy(model, plus) - potentialEnergy(model, minus)) / (2 * h);
      }
      VecX C = VecX::Zero(model.n);
      for (int i = 0; i < model.n; ++i) {
        MatX dMi = MatX::Zero(model.n, model.n);  // (dM_ij/dq_k) as a matrix over (j, k)
        for (int k = 0; k < model.n; ++k) dMi.col(k) = dM[k].row(i).transpose();
        C[i] = qd.dot(dMi * qd) - 0.5 * qd.dot(dM[i] * qd);
      }
      EXPECT_LT((data.C - C).norm(), 1e-6 * std::max(1.0, C.norm())) << model.name;
      EXPECT_LT((data.G - dV).norm(), 1e-6 * std::max(1.0, dV.norm())) << model.name;
    }
  }
}

TEST(InverseDynamics, EqualsMassMatrixTimesAccelerationPlusBias) {
  std::mt19937 rng(3);
  for (const Model& model : testModels()) {
    Data data(model);
    for (int s = 0; s < 10; ++s) {
      updateModel(model, data, test::randomState(rng, model), test::randomVector(rng, model.n, 1.0));
      const VecX qdd = test::randomVector(rng, model.n, 2.0);
      inverseDynamics(model, data, qdd);
      const VecX expected = data.M * qdd + data.C + data.G;
      EXPECT_LT((data.tau - expected).norm(), 1e-10 * std::max(1.0, expected.norm())) << model.name;
    }
  }
}

TEST(ForwardDynamics, SatisfiesEquationsOfMotion) {
  std::mt19937 rng(4);
  for (const Model& model : testModels()) {
    Data data(model);
    updateModel(model, data, test::randomState(rng, model), test::randomVector(rng, model.n, 1.0));
    const VecX a = test::randomVector(rng, model.m + model.p, 20.0);
    VecX qdd(model.n);
    forwardDynamics(model, data, a, qdd);
    const VecX residual = data.M * qdd + data.C + data.G - data.B * a;
    EXPECT_LT(residual.norm(), 1e-9 * std::max(1.0, (data.B * a).norm())) << model.name;
  }
}

TEST(ActuationMatrix, IsMinusLTransposeAndActiveSelection) {
  const Model model = loadModelYaml(test::shippedModelPath("spiderarm"));
  Data data(model);
  updateModel(model, data, model.qInitial, VecX::Zero(model.n));
  EXPECT_EQ(data.B.rows(), 12);
  EXPECT_EQ(data.B.cols(), 14);
  EXPECT_EQ((data.B.leftCols(8) + data.L.transpose()).norm(), 0.0);
  MatX A = MatX::Zero(12, 6);
  for (int j = 0; j < 6; ++j) A(6 + j, j) = 1.0;
  EXPECT_EQ((data.B.rightCols(6) - A).norm(), 0.0);
}

// A passive chain (no cables) swinging under gravity, RK4 with a small step, conserves energy.
TEST(Energy, ConservedByPassiveMultilink) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    const Model model = test::randomModel(rng, 4, -1, /*withCables=*/false);
    Data data(model);
    const VecX zeroA = VecX::Zero(model.m + model.p);
    VecX q = test::randomState(rng, model, 0.5), qd = test::randomVector(rng, model.n, 0.5);
    auto energy = [&](const VecX& qq, const VecX& vv) {
      updateModel(model, data, qq, vv);
      return kineticEnergy(model, data) + potentialEnergy(model, data);
    };
    auto accel = [&](const VecX& qq, const VecX& vv) {
      updateModel(model, data, qq, vv);
      VecX qdd(model.n);
      forwardDynamics(model, data, zeroA, qdd);
      return qdd;
    };
    const double e0 = energy(q, qd);
    double scale = 0.0, drift = 0.0;
    const double dt = 2e-4;
    for (int step = 0; step < 10000; ++step) {  // 2 s
      const VecX k1v = accel(q, qd), k1q = qd;
      const VecX k2v = accel(q + 0.5 * dt * k1q, qd + 0.5 * dt * k1v), k2q = qd + 0.5 * dt * k1v;
      const VecX k3v = accel(q + 0.5 * dt * k2q, qd + 0.5 * dt * k2v), k3q = qd + 0.5 * dt * k2v;
      const VecX k4v = accel(q + dt * k3q, qd + dt * k3v), k4q = qd + dt * k3v;
      q += dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
      qd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      const double e = energy(q, qd);
      scale = std::max(scale, kineticEnergy(model, data));
      drift = std::max(drift, std::fabs(e - e0));
    }
    ASSERT_GT(scale, 1e-3) << "the chain barely moved; the test would prove nothing";
    EXPECT_LT(drift / scale, 1e-6) << "trial " << trial;
  }
}

TEST(ModelUpdate, AllocatesNothing) {
  for (const auto& name : test::shippedModels()) {
    const Model model = loadModelYaml(test::shippedModelPath(name));
    Data data(model);
    std::mt19937 rng(6);
    const VecX q = test::randomState(rng, model), qd = test::randomVector(rng, model.n, 1.0);
    const VecX a = test::randomVector(rng, model.m + model.p, 10.0);
    VecX qdd(model.n);
    updateModel(model, data, q, qd);  // warm-up
    test::AllocationScope scope;
    for (int i = 0; i < 10; ++i) {
      updateModel(model, data, q, qd);
      forwardDynamics(model, data, a, qdd);
      inverseDynamics(model, data, qdd);
      updateCableKinematics(model, data, q);
    }
    EXPECT_EQ(scope.count(), 0u) << name;
  }
}

}  // namespace
}  // namespace trispace
