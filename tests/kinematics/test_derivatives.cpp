// L, J and Jdot qdot against central finite differences of l, x and J qdot, for every joint type
// and each shipped robot, at 50 random states each.
#include <gtest/gtest.h>

#include <cmath>

#include "support/random_models.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/model/spatial.hpp"

namespace trispace {
namespace {

constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;
constexpr int kStates = 50;

// Error relative to the numeric value, or to `scale` where the value itself is nearly zero (a
// bias acceleration can vanish while finite differences keep their 1e-11 round-off).
double relativeError(const MatX& analytic, const MatX& numeric, double scale = 1e-6) {
  return (analytic - numeric).norm() / std::max(scale, numeric.norm());
}

// Angle rows of x (Euler angles) are compared modulo 2 pi.
VecX wrappedDifference(const Model& model, const VecX& a, const VecX& b) {
  VecX d = a - b;
  for (size_t s = 0; s < model.opSpaces.size(); ++s) {
    const auto& op = model.opSpaces[s];
    if (op.kind == OpSpaceKind::Position) continue;
    const int row = model.opRowStart[s] + op.dim() - 3;
    for (int i = row; i < row + 3; ++i) d[i] = std::remainder(d[i], 2.0 * M_PI);
  }
  return d;
}

// Euler-angle Jacobians are singular at b = +-pi/2; finite differences are meaningless near it.
bool nearGimbalLock(const Model& model, const Data& data) {
  for (size_t s = 0; s < model.opSpaces.size(); ++s) {
    const auto& op = model.opSpaces[s];
    if (op.kind == OpSpaceKind::Position) continue;
    const int row = model.opRowStart[s] + op.dim() - 3;
    if (std::cos(data.x[row + 1]) < 0.2) return true;
  }
  return false;
}

struct Errors {
  double L = 0, J = 0, Jdot = 0, Jtask = 0;
};

Errors derivativeErrors(const Model& model, const VecX& q, const VecX& qdot) {
  Data data(model), plus(model), minus(model);
  updateModel(model, data, q, qdot);
  MatX Lfd(model.m, model.n), Jfd(model.r, model.n);
  for (int i = 0; i < model.n; ++i) {
    VecX qp = q, qm = q;
    qp[i] += kStep;
    qm[i] -= kStep;
    updateModel(model, plus, qp, qdot);
    updateModel(model, minus, qm, qdot);
    Lfd.col(i) = (plus.l - minus.l) / (2 * kStep);
    Jfd.col(i) = wrappedDifference(model, plus.x, minus.x) / (2 * kStep);
  }
  // d/dt (J qdot) along the motion q(t) = q + t qdot, with qdot fixed (qdd = 0).
  updateModel(model, plus, q + kStep * qdot, qdot);
  updateModel(model, minus, q - kStep * qdot, qdot);
  const VecX Jdotfd = (plus.J * qdot - minus.J * qdot) / (2 * kStep);
  const VecX Jtaskdotfd = (plus.Jtask * qdot - minus.Jtask * qdot) / (2 * kStep);
  Errors e;
  e.L = relativeError(data.L, Lfd);
  e.J = relativeError(data.J, Jfd);
  // Typical size of J qdot's rate of change: |J| |qdot|^2 (per unit length).
  const double biasScale = 1e-3 * data.J.norm() * qdot.squaredNorm();
  e.Jdot = relativeError(data.Jdot_qdot, Jdotfd, biasScale);
  e.Jtask = relativeError(data.Jtaskdot_qdot, Jtaskdotfd, biasScale);

  return e;
}

// A pulley cable whose next point lies within (or nearly on) the pulley's circle has no tangent
// there: the model lets it leave at once, and l has a kink that finite differences cannot follow.
// Random states reach it now and then; a robot never does.
bool insideAPulley(const Model& model, const Data& data) {
  for (int c = 0; c < model.m; ++c) {
    const Cable& cable = model.cables[c];
    if (!cable.hasPulley) continue;
    const Vec3 d = data.attachmentWorld[data.cableFirstAttachment[c] + 1] - cable.attachments[0].location;
    const double along = d.dot(cable.pulley.entry);
    const double swivel = (d - along * cable.pulley.entry).norm();
    if (std::hypot(swivel - cable.pulley.radius, along) < 1.01 * cable.pulley.radius) return true;
  }
  return false;
}

void checkModel(const Model& model, std::mt19937& rng, const std::string& label) {
  int checked = 0;
  Data probe(model);
  for (int trial = 0; checked < kStates && trial < 10 * kStates; ++trial) {
    const VecX q = test::randomState(rng, model);
    const VecX qdot = test::randomVector(rng, model.n, 1.0);
    updateModel(model, probe, q, qdot);
    if (nearGimbalLock(model, probe) || insideAPulley(model, probe)) continue;
    const Errors e = derivativeErrors(model, q, qdot);
    EXPECT_LT(e.L, kTolerance) << label << " L at state " << checked;
    EXPECT_LT(e.J, kTolerance) << label << " J at state " << checked;
    EXPECT_LT(e.Jdot, kTolerance) << label << " Jdot qdot at state " << checked;
    EXPECT_LT(e.Jtask, kTolerance) << label << " Jtaskdot qdot at state " << checked;
    ++checked;
  }
  EXPECT_EQ(checked, kStates) << label;
}

TEST(KinematicDerivatives, EveryJointType) {
  std::mt19937 rng(7);
  for (int type = 0; type < kJointTypeCount; ++type) {
    const Model model = test::randomModel(rng, 3, type);
    checkModel(model, rng, std::string("joint type ") + jointTypeName(static_cast<JointType>(type)));
  }
}

TEST(KinematicDerivatives, CablesOverPulleys) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 6; ++trial) {
    const Model model = test::randomModel(rng, 4, -1, true, /*withPulleys=*/true);
    checkModel(model, rng, "pulleys " + std::to_string(trial));
  }
}

