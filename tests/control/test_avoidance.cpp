// Avoidance measures and their gradients: K(q) (analytic, through the cable-length Hessians),
// the smallest cable-link distance, and the joint-limit function, against central differences.
#include <gtest/gtest.h>

#include "support/random_models.hpp"
#include "trispace/control/avoidance.hpp"
#include "trispace/dynamics/dynamics.hpp"

namespace trispace {
namespace {

constexpr double kStep = 1e-6;

// Central differences of a scalar function of q evaluated through a term's state().h.
template <typename Eval>
VecX numericGradient(const Model& model, const VecX& q, Eval eval) {
  VecX g(model.n);
  for (int k = 0; k < model.n; ++k) {
    VecX qp = q, qm = q;
    qp[k] += kStep;
    qm[k] -= kStep;
    g[k] = (eval(qp) - eval(qm)) / (2 * kStep);
  }
  return g;
}

TEST(Manipulability, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(41);
  std::vector<Model> models;
  for (const auto& name : test::shippedModels()) models.push_back(loadModelYaml(test::shippedModelPath(name)));
  // Random trees whose cables can drive every passive dof (otherwise K is 0 everywhere).
  while (models.size() < 7) {
    Model candidate = test::randomModel(rng, 2);
    Data probe(candidate);
    Manipulability measure(candidate);
    updateCableKinematics(candidate, probe, test::randomState(rng, candidate, 0.5));
    if (measure.evaluate(candidate, probe, false) != 0.0) models.push_back(candidate);
  }
  for (const Model& model : models) {
    Data data(model);
    Manipulability k(model);
    auto value = [&](const VecX& q) {
      updateCableKinematics(model, data, q);
      return k.evaluate(model, data, false);
    };
    int checked = 0;
    for (int s = 0; s < 40 && checked < 20; ++s) {
      const VecX q = test::randomState(rng, model, 0.5);
      const VecX fd = numericGradient(model, q, value);
      updateCableKinematics(model, data, q);
      const double K = k.evaluate(model, data, true);
      if (K == 0.0) continue;  // rank deficient or no null space: K is flat at 0
      EXPECT_LT((k.gradient() - fd).norm(), 1e-5 * std::max(1.0, fd.norm())) << model.name << " K=" << K;
      ++checked;
    }
    EXPECT_GT(checked, 0) << model.name;
  }
}

TEST(Manipulability, IsOneAtIsotropyAndBounded) {
  // A point mass on a T_XYZ joint pulled by four cables to a regular tetrahedron's vertices is
  // unilaterally isotropic at the centre: K = 1.
  Model model;
  Link link;
  link.name = "point";
  link.joint.type = JointType::T_XYZ;
  link.joint.qInitial = link.joint.qMin = link.joint.qMax = VecX::Zero(3);
  link.joint.qMin.setConstant(-1);
  link.joint.qMax.setConstant(1);
  link.mass = 1.0;
  link.inertia = Mat3::Identity() * 0.01;
  model.links.push_back(link);
  const Vec3 v[4] = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
  for (int c = 0; c < 4; ++c) {
    Cable cable;
    cable.name = "c" + std::to_string(c);
    cable.fMin = 0;
    cable.fMax = 10;
    cable.attachments = {{0, v[c]}, {1, Vec3::Zero()}};
    model.cables.push_back(cable);
  }
  OperationalSpace op;
  op.name = "p";
  op.link = 1;
  model.opSpaces.push_back(op);
  model.finalize();
  Data data(model);
  Manipulability k(model);
  updateCableKinematics(model, data, VecX::Zero(3));
  // (A kink, not a smooth maximum: the singular values and the null-vector entries all tie.)
  EXPECT_NEAR(k.evaluate(model, data, true), 1.0, 1e-12);
  updateCableKinematics(model, data, Vec3(0.3, -0.2, 0.1));
  const double off = k.evaluate(model, data, false);
  EXPECT_LT(off, 1.0);
  EXPECT_GT(off, 0.0);
}

TEST(Interference, GradientMatchesFiniteDifferences) {
  const Model model = loadModelYaml(test::shippedModelPath("spiderarm"));
  InterferenceSettings settings;
  settings.common.enabled = true;
  for (int c = 0; c < model.m; ++c)
    for (int link = 2; link <= model.numLinks(); ++link)
      settings.pairs.push_back({{SegmentOwner::Kind::Cable, c}, {SegmentOwner::Kind::Link, link}});
  ASSERT_EQ(settings.pairs.size(), 48u);
  InterferenceTerm term(model, settings);
  Data data(model);
  auto value = [&](const VecX& q) {
    updateModel(model, data, q, VecX::Zero(model.n));
    term.evaluate(model, data);
    return term.state().h;
  };
  std::mt19937 rng(42);
  int checked = 0;
  for (int s = 0; s < 60; ++s) {
    VecX q = model.qInitial + test::randomVector(rng, model.n, 1.0);
    q.head(3) = model.qInitial.head(3) + test::randomVector(rng, 3, 0.3);
    q.segment(3, 3) = test::randomVector(rng, 3, 0.1);
    const VecX fd = numericGradient(model, q, value);
    value(q);
    const double h0 = term.state().h;
    const VecX g = term.state().gradient;
    // Skip states where the closest pair switches within the difference step (a kink).
    if (std::fabs(value(q + 1e-5 * fd.normalized()) - (h0 + 1e-5 * fd.norm())) > 1e-9) continue;
    EXPECT_LT((g - fd).norm(), 1e-6 * std::max(1.0, fd.norm())) << "state " << s << " h=" << h0;
    ++checked;
  }
  EXPECT_GT(checked, 30);
}

// w of eq (37) at one state, by its defining properties rather than its formula: moving the buffer
// epsilon by x moves delta_min - epsilon by -x, so w(x) over x is the weight as a function of the
// distance. It is 1/2 on the buffer, symmetric (w(x) + w(-x) = 1), increasing as the buffer rises
// above the distance, with slope lambda_w / 4 there, and, as the paper says for a high lambda_w
// (its SpiderArm uses 100 with epsilon = 0.2 m), near unity just inside the buffer and near zero
// just outside.
TEST(Interference, WeightHasTheSigmoidsPropertiesOfEq37) {
  const Model model = loadModelYaml(test::shippedModelPath("spiderarm"));
  Data data(model);
  updateModel(model, data, model.qInitial, VecX::Zero(model.n));
  InterferenceSettings settings;
  settings.common.enabled = true;
  settings.pairs.push_back({{SegmentOwner::Kind::Cable, 0}, {SegmentOwner::Kind::Link, 7}});
  settings.lambdaW = 100.0;
  InterferenceTerm probe(model, settings);
  probe.evaluate(model, data);
  const double distance = probe.state().h;
  auto weight = [&](double x) {
    InterferenceSettings shifted = settings;
    shifted.buffer = distance + x;
    InterferenceTerm term(model, shifted);
    term.evaluate(model, data);
    return term.state().weight;
  };
  EXPECT_DOUBLE_EQ(weight(0.0), 0.5);
  double previous = 0.0;
  for (double x = -0.2; x <= 0.2; x += 0.01) {
    const double w = weight(x);
    EXPECT_GT(w, previous) << "x = " << x;
    EXPECT_NEAR(w + weight(-x), 1.0, 1e-12) << "x = " << x;
    previous = w;
  }
  const double h = 1e-5;
  EXPECT_NEAR((weight(h) - weight(-h)) / (2 * h), 100.0 / 4.0, 1e-3);
  EXPECT_GT(weight(0.05), 0.99);  // 5 cm inside the buffer
  EXPECT_LT(weight(-0.05), 0.01); // 5 cm outside it
}

TEST(JointLimits, GradientPushesAwayAndMatchesFiniteDifferences) {
  const Model model = loadModelYaml(test::shippedModelPath("bmarm"));
  JointLimitSettings settings;
  settings.common.enabled = true;
  settings.bufferFraction = 0.2;  // buffers of 0.4 rad on [-1, 1]
  JointLimitTerm term(model, settings);
  Data data(model);
  auto value = [&](const VecX& q) {
    updateModel(model, data, q, VecX::Zero(model.n));
    term.evaluate(model, data);
    return term.state().h;
  };
  VecX q(4);
  q << 0.9, -0.75, 0.0, 0.2;  // two joints inside their buffers, two outside
  const VecX fd = numericGradient(model, q, value);
  value(q);
  EXPECT_LT((term.state().gradient - fd).norm(), 1e-8);
  EXPECT_LT(term.state().gradient[0], 0.0);  // pushes q1 down, away from q_max
  EXPECT_GT(term.state().gradient[1], 0.0);  // pushes q2 up, away from q_min
  EXPECT_EQ(term.state().gradient[2], 0.0);
  EXPECT_EQ(term.state().weight, 1.0);
  value(VecX::Zero(4));
  EXPECT_EQ(term.state().weight, 0.0);
}

}  // namespace
}  // namespace trispace
