// The reactive controller: equations of motion and bounds hold, the PD law is achieved when
// nothing competes with it, the null-space parameterisation moves only the null space, the
// orientation error lives on SO(3), failures are handled, and a step allocates nothing.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <array>

#include "support/alloc_counter.hpp"
#include "support/controller_settings.hpp"
#include "support/random_models.hpp"
#include "trispace/control/controller.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/model/spatial.hpp"

namespace trispace {
namespace {

Model shipped(const std::string& name) { return loadModelYaml(test::shippedModelPath(name)); }

// A reference a little away from the current pose, at rest: forces stay well inside bounds.
Reference nearbyReference(const Model& model, const VecX& q, std::mt19937& rng, double offset = 0.005) {
  Data data(model);
  updateModel(model, data, q, VecX::Zero(model.n));
  Reference ref(model.r);
  ref.x = data.x + test::randomVector(rng, model.r, offset);
  ref.xd = test::randomVector(rng, model.r, 0.01);
  ref.xdd = test::randomVector(rng, model.r, 0.05);
  return ref;
}

TEST(Controller, SatisfiesEquationsOfMotionAndBounds) {
  std::mt19937 rng(51);
  for (const auto& name : test::shippedModels()) {
    const Model model = shipped(name);
    ReactiveController controller(model, test::paperGains(model));
    StepOutput out(model);
    const VecX theta = ReactiveController::defaultTheta(model, 1e-6, 0.0);
    int ok = 0;
    for (int s = 0; s < 30; ++s) {
      const VecX q = model.qInitial + test::randomVector(rng, model.n, 0.05);
      const VecX qd = test::randomVector(rng, model.n, 0.05);
      const Reference ref = nearbyReference(model, q, rng);
      controller.step(q, qd, ref, theta, 0.01, out);
      ASSERT_TRUE(out.a.allFinite());
      ASSERT_TRUE(out.qdd.allFinite());
      if (out.status != StepStatus::Ok) continue;
      ++ok;
      // The returned actuation is clipped to its bounds; the QP's own solution must already be
      // inside them, to the solver's feasibility tolerance.
      const VecX z = controller.qpResult().z.tail(out.a.size());
      for (int i = 0; i < z.size(); ++i) {
        const double tol = 1e-9 * std::max({1.0, std::fabs(model.aMin[i]), std::fabs(model.aMax[i])});
        EXPECT_GE(z[i], model.aMin[i] - tol) << name;
        EXPECT_LE(z[i], model.aMax[i] + tol) << name;
        EXPECT_NEAR(out.a[i], z[i], tol) << name;  // clipping moved it by round-off only
      }
      const Data& d = controller.data();
      const VecX residual = d.M * out.qdd + d.C + d.G - d.B * out.a;
      const double scale = std::max(1.0, (d.B * out.a).norm() + d.G.norm());
      EXPECT_LT(residual.norm(), 1e-9 * scale) << name;
    }
    EXPECT_GT(ok, 25) << name;
  }
}

TEST(Controller, AchievesThePdLawWhenNothingCompetes) {
  std::mt19937 rng(52);
  for (const auto& name : test::shippedModels()) {
    const Model model = shipped(name);
    ReactiveController controller(model, test::paperGains(model));
    StepOutput out(model);
    // alpha small enough that the effort term moves qdd by less than 1e-8 (it trades about
    // alpha |a| |M| of acceleration error for effort).
    const VecX theta = ReactiveController::defaultTheta(model, 1e-12, 0.0);
    int checked = 0;
    for (int s = 0; s < 20; ++s) {
      const VecX q = model.qInitial + test::randomVector(rng, model.n, 0.02);
      const VecX qd = test::randomVector(rng, model.n, 0.02);
      controller.step(q, qd, nearbyReference(model, q, rng, 0.002), theta, 0.01, out);
      ASSERT_EQ(out.status, StepStatus::Ok) << name;
      // The PD law (16): xdd = J qdd + Jdot qdot = xdd_d + Kd edot + Kp e, i.e. J qdd = b (eq 18).
      const Data& d = controller.data();
      EXPECT_LT((d.Jtask * out.qdd - controller.pdLaw()).norm(), 1e-6) << name;
      ++checked;
    }
    EXPECT_EQ(checked, 20) << name;
  }
}

TEST(Controller, NullSpaceParameterMovesOnlyTheNullSpace) {
  std::mt19937 rng(53);
  for (const auto& name : test::shippedModels()) {
    const Model model = shipped(name);
    ReactiveController controller(model, test::paperGains(model));
    StepOutput out(model);
    const VecX q = model.qInitial + test::randomVector(rng, model.n, 0.02);
    const Reference ref = nearbyReference(model, q, rng);
    // D = 0, W_q = I: the target is the minimum-norm solution J^+ b.
    VecX theta = ReactiveController::defaultTheta(model, 1e-6, 0.0);
    controller.step(q, VecX::Zero(model.n), ref, theta, 0.01, out);
    const Data& d = controller.data();
    const MatX Jpinv = d.Jtask.completeOrthogonalDecomposition().pseudoInverse();
    const VecX minNorm = Jpinv * controller.pdLaw();
    EXPECT_LT((controller.trackingAcceleration() - minNorm).norm(), 1e-9 * std::max(1.0, minNorm.norm())) << name;
    const VecX taskPart = d.Jtask * controller.trackingAcceleration();
    // A nonzero D changes qdd_T but not J qdd_T.
    theta.head(model.n) = test::randomVector(rng, model.n, 2.0);
    controller.step(q, VecX::Zero(model.n), ref, theta, 0.01, out);
    EXPECT_GT((controller.trackingAcceleration() - minNorm).norm(), 1e-6 * minNorm.norm()) << name;
    EXPECT_LT((d.Jtask * controller.trackingAcceleration() - taskPart).norm(), 1e-9 * std::max(1.0, taskPart.norm()))
        << name;
  }
}

// The null-space stabilisation (an extension, off by default) adds exactly the projection of the
// joint-space PD -kd qdot - kp (q - q_initial) onto the task's null space: J qdd_T is unchanged,
// and the rest is the projector (independently: I - J^+ J by complete orthogonal decomposition,
// W_q = I) applied to the PD.
TEST(Controller, NullSpaceStabilisationIsTheProjectedJointPd) {
  std::mt19937 rng(54);
  for (const auto& name : test::shippedModels()) {
    const Model model = shipped(name);
    const VecX q = model.qInitial + test::randomVector(rng, model.n, 0.02);
    const VecX qd = test::randomVector(rng, model.n, 0.05);
    const Reference ref = nearbyReference(model, q, rng);
    const VecX theta = ReactiveController::defaultTheta(model, 1e-6, 0.0);
    ReactiveController plain(model, test::paperGains(model));
    StepOutput out(model);
    plain.step(q, qd, ref, theta, 0.01, out);
    const VecX qddPlain = plain.trackingAcceleration();
    ControllerSettings settings = test::paperGains(model);
    settings.nullSpaceKp = 400;
    settings.nullSpaceKd = 40;
    ReactiveController stabilised(model, settings);
    stabilised.step(q, qd, ref, theta, 0.01, out);
    const Data& d = stabilised.data();
    const MatX Jpinv = d.Jtask.completeOrthogonalDecomposition().pseudoInverse();
    const MatX projector = MatX::Identity(model.n, model.n) - Jpinv * d.Jtask;
    const VecX expected = qddPlain + projector * (-40 * qd - 400 * (q - model.qInitial));
    EXPECT_LT((stabilised.trackingAcceleration() - expected).norm(), 1e-9 * std::max(1.0, expected.norm())) << name;
    EXPECT_LT((d.Jtask * (stabilised.trackingAcceleration() - qddPlain)).norm(), 1e-9 * std::max(1.0, expected.norm()))
        << name;
  }
}

TEST(OrientationError, ZeroForEqualRotationsWithDifferentEulerTriples) {
  std::mt19937 rng(54);
  for (int i = 0; i < 100; ++i) {
    const Vec3 e = test::randomVector(rng, 3, 1.2);
    // (a + pi, pi - b, c + pi) describes the same rotation.
    const Vec3 other(e.x() + M_PI, M_PI - e.y(), e.z() - M_PI);
    ASSERT_LT((eulerXYZToRotation(e) - eulerXYZToRotation(other)).norm(), 1e-12);
    EXPECT_LT(orientationError(other, eulerXYZToRotation(e)).norm(), 1e-12);
    EXPECT_LT(orientationError(e + Vec3(0, 0, 2 * M_PI), eulerXYZToRotation(e)).norm(), 1e-12);
  }
}

TEST(OrientationError, CorrectNearTheEulerSingularity) {
  // At b = pi/2, a and c rotate about the same axis; the error must still be the true rotation.
  std::mt19937 rng(55);
  for (int i = 0; i < 50; ++i) {
    const Vec3 desired(0.3 * i / 50.0, M_PI / 2 - 1e-9 * i, -0.2);
    const Vec3 axis = test::randomVector(rng, 3, 1.0).normalized();
    const double angle = 0.05;
    // actual = R_err^-1 R_d, so that R_d R^T = R_err
    const Mat3 Rerr = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    const Mat3 actual = Rerr.transpose() * eulerXYZToRotation(desired);
    EXPECT_LT((orientationError(desired, actual) - angle * axis).norm(), 1e-12);
  }
  EXPECT_LT((rotationLog(Eigen::AngleAxisd(M_PI - 1e-9, Vec3::UnitY()).toRotationMatrix()) -
             (M_PI - 1e-9) * Vec3::UnitY())
                .norm(),
            1e-6);
}

ControllerSettings allAvoidance(const Model& model) {
  ControllerSettings s = test::paperGains(model);
  s.manipulability.common.enabled = true;
  s.manipulability.common.hard = true;
  s.jointLimits.common.enabled = true;
  s.jointLimits.common.hard = true;
  if (model.numLinks() > 1) {
    s.interference.common.enabled = true;
    s.interference.common.hard = true;
    for (int c = 0; c < model.m; ++c)
      for (int link = 2; link <= model.numLinks(); ++link)
        s.interference.pairs.push_back({{SegmentOwner::Kind::Cable, c}, {SegmentOwner::Kind::Link, link}});
  }
  return s;
}

TEST(Controller, StepAllocatesNothing) {
  for (const auto& name : test::shippedModels()) {
    const Model model = shipped(name);
    ReactiveController controller(model, allAvoidance(model));
    StepOutput out(model);
    std::mt19937 rng(56);
    std::vector<VecX> qs, qds;
    std::vector<Reference> refs;
    for (int s = 0; s < 20; ++s) {
      qs.push_back(model.qInitial + test::randomVector(rng, model.n, 0.05));
      qds.push_back(test::randomVector(rng, model.n, 0.1));
      refs.push_back(nearbyReference(model, qs.back(), rng));
    }
    VecX theta = ReactiveController::defaultTheta(model, 1e-6, 1e-2);
    controller.step(qs[0], qds[0], refs[0], theta, 0.01, out);
    test::AllocationScope scope;
    for (int s = 0; s < 20; ++s) controller.step(qs[s], qds[s], refs[s], theta, 0.01, out);
    theta[model.n + 1] = std::log(0.2);  // a new beta: H is refactorised
    for (int s = 0; s < 20; ++s) controller.step(qs[s], qds[s], refs[s], theta, 0.01, out);
    EXPECT_EQ(scope.count(), 0u) << name;
  }
}

TEST(Controller, InvalidInputNeverGivesNaNOrOutOfBounds) {
  const Model model = shipped("spiderarm");
  ReactiveController controller(model, test::paperGains(model));
  StepOutput out(model);
  std::mt19937 rng(57);
  const VecX theta = ReactiveController::defaultTheta(model, 1e-6, 0.0);
  VecX q = model.qInitial;
  const Reference ref = nearbyReference(model, q, rng);
  ASSERT_EQ(controller.step(q, VecX::Zero(model.n), ref, theta, 0.01, out), StepStatus::Ok);
  const VecX good = out.a;
  q[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(controller.step(q, VecX::Zero(model.n), ref, theta, 0.01, out), StepStatus::InvalidInput);
  EXPECT_TRUE(out.a.allFinite());
  EXPECT_TRUE(out.qdd.allFinite());
  EXPECT_EQ(out.a, good);  // the last feasible actuation
  EXPECT_EQ(controller.step(model.qInitial, VecX::Zero(model.n), ref, theta, -0.01, out), StepStatus::InvalidInput);
  EXPECT_EQ(controller.step(model.qInitial, VecX::Zero(3), ref, theta, 0.01, out), StepStatus::InvalidInput);
  Reference bad = ref;
  bad.xdd[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(controller.step(model.qInitial, VecX::Zero(model.n), bad, theta, 0.01, out), StepStatus::InvalidInput);
  EXPECT_TRUE((out.a.array() >= model.aMin.array()).all() && (out.a.array() <= model.aMax.array()).all());
}

TEST(Controller, InfeasibleQpReturnsTheLastFeasibleActuation) {
  const Model model = shipped("bmarm");
  ControllerSettings s;
  s.manipulability.common.enabled = true;
  s.manipulability.common.hard = true;
  s.manipulability.hardMin = 2.0;  // K <= 1 always: the hard row is always present...
  ReactiveController controller(model, s);
  StepOutput out(model);
  std::mt19937 rng(58);
  const Reference ref = nearbyReference(model, model.qInitial, rng);
  VecX theta = ReactiveController::defaultTheta(model, 1e-6, 1e-2);
  ASSERT_EQ(controller.step(model.qInitial, VecX::Zero(4), ref, theta, 0.01, out), StepStatus::Ok);
  EXPECT_EQ(out.hardRows, 1);
  // ...and with an impossible rate (K must grow by 1e9 per second) it cannot be met. Before any
  // success the fallback is the resting actuation (smallest forces); after one, the last
  // feasible actuation.
  ControllerSettings impossible = s;
  impossible.manipulability.common.hardRate = 1e9;
  ReactiveController failing(model, impossible);
  ASSERT_EQ(failing.step(model.qInitial, VecX::Zero(4), ref, theta, 0.01, out), StepStatus::QpInfeasible);
  EXPECT_EQ(out.a, model.aMin);
  // The equations of motion still hold for the returned pair.
  const Data& d = failing.data();
  EXPECT_LT((d.M * out.qdd + d.C + d.G - d.B * out.a).norm(), 1e-9 * (1.0 + d.G.norm()));
  // A controller that has succeeded returns its last feasible actuation on a failure.
  ReactiveController recovering(model, s);
  ASSERT_EQ(recovering.step(model.qInitial, VecX::Zero(4), ref, theta, 0.01, out), StepStatus::Ok);
  const VecX good = out.a;
  VecX twisted = model.qInitial;
  twisted[3] = std::numeric_limits<double>::infinity();
  ASSERT_EQ(recovering.step(twisted, VecX::Zero(4), ref, theta, 0.01, out), StepStatus::InvalidInput);
  EXPECT_EQ(out.a, good);
  EXPECT_TRUE(std::isnan(out.manipulability));  // no stale diagnostics
}

TEST(Controller, FailurePathsAllocateNothing) {
  const Model model = shipped("bmarm");
  ControllerSettings s;
  s.manipulability.common.enabled = true;
  s.manipulability.common.hard = true;
  s.manipulability.hardMin = 2.0;
  s.manipulability.common.hardRate = 1e9;  // every QP infeasible: the fallback path
  ReactiveController failing(model, s);
  StepOutput out(model);
  std::mt19937 rng(59);
  const Reference ref = nearbyReference(model, model.qInitial, rng);
  const VecX theta = ReactiveController::defaultTheta(model, 1e-6, 1e-2);
  VecX bad = model.qInitial;
  bad[0] = std::numeric_limits<double>::quiet_NaN();
  failing.step(model.qInitial, VecX::Zero(4), ref, theta, 0.01, out);
  const VecX rest = VecX::Zero(4);
  std::array<StepStatus, 20> status{};
  test::AllocationScope scope;
  for (int k = 0; k < 10; ++k) {
    status[2 * k] = failing.step(model.qInitial, rest, ref, theta, 0.01, out);
    status[2 * k + 1] = failing.step(bad, rest, ref, theta, 0.01, out);
  }
  EXPECT_EQ(scope.count(), 0u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(status[2 * k], StepStatus::QpInfeasible);
    EXPECT_EQ(status[2 * k + 1], StepStatus::InvalidInput);
  }
}

TEST(Controller, RejectsAnOutputOfTheWrongSize) {
  const Model model = shipped("bmarm");
  ReactiveController controller(model, ControllerSettings{});
  StepOutput unsized;
  std::mt19937 rng(60);
  const Reference ref = nearbyReference(model, model.qInitial, rng);
  EXPECT_EQ(controller.step(model.qInitial, VecX::Zero(4), ref, ReactiveController::defaultTheta(model, 1e-6, 0.0), 0.01,
                            unsized),
            StepStatus::InvalidInput);
}

TEST(Controller, RejectsAlphaOutsideTheQpRange) {
  const Model model = shipped("bmarm");
  ReactiveController controller(model, ControllerSettings{});
  StepOutput out(model);
  std::mt19937 rng(61);
  const Reference ref = nearbyReference(model, model.qInitial, rng);
  EXPECT_EQ(controller.step(model.qInitial, VecX::Zero(4), ref, ReactiveController::defaultTheta(model, 1e-20, 0.0),
                            0.01, out),
            StepStatus::InvalidInput);
  EXPECT_EQ(controller.step(model.qInitial, VecX::Zero(4), ref, ReactiveController::defaultTheta(model, 1e20, 0.0),
                            0.01, out),
            StepStatus::InvalidInput);
}

TEST(Controller, RejectsInconsistentSettings) {
  const Model model = shipped("bmarm");
  ControllerSettings s;
  s.kp = VecX::Constant(2, 100.0);
  EXPECT_THROW(ReactiveController(model, s), ConfigError);
  s.kp.resize(0);
  s.wa = VecX::Constant(6, -1.0);
  EXPECT_THROW(ReactiveController(model, s), ConfigError);
}

}  // namespace
}  // namespace trispace
