// Workspace conditions against hand-computable cases (a point mass on cables, a planar 2R held by
// its joint motors, cables at known distances) and, on the paper's robots, against ALGLIB's LP
// solver and Eigen's SVD.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "trispace/io/model_io.hpp"
#include "trispace/workspace/conditions.hpp"
#include "support/alloc_counter.hpp"
#include "workspace_alglib.hpp"

namespace trispace {
namespace {

constexpr double kG = 9.81;

Joint joint(JointType type, const Vec3& location, double lo, double hi) {
  Joint j;
  j.type = type;
  j.location = location;
  const int d = jointDofs(type);
  j.qInitial = VecX::Zero(d);
  j.qMin = VecX::Constant(d, lo);
  j.qMax = VecX::Constant(d, hi);
  return j;
}

Cable cable(const std::string& name, const Vec3& base, int link, const Vec3& onLink, double fMin, double fMax) {
  Cable c;
  c.name = name;
  c.attachments = {{0, base}, {link, onLink}};
  c.fMin = fMin;
  c.fMax = fMax;
  return c;
}

void addPositionSpace(Model& m, int link) {
  OperationalSpace op;
  op.name = "p";
  op.link = link;
  m.opSpaces.push_back(op);
}

// A point mass (T_XYZ body at the world origin) on cables from the given anchors to its centre.
Model pointMass(const std::vector<Vec3>& anchors, double mass, double fMin, double fMax) {
  Model m;
  m.name = "point";
  Link body;
  body.name = "body";
  body.joint = joint(JointType::T_XYZ, Vec3::Zero(), -5, 5);
  body.mass = mass;
  body.inertia = Mat3::Identity() * 1e-3;
  m.links.push_back(body);
  for (size_t i = 0; i < anchors.size(); ++i)
    m.cables.push_back(cable("c" + std::to_string(i), anchors[i], 1, Vec3::Zero(), fMin, fMax));
  addPositionSpace(m, 1);
  m.finalize();
  return m;
}

PointResult evaluateAt(const Model& m, const VecX& q, const WorkspaceSettings& s = {}) {
  PointEvaluator ev(m, s);
  PointResult r;
  ev.evaluate(q, r);
  return r;
}

const std::vector<Vec3> kCorners = {{1, 1, 1}, {-1, 1, 1}, {-1, -1, 1}, {1, -1, 1}};

TEST(StaticCondition, PointMassUnderFourCornersHasTheHandMargin) {
  // By symmetry each cable carries f = m g sqrt(3) / 4; the only internal force (+, -, +, -) only
  // moves two cables away from the middle of their range, so the margin is 1 - |f - mid| / half.
  const double f = kG * std::sqrt(3.0) / 4.0;
  const Model m = pointMass(kCorners, 1.0, 0.0, 10.0);
  const PointResult r = evaluateAt(m, VecX::Zero(3));
  EXPECT_NEAR(r.capacityMargin, 1.0 - std::fabs(f - 5.0) / 5.0, 1e-9);
  EXPECT_TRUE(r.staticFeasible);
  // Four cables from above cannot pull down: no wrench closure.
  EXPECT_FALSE(r.wrenchClosure);
  EXPECT_NEAR(r.tensionFactor, 0.0, 1e-9);
  // The cables meet only at their shared attachment point: nothing to interfere.
  EXPECT_TRUE(r.interferenceFree);
  EXPECT_TRUE(std::isinf(r.minDistance));

  const Model weak = pointMass(kCorners, 1.0, 0.0, 4.0);
  const PointResult w = evaluateAt(weak, VecX::Zero(3));
  EXPECT_NEAR(w.capacityMargin, 1.0 - (f - 2.0) / 2.0, 1e-9);
  EXPECT_FALSE(w.staticFeasible);
}

TEST(StaticCondition, ExternalWrenchAddsToGravity) {
  // A downward force equal to the weight, applied away from the centre (the moment does not act on
  // a point mass's translations), doubles every cable force.
  const double f = 2.0 * kG * std::sqrt(3.0) / 4.0;
  const Model m = pointMass(kCorners, 1.0, 0.0, 10.0);
  WorkspaceSettings s;
  s.wrenches.push_back({1, Vec3(0.2, 0, 0), Vec3(0, 0, -kG), Vec3::Zero()});
  const PointResult r = evaluateAt(m, VecX::Zero(3), s);
  EXPECT_NEAR(r.capacityMargin, 1.0 - std::fabs(f - 5.0) / 5.0, 1e-9);
  // An upward force equal to the weight cancels it: every force at 0, the bottom of its range.
  s.wrenches[0].force = Vec3(0, 0, kG);
  EXPECT_NEAR(evaluateAt(m, VecX::Zero(3), s).capacityMargin, 0.0, 1e-9);
}

TEST(WrenchClosure, TetrahedronIsIsotropicAtItsCentreAndNotElsewhere) {
  const std::vector<Vec3> tet = {{2, 2, 2}, {2, -2, -2}, {-2, 2, -2}, {-2, -2, 2}};
  const Model m = pointMass(tet, 1.0, 0.0, 10.0);
  const PointResult c = evaluateAt(m, VecX::Zero(3));
  EXPECT_TRUE(c.wrenchClosure);
  EXPECT_NEAR(c.tensionFactor, 1.0, 1e-9);
  // Elsewhere the internal force is the null vector of the 3 x 4 matrix of unit vectors (all one
  // sign inside the tetrahedron): TF = min / max of it.
  const Vec3 p(0.3, -0.2, 0.4);
  Eigen::Matrix<double, 3, 4> U;
  for (int i = 0; i < 4; ++i) U.col(i) = (tet[i] - p).normalized();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(U, Eigen::ComputeFullV);
  const Eigen::Vector4d n = svd.matrixV().col(3).cwiseAbs();
  const PointResult e = evaluateAt(m, p);
  EXPECT_TRUE(e.wrenchClosure);
  EXPECT_NEAR(e.tensionFactor, n.minCoeff() / n.maxCoeff(), 1e-8);
  // Outside the tetrahedron the cables cannot all be in tension.
  EXPECT_FALSE(evaluateAt(m, Vec3(0, 0, 2.5)).wrenchClosure);  // v_i . p < -|v_i|^2 / 3 for two vertices
}

// A planar 2R arm in the x-z plane (R_Y joints, unit links, point masses at the link ends) held
// only by its joint motors. By hand: G1 = -g (m1 l1 c1 + m2 (l1 c1 + l2 c12)), G2 = -g m2 l2 c12,
// statically feasible iff each |G_i - mid_i| <= half_i, with margin 1 - max_i |G_i - mid_i| / half_i.
Model planar2R(double tauMin, double tauMax, const std::vector<Cable>& cables = {}) {
  Model m;
  m.name = "2R";
  for (int k = 0; k < 2; ++k) {
    Link l;
    l.name = "l" + std::to_string(k + 1);
    l.parent = k;
    l.joint = joint(JointType::R_Y, k == 0 ? Vec3::Zero() : Vec3(1, 0, 0), -3.2, 3.2);
    l.joint.actuated = true;
    l.joint.effortMin = VecX::Constant(1, tauMin);
    l.joint.effortMax = VecX::Constant(1, tauMax);
    l.mass = k == 0 ? 2.0 : 1.0;
    l.com = Vec3(1, 0, 0);
    l.inertia = Mat3::Identity() * 1e-4;
    l.end = Vec3(1, 0, 0);
    m.links.push_back(l);
  }
  m.cables = cables;
  addPositionSpace(m, 2);
  m.finalize();
  return m;
}

TEST(StaticCondition, Planar2RMatchesTheHandGravityTorques) {
  for (const auto& [lo, hi] : {std::pair{-30.0, 30.0}, std::pair{-5.0, 40.0}, std::pair{-12.0, 12.0}}) {
    const Model m = planar2R(lo, hi);
    const double mid = (lo + hi) / 2, half = (hi - lo) / 2;
    for (const auto& [q1, q2] : {std::pair{0.0, 0.0}, std::pair{0.7, -0.3}, std::pair{-1.2, 2.0}, std::pair{1.5707, 0.0},
                                 std::pair{3.0, -2.5}}) {
      const double c1 = std::cos(q1), c12 = std::cos(q1 + q2);
      const double G1 = -kG * (2.0 * c1 + 1.0 * (c1 + c12)), G2 = -kG * c12;
      const double margin = 1.0 - std::max(std::fabs(G1 - mid), std::fabs(G2 - mid)) / half;
      const PointResult r = evaluateAt(m, Eigen::Vector2d(q1, q2));
      EXPECT_NEAR(r.capacityMargin, margin, 1e-8) << lo << " " << hi << " at " << q1 << ", " << q2;
      EXPECT_EQ(bool(r.staticFeasible), margin >= 0) << lo << " " << hi << " at " << q1 << ", " << q2;
      // No cables: wrench closure does not apply.
      EXPECT_TRUE(std::isnan(r.tensionFactor));
    }
  }
}

TEST(Interference, DistancesOfParallelAndCrossingCables) {
  // At q = 0: link 1 on the x axis from 0 to 1; cable a horizontal at z = 0.3 above it (to link 2),
  // cable b along y at x = 0.5, z = 0.4. Distances: a-link1 0.3, b-link1 0.4, a-b 0.1 (they cross
  // in projection); the links the cables are attached to are left out.
  const Model m = planar2R(-100, 100, {cable("a", Vec3(0, 0, 0.3), 2, Vec3(0.5, 0, 0.3), 0, 100),
                                      cable("b", Vec3(0.5, -1, 0.4), 2, Vec3(-0.5, 1, 0.4), 0, 100)});
  WorkspaceSettings s;
  s.conditions = kInterference;
  s.interferenceThreshold = 0.15;
  PointResult r = evaluateAt(m, Eigen::Vector2d(0, 0), s);
  EXPECT_NEAR(r.minDistance, 0.1, 1e-12);
  EXPECT_FALSE(r.interferenceFree);
  s.interferenceThreshold = 0.05;
  EXPECT_TRUE(evaluateAt(m, Eigen::Vector2d(0, 0), s).interferenceFree);
  // Conditions not asked for are NaN.
  EXPECT_TRUE(std::isnan(r.capacityMargin));
}

// The paper's robots at their initial states: statically feasible, and every LP against ALGLIB.
class PaperRobots : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperRobots, InitialStateAgreesWithAlglibAndSvd) {
  const Model m = loadModel(paths::sourceDir() + "/models/" + GetParam());
  PointEvaluator ev(m, {});
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    VecX q = m.qInitial;
    if (trial > 0)
      for (int i = 0; i < m.n; ++i) {
        const double lo = std::max(m.qMin[i], q[i] - 0.3), hi = std::min(m.qMax[i], q[i] + 0.3);
        q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
    PointResult r;
    ev.evaluate(q, r);
    const Data& d = ev.data();
    if (trial == 0) {
      EXPECT_TRUE(r.staticFeasible) << GetParam() << " margin " << r.capacityMargin;
      EXPECT_GT(r.manipulability, 0.0) << GetParam();
    }
    const double alglibMargin = test::alglibCapacityMargin(d.B, d.G, m.aMin, m.aMax);
    EXPECT_NEAR(r.capacityMargin, alglibMargin, 1e-6) << GetParam() << " trial " << trial;
    if (!m.passiveDofs.empty()) {
      MatX LM(m.m, m.passiveDofs.size());
      for (size_t j = 0; j < m.passiveDofs.size(); ++j) LM.col(j) = d.L.col(m.passiveDofs[j]);
      Eigen::JacobiSVD<MatX> svd(LM);
      const auto& sv = svd.singularValues();
      EXPECT_NEAR(r.conditionNumber, sv[0] / sv[sv.size() - 1], 1e-8 * sv[0] / sv[sv.size() - 1]);
      EXPECT_NEAR(r.tensionFactor, test::alglibTensionFactor(LM), 1e-6) << GetParam() << " trial " << trial;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, PaperRobots, ::testing::Values("bmarm.yaml", "spiderarm.yaml", "fastkit_planar.yaml"));

TEST(LinearProgram, RandomProblemsAgreeWithAlglib) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const int nv = 3 + trial % 8, neq = trial % 3, nin = trial % 5;
    LinearProgram lp(nv, neq, nin);
    qp::Problem& p = lp.problem();
    VecX z0(nv);
    for (int i = 0; i < nv; ++i) {
      p.lb[i] = -1 - std::fabs(u(rng));
      p.ub[i] = 1 + std::fabs(u(rng));
      z0[i] = u(rng);
      lp.cost[i] = u(rng);
    }
    for (int r = 0; r < neq; ++r) {
      for (int i = 0; i < nv; ++i) p.Aeq(r, i) = u(rng);
      p.beq[r] = p.Aeq.row(r).dot(z0);
    }
    for (int r = 0; r < nin; ++r) {
      for (int i = 0; i < nv; ++i) p.Ain(r, i) = u(rng);
      p.bin[r] = p.Ain.row(r).dot(z0) + 0.5 * std::fabs(u(rng));
    }
    ASSERT_EQ(lp.solve(), qp::Status::Optimal) << trial;
    const double ours = lp.objective();
    const double theirs = test::alglibLp(lp.cost, p.Aeq.topRows(neq), p.beq.head(neq), p.lb, p.ub, p.Ain.topRows(nin),
                                         p.bin.head(nin));
    EXPECT_NEAR(ours, theirs, 1e-7 * (1 + std::fabs(theirs))) << trial;
    // Feasible to round-off.
    const VecX& z = lp.z();
    EXPECT_LE((p.Aeq.topRows(neq) * z - p.beq.head(neq)).lpNorm<Eigen::Infinity>(), 1e-9);
    for (int i = 0; i < nv; ++i) {
      EXPECT_GE(z[i], p.lb[i] - 1e-9);
      EXPECT_LE(z[i], p.ub[i] + 1e-9);
    }
  }
}

}  // namespace
}  // namespace trispace

namespace trispace {
namespace {

TEST(PointEvaluator, EvaluatesWithoutAllocating) {
  for (const char* name : {"bmarm.yaml", "spiderarm.yaml", "fastkit_planar.yaml"}) {
    const Model m = loadModel(paths::sourceDir() + "/models/" + name);
    WorkspaceSettings s;
    s.wrenches.push_back({m.numLinks(), Vec3(0.1, 0, 0), Vec3(0, 0, -1), Vec3(0, 0.1, 0)});
    PointEvaluator ev(m, s);
    PointResult r;
    VecX q = m.qInitial;
    ev.evaluate(q, r);
    test::AllocationScope scope;
    for (int k = 0; k < 10; ++k) {
      q[k % m.n] += 0.01;
      ev.evaluate(q, r);
    }
    EXPECT_EQ(scope.count(), 0u) << name;
  }
}

}  // namespace
}  // namespace trispace