// A hand-computable pulley: entry point at the origin, entry direction +z, radius 0.5, so the
// centre is (0.5, 0, 0) while B is on +x. B = (1.5, 0, 0.5): the cable runs up into the pulley,
// a quarter turn to its top T = (0.5, 0, 0.5), then 1 m horizontally to B.
TEST(Pulley, QuarterTurnByHand) {
  Model model;
  model.name = "pulley";
  Link link;
  link.name = "slider";
  link.joint.type = JointType::T_XYZ;
  link.joint.qInitial = Vec3(1.5, 0, 0.5);
  link.joint.qMin = VecX::Constant(3, -10);
  link.joint.qMax = VecX::Constant(3, 10);
  link.mass = 1;
  model.links.push_back(link);
  Cable cable;
  cable.name = "c";
  cable.fMax = 10;
  cable.attachments = {{0, Vec3::Zero()}, {1, Vec3::Zero()}};
  cable.hasPulley = true;
  cable.pulley.radius = 0.5;
  cable.pulley.entry = Vec3::UnitZ();
  model.cables.push_back(cable);
  model.finalize();
  Data data(model);
  updateCableKinematics(model, data, model.qInitial);
  EXPECT_NEAR(data.l[0], 0.5 * M_PI / 2 + 1.0, 1e-14);
  // The cable pulls B back along the tangent, towards the pulley: dl/dB = t = +x.
  EXPECT_LT((data.L.row(0).transpose() - Vec3::UnitX()).norm(), 1e-14);
  EXPECT_LT((data.attachmentWorld[0] - Vec3(0.5, 0, 0.5)).norm(), 1e-14);
  // Turned about the swivel axis (z) by 90 degrees, the same geometry in the y-z plane.
  updateCableKinematics(model, data, Vec3(0, 1.5, 0.5));
  EXPECT_NEAR(data.l[0], 0.5 * M_PI / 2 + 1.0, 1e-14);
  EXPECT_LT((data.L.row(0).transpose() - Vec3::UnitY()).norm(), 1e-14);
  // Below the entry point: B = (0.5 + 0.5, 0, -1) hangs straight down from the far side of
  // the pulley after half a turn.
  updateCableKinematics(model, data, Vec3(1.0, 0, -1.0));
  EXPECT_NEAR(data.l[0], 0.5 * M_PI + 1.0, 1e-12);
  EXPECT_LT((data.L.row(0).transpose() + Vec3::UnitZ()).norm(), 1e-12);
}

TEST(KinematicDerivatives, BranchingTrees) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 5; ++trial) {
    const Model model = test::randomModel(rng, 6);
    checkModel(model, rng, "random tree " + std::to_string(trial));
  }
}

TEST(KinematicDerivatives, ShippedRobots) {
  std::mt19937 rng(3);
  for (const auto& name : test::shippedModels()) {
    const Model model = loadModelYaml(test::shippedModelPath(name));
    checkModel(model, rng, name);
  }
}

TEST(KinematicDerivatives, GeneratedChains) {
  std::mt19937 rng(4);
  for (const auto& name : test::generatedModels()) checkModel(loadModelYaml(test::shippedModelPath(name)), rng, name);
}

TEST(OperationalPose, EulerAnglesRoundTrip) {
  std::mt19937 rng(5);
  for (int i = 0; i < 200; ++i) {
    Vec3 e = test::randomVector(rng, 3, 3.0);
    e.y() = std::remainder(e.y(), M_PI);
    if (std::fabs(e.y()) > M_PI / 2) e.y() = std::copysign(M_PI - std::fabs(e.y()), e.y());
    const Mat3 R = eulerXYZToRotation(e);
    EXPECT_LT((eulerXYZToRotation(rotationToEulerXYZ(R)) - R).norm(), 1e-12);
  }
}

TEST(OperationalPose, BMArmTipAtTableOneStart) {
  // Table I, rows 1-3: the BMArm tip starts at about [0, 0.595, 0].
  const Model model = loadModelYaml(test::shippedModelPath("bmarm"));
  Data data(model);
  VecX q(4);
  q << 0.18, 0, 0, -0.45;
  updateModel(model, data, q, VecX::Zero(4));
  EXPECT_NEAR(data.x[0], 0.0, 1e-3);
  EXPECT_NEAR(data.x[1], 0.595, 1e-3);
  EXPECT_NEAR(data.x[2], 0.0, 1e-3);
}

}  // namespace
}  // namespace trispace
