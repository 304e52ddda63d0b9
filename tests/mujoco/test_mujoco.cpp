// Our kinematics and dynamics against MuJoCo, an independent engine, through export-mjcf: for the
// shipped robots and random models with every joint type, the exported MJCF loaded by MuJoCo
// gives the same M, C + G, cable lengths l, cable Jacobian L, operational points, orientations
// and Jacobians, Jtaskdot qdot, B a, and forward dynamics (as the residual of MuJoCo's equations of motion), at
// 24 random states each. MuJoCo's qpos/qvel hold our
// q/qdot permuted into its depth-first body order (MjcfLayout::mujocoDof), checked by joint name.
//
// "Same" means, per quantity and state, ||ours - mujoco|| <= 1e-9 * max(||mujoco||, 1e-12)
// (2-norm for vectors, Frobenius for matrices). Every state's worst relative difference per
// quantity is printed, so the margin is visible, not just the pass.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "support/files_and_cli.hpp"
#include "support/random_models.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/mjcf.hpp"
#include "trispace/io/urdf.hpp"
#include "trispace/model/spatial.hpp"

namespace trispace {
namespace {

constexpr double kRelTol = 1e-9;
constexpr double kTiny = 1e-12;
constexpr int kStates = 24;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles MJCF text with MuJoCo (through its in-memory file system); null plus the error on failure.
MjModelPtr compileMjcf(const std::string& xml, std::string& error) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* file = "exported.xml";
  if (mj_makeEmptyFileVFS(&vfs, file, static_cast<int>(xml.size())) != 0) {
    error = "cannot create the in-memory file";
    return nullptr;
  }
  const int index = mj_findFileVFS(&vfs, file);
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[index]));
  char message[1000] = "";
  MjModelPtr m(mj_loadXML(file, &vfs, message, sizeof(message)));
  mj_deleteVFS(&vfs);
  error = message;
  return m;
}

int idOf(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) ADD_FAILURE() << "MuJoCo has no object named '" << name << "'";
  return id;
}

// A copy of a model built afresh (finalize() again), so tests can change its description.
Model rebuilt(const Model& model) {
  Model copy;
  copy.name = model.name;
  copy.gravity = model.gravity;
  copy.links = model.links;
  copy.cables = model.cables;
  copy.opSpaces = model.opSpaces;
  return copy;
}

// Principal moments of a rigid body satisfy the triangle inequality (A + B >= C); any positive
// definite matrix need not. MuJoCo rejects those that do not, with balanceinertia off.
bool physicalInertia(const Mat3& inertia) {
  const Vec3 e = Eigen::SelfAdjointEigenSolver<Mat3>(inertia).eigenvalues();
  return e[0] + e[1] >= e[2] * (1.0 + 1e-9);
}

// Worst relative difference per quantity over all states of one model.
class Comparison {
 public:
  explicit Comparison(std::string model) : model_(std::move(model)) {}

  void check(const std::string& quantity, const MatX& ours, const MatX& mujoco, int state) {
    ASSERT_EQ(ours.rows(), mujoco.rows()) << quantity;
    ASSERT_EQ(ours.cols(), mujoco.cols()) << quantity;
    const double rel = (ours - mujoco).norm() / std::max(mujoco.norm(), kTiny);
    worst_[quantity] = std::max(worst_[quantity], rel);
    EXPECT_LE(rel, kRelTol) << model_ << ", state " << state << ", " << quantity << ": relative difference " << rel
                            << "\nours =\n" << ours << "\nMuJoCo =\n" << mujoco;
  }

  // A difference already reduced to a norm, relative to the given scale.
  void checkRatio(const std::string& quantity, double difference, double scale, int state) {
    const double rel = difference / std::max(scale, kTiny);
    worst_[quantity] = std::max(worst_[quantity], rel);
    EXPECT_LE(rel, kRelTol) << model_ << ", state " << state << ", " << quantity << ": relative difference " << rel;
  }

  // Recorded and printed but not checked.
  void note(const std::string& quantity, const MatX& ours, const MatX& mujoco) {
    worst_[quantity] = std::max(worst_[quantity], (ours - mujoco).norm() / std::max(mujoco.norm(), kTiny));
  }

  void print() const {
    std::ostringstream s;
    s << "[ mujoco   ] " << std::left << std::setw(26) << model_ << " max rel. diff:";
    for (const auto& [quantity, rel] : worst_) s << "  " << quantity << " " << std::setprecision(2) << rel;
    std::cout << s.str() << "\n";
  }

 private:
  std::string model_;
  std::map<std::string, double> worst_;
};

// Checks that MuJoCo compiled the model as we described it: the dof order of mjcfLayout, axes,
// bodies at the joint locations, our masses and inertias untouched, nothing passive.
void checkCompiledModel(const Model& model, const MjcfLayout& layout, const mjModel* m, const std::string& label) {
  ASSERT_EQ(m->nv, model.n) << label;
  ASSERT_EQ(m->nq, model.n) << label;
  ASSERT_EQ(m->ntendon, model.m) << label;
  ASSERT_EQ(m->nu, model.m + model.p) << label;
  EXPECT_EQ(m->opt.jacobian, mjJAC_DENSE) << label << ": ten_J is dense only with jacobian=\"dense\"";
  for (int d = 0; d < 3; ++d) EXPECT_EQ(m->opt.gravity[d], model.gravity[d]) << label;
  for (int i = 0; i < model.n; ++i) {
    const int j = idOf(m, mjOBJ_JOINT, layout.joints[i]);
    ASSERT_GE(j, 0);
    EXPECT_EQ(m->jnt_qposadr[j], layout.mujocoDof[i]) << label << ": joint " << layout.joints[i];
    EXPECT_EQ(m->jnt_dofadr[j], layout.mujocoDof[i]) << label << ": joint " << layout.joints[i];
    const DofPrimitive prim = model.dofPrimitive[i];
    EXPECT_EQ(m->jnt_type[j], prim.revolute ? mjJNT_HINGE : mjJNT_SLIDE) << label;
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(m->jnt_axis[3 * j + d], prim.direction[d], 1e-12) << label;
    EXPECT_EQ(m->jnt_bodyid[j], idOf(m, mjOBJ_BODY, layout.bodies[model.dofLink[i]])) << label;
    EXPECT_EQ(m->jnt_limited[j], 0) << label;
    EXPECT_EQ(m->jnt_stiffness[j], 0.0) << label;
    EXPECT_EQ(m->qpos0[m->jnt_qposadr[j]], 0.0) << label;
    const int dof = m->jnt_dofadr[j];
    EXPECT_EQ(m->dof_armature[dof], 0.0) << label;
    EXPECT_EQ(m->dof_damping[dof], 0.0) << label;
    EXPECT_EQ(m->dof_frictionloss[dof], 0.0) << label;
  }
  for (int k = 0; k < model.numLinks(); ++k) {
    const Link& link = model.links[k];
    const int b = idOf(m, mjOBJ_BODY, layout.bodies[k]);
    ASSERT_GE(b, 0);
    EXPECT_EQ(m->body_parentid[b], link.parent == 0 ? 0 : idOf(m, mjOBJ_BODY, layout.bodies[link.parent - 1])) << label;
    EXPECT_EQ(m->body_mass[b], link.mass) << label << ": MuJoCo changed the mass of " << link.name;
    const Eigen::Map<const Vec3> pos(m->body_pos + 3 * b), ipos(m->body_ipos + 3 * b), inertia(m->body_inertia + 3 * b);
    EXPECT_EQ(pos, link.joint.location) << label;
    EXPECT_EQ(Eigen::Map<const Eigen::Vector4d>(m->body_quat + 4 * b), Eigen::Vector4d(1, 0, 0, 0)) << label;
    EXPECT_LE((ipos - link.com).norm(), 1e-15 * (1.0 + link.com.norm())) << label;
    // MuJoCo keeps the principal frame (iquat) and moments; turned back they must be our inertia.
    const double* q = m->body_iquat + 4 * b;
    const Mat3 rot = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    const Mat3 back = rot * inertia.asDiagonal() * rot.transpose();
    EXPECT_LE((back - link.inertia).norm(), 1e-12 * link.inertia.norm())
        << label << ": MuJoCo changed the inertia of " << link.name << "\nours =\n" << link.inertia << "\nMuJoCo =\n" << back;
  }
  for (int c = 0; c < model.m; ++c) {
    const int t = idOf(m, mjOBJ_TENDON, layout.tendons[c]);
    ASSERT_GE(t, 0);
    EXPECT_EQ(m->tendon_stiffness[t], 0.0) << label;
    EXPECT_EQ(m->tendon_damping[t], 0.0) << label;
  }
  // Actuators are in the order of a, so ctrl = a.
  for (int u = 0; u < model.m + model.p; ++u) EXPECT_EQ(idOf(m, mjOBJ_ACTUATOR, layout.actuators[u]), u) << label;
}

// The comparison at kStates random states (within the joint limits, velocities in [-2, 2]).
void compareWithMujoco(const Model& model, const std::string& label, std::mt19937& rng) {
  const std::string xml = modelToMjcf(model);
  std::string error;
  const MjModelPtr m = compileMjcf(xml, error);
  ASSERT_TRUE(m) << label << ": MuJoCo rejected the exported model: " << error << "\n" << xml;
  const MjcfLayout layout = mjcfLayout(model);
  checkCompiledModel(model, layout, m.get(), label);
  if (::testing::Test::HasFatalFailure()) return;

  const MjDataPtr d(mj_makeData(m.get()));
  Data data(model);
  Comparison cmp(label);
  const int n = model.n;
  const auto& P = layout.mujocoDof;
  std::vector<mjtNum> fullM(n * n);
  MatX jacp(3, n), jacr(3, n);
  Eigen::Matrix<mjtNum, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, n), jr(3, n);

  for (int state = 0; state < kStates; ++state) {
    const VecX q = test::randomState(rng, model);
    const VecX qdot = test::randomVector(rng, n, 2.0);
    VecX a(model.m + model.p);
    for (int u = 0; u < a.size(); ++u)
      a[u] = model.aMin[u] + (model.aMax[u] - model.aMin[u]) * std::uniform_real_distribution<double>(0, 1)(rng);
    mj_resetData(m.get(), d.get());
    for (int i = 0; i < n; ++i) {
      d->qpos[P[i]] = q[i];
      d->qvel[P[i]] = qdot[i];
    }
    for (int u = 0; u < a.size(); ++u) d->ctrl[u] = a[u];
    mj_forward(m.get(), d.get());
    updateModel(model, data, q, qdot);
    VecX qdd(n);
    forwardDynamics(model, data, a, qdd);

    // MuJoCo's quantities, permuted into our dof order.
    mj_fullM(m.get(), fullM.data(), d->qM);
    MatX M(n, n), L(model.m, n);
    VecX bias(n), qfrcActuator(n), qacc(n), l(model.m);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) M(i, j) = fullM[P[i] * n + P[j]];
      bias[i] = d->qfrc_bias[P[i]];
      qfrcActuator[i] = d->qfrc_actuator[P[i]];
      qacc[i] = d->qacc[P[i]];
    }
    for (int c = 0; c < model.m; ++c) {
      const int t = mj_name2id(m.get(), mjOBJ_TENDON, layout.tendons[c].c_str());
      l[c] = d->ten_length[t];
      for (int i = 0; i < n; ++i) L(c, i) = d->ten_J[t * n + P[i]];  // dense, ntendon x nv, row-major
    }
    cmp.check("M", data.M, M, state);
    cmp.check("C+G", data.C + data.G, bias, state);
    if (model.m > 0) {
      cmp.check("l", data.l, l, state);
      cmp.check("L", data.L, L, state);
    }
    cmp.check("Ba", data.B * a, qfrcActuator, state);
    // qdd = M^-1 (B a - C - G) carries M's condition number (large in random trees), so our qdd
    // is checked by how well it solves MuJoCo's equations of motion (normwise backward error),
    // and its difference to MuJoCo's qacc is only recorded.
    const VecX mujocoForces = qfrcActuator - bias;
    cmp.checkRatio("EoM residual", (M * qdd - mujocoForces).norm(), M.norm() * qdd.norm() + mujocoForces.norm(), state);
    cmp.note("qdd (not checked)", qdd, qacc);

    // Operational space: positions from site_xpos, Euler angles from site_xmat, Jtask from mj_jacSite.
    VecX x(model.r);
    MatX Jtask(model.r, n);
    for (size_t s = 0; s < model.opSpaces.size(); ++s) {
      const OperationalSpace& op = model.opSpaces[s];
      const int site = mj_name2id(m.get(), mjOBJ_SITE, layout.opSites[s].c_str());
      mj_jacSite(m.get(), d.get(), jp.data(), jr.data(), site);
      for (int i = 0; i < n; ++i) {
        jacp.col(i) = jp.col(P[i]);
        jacr.col(i) = jr.col(P[i]);
      }
      const Eigen::Map<const Vec3> xpos(d->site_xpos + 3 * site);
      const Mat3 xmat = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
      int row = model.opRowStart[s];
      if (op.kind != OpSpaceKind::Orientation) {
        for (int axis = 0; axis < 3; ++axis) {
          if (!op.axes[axis]) continue;
          x[row] = xpos[axis];
          Jtask.row(row++) = jacp.row(axis);
        }
      }
      if (op.kind != OpSpaceKind::Position) {
        // Euler angles jump by 2 pi at their branch cuts, so compare the rotations they describe.
        cmp.check("R", data.R[op.link - 1], xmat, state);
        cmp.check("R(x)", eulerXYZToRotation(data.x.segment<3>(row)), xmat, state);
        x.segment<3>(row) = data.x.segment<3>(row);
        Jtask.middleRows<3>(row) = jacr;
      }
    }
    if (model.r > 0) {
      cmp.check("x", data.x, x, state);  // positions; orientation rows checked as R(x)
      cmp.check("Jtask", data.Jtask, Jtask, state);
    }

    // Jtaskdot qdot: the sites' classical accelerations at qdd = 0. MuJoCo's accelerations
    // (mj_rnePostConstraint) start from the world accelerating by -g, so g is added back.
    if (model.r > 0) {
      mju_zero(d->qacc, m->nv);
      mj_rnePostConstraint(m.get(), d.get());
      VecX bias(model.r);
      mjtNum acc[6];
      for (size_t s = 0; s < model.opSpaces.size(); ++s) {
        const OperationalSpace& op = model.opSpaces[s];
        mj_objectAcceleration(m.get(), d.get(), mjOBJ_SITE, mj_name2id(m.get(), mjOBJ_SITE, layout.opSites[s].c_str()),
                              acc, 0);
        int row = model.opRowStart[s];
        if (op.kind != OpSpaceKind::Orientation)
          for (int axis = 0; axis < 3; ++axis)
            if (op.axes[axis]) bias[row++] = acc[3 + axis] + model.gravity[axis];
        if (op.kind != OpSpaceKind::Position)
          for (int axis = 0; axis < 3; ++axis) bias[row++] = acc[axis];
      }
      cmp.check("Jtaskdot qdot", data.Jtaskdot_qdot, bias, state);
    }
  }
  cmp.print();
}

TEST(MujocoCheck, ShippedRobots) {
  std::mt19937 rng(7);
  for (const auto& name : test::shippedModels()) {
    const Model model = loadModelYaml(test::shippedModelPath(name));
    for (const Link& link : model.links)
      EXPECT_TRUE(physicalInertia(link.inertia)) << name << ": link " << link.name
                                                 << " has an inertia no rigid body has; MuJoCo will reject it";
    compareWithMujoco(model, name, rng);
  }
}

TEST(MujocoCheck, GeneratedChains) {
  std::mt19937 rng(8);
  for (const auto& name : test::generatedModels()) {
    const Model model = loadModelYaml(test::shippedModelPath(name));
    for (const Link& link : model.links) EXPECT_TRUE(physicalInertia(link.inertia)) << name;
    compareWithMujoco(model, name, rng);
  }
}

// Robots that come in as URDF (issue 31): the BMArm written by hand as a ROS user would
// (tests/fixtures/urdf: rotated joint frames, a fixed tool link, its own cable sidecar), and every
// shipped robot exported to URDF and read back, against MuJoCo as our own models are.
TEST(MujocoCheck, UrdfImportedRobots) {
  if (!urdfReaderAvailable()) GTEST_SKIP() << "built without liburdfdom (Debian: liburdfdom-dev)";
  std::mt19937 rng(9);
  const std::string fixtures = paths::sourceDir() + "/tests/fixtures/urdf";
  compareWithMujoco(loadUrdfModel(fixtures + "/bmarm.urdf", fixtures + "/bmarm.cables.yaml"), "bmarm (hand URDF)", rng);
  for (const auto& name : test::shippedModels()) {
    const std::string dir = test::scratchDir("mujoco_urdf_" + name);
    const UrdfFiles files = modelToUrdf(loadModelYaml(test::shippedModelPath(name)), "robot.cables.yaml");
    test::writeFile(dir + "/robot.urdf", files.urdf);
    test::writeFile(dir + "/robot.cables.yaml", files.sidecar);
    compareWithMujoco(loadUrdfModel(dir + "/robot.urdf", dir + "/robot.cables.yaml"), name + " (via URDF)", rng);
  }
}

TEST(MujocoCheck, RandomModelsWithEveryJointType) {
  std::mt19937 rng(11);
  int permuted = 0;
  auto run = [&](const Model& model, const std::string& label) {
    for (const Link& link : model.links) EXPECT_TRUE(physicalInertia(link.inertia)) << label;
    const auto dofs = mjcfLayout(model).mujocoDof;
    for (int i = 0; i < model.n; ++i) permuted += dofs[i] != i;
    compareWithMujoco(model, label, rng);
  };
  for (int type = 0; type < kJointTypeCount; ++type)
    run(test::randomModel(rng, 3, type), std::string("random ") + jointTypeName(static_cast<JointType>(type)));
  for (int i = 0; i < 6; ++i) run(test::randomModel(rng, 6), "random tree " + std::to_string(i));
  std::cout << "[ mujoco   ] " << permuted << " dofs sit elsewhere in MuJoCo's qpos\n";
  // Some trees must have a link order that is not MuJoCo's depth-first body order, or the dof
  // permutation would go untested.
  EXPECT_GT(permuted, 0);
}

// MuJoCo must not quietly fix an inertia (balanceinertia off): one that no rigid body has fails
// to load, saying why.
TEST(MujocoCheck, NonPhysicalInertiaIsRejectedNotBalanced) {
  Model model = rebuilt(loadModelYaml(test::shippedModelPath("bmarm")));
  model.links[1].inertia = Vec3(1.0, 0.1, 0.1).asDiagonal();  // 0.1 + 0.1 < 1
  model.finalize();
  std::string error;
  const MjModelPtr m = compileMjcf(modelToMjcf(model), error);
  EXPECT_FALSE(m);
  EXPECT_NE(error.find("inertia"), std::string::npos) << error;
}

// Names that MuJoCo or XML would choke on, and the same name for a link, a cable and an
// operational space, still give a model with every element where the layout says.
TEST(MujocoCheck, NamesAreSanitisedAndUnique) {
  std::mt19937 rng(5);
  Model model = rebuilt(test::randomModel(rng, 3, 11));
  model.name = "odd <\"&'> model";
  model.links[0].name = "world";
  model.links[1].name = "a b<c>";
  model.links[2].name = "a_b_c_";
  model.cables[0].name = "world";
  model.cables[1].name = "a b<c>";
  model.opSpaces[0].name = "";
  model.opSpaces[1].name = "world";
  model.finalize();
  const MjcfLayout layout = mjcfLayout(model);
  std::set<std::string> names;
  for (const auto* group : {&layout.bodies, &layout.joints, &layout.tendons, &layout.opSites, &layout.actuators})
    for (const auto& name : *group) EXPECT_TRUE(names.insert(name).second) << "duplicate " << name;
  for (const auto& sites : layout.attachmentSites)
    for (const auto& name : sites) EXPECT_TRUE(names.insert(name).second) << "duplicate " << name;
  for (const auto& name : names) {
    EXPECT_NE(name, "world");
    EXPECT_EQ(name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-"),
              std::string::npos)
        << name;
  }
  compareWithMujoco(model, "odd names", rng);
}

TEST(MujocoCheck, JointLimitsOnlyWhenAsked) {
  const Model model = loadModelYaml(test::shippedModelPath("spiderarm"));
  const MjcfLayout layout = mjcfLayout(model);
  MjcfOptions options;
  options.enforceJointLimits = true;
  std::string error;
  const MjModelPtr m = compileMjcf(modelToMjcf(model, options), error);
  ASSERT_TRUE(m) << error;
  for (int i = 0; i < model.n; ++i) {
    const int j = idOf(m.get(), mjOBJ_JOINT, layout.joints[i]);
    EXPECT_EQ(m->jnt_limited[j], 1);
    EXPECT_EQ(m->jnt_range[2 * j], model.qMin[i]);
    EXPECT_EQ(m->jnt_range[2 * j + 1], model.qMax[i]);
  }
  for (int u = 0; u < model.m + model.p; ++u) {
    EXPECT_EQ(m->actuator_ctrllimited[u], 1);
    EXPECT_EQ(m->actuator_ctrlrange[2 * u], model.aMin[u]);
    EXPECT_EQ(m->actuator_ctrlrange[2 * u + 1], model.aMax[u]);
  }
}

// MuJoCo rejects a range whose ends are equal; such bounds are written as not limited, and the
// model still loads.
TEST(MujocoCheck, EqualBoundsAreWrittenUnlimited) {
  Model model = rebuilt(loadModelYaml(test::shippedModelPath("fastkit_planar")));
  model.cables[0].fMax = model.cables[0].fMin;
  model.links[1].joint.qMin = model.links[1].joint.qMax;
  model.links[1].joint.effortMin = model.links[1].joint.effortMax;
  model.finalize();
  MjcfOptions options;
  options.enforceJointLimits = true;
  std::string error;
  const MjModelPtr m = compileMjcf(modelToMjcf(model, options), error);
  ASSERT_TRUE(m) << error;
  const MjcfLayout layout = mjcfLayout(model);
  EXPECT_EQ(m->actuator_ctrllimited[0], 0);
  EXPECT_EQ(m->actuator_ctrllimited[model.m + 3], 0);  // mobile_base_2's effort
  EXPECT_EQ(m->jnt_limited[idOf(m.get(), mjOBJ_JOINT, layout.joints[3])], 0);
  EXPECT_EQ(m->jnt_limited[idOf(m.get(), mjOBJ_JOINT, layout.joints[0])], 1);
}

TEST(MujocoCheck, CliWritesTheSameModel) {
  const std::string path = (std::filesystem::temp_directory_path() / "trispace_export_mjcf_test.xml").string();
  const std::string modelPath = test::shippedModelPath("fastkit_planar");
  const std::string command = std::string(TRISPACE_CLI) + " export-mjcf " + modelPath + " -o " + path;
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_EQ(text.str(), modelToMjcf(loadModelYaml(modelPath)));
  char message[1000] = "";
  const MjModelPtr m(mj_loadXML(path.c_str(), nullptr, message, sizeof(message)));
  EXPECT_TRUE(m) << message;
  std::filesystem::remove(path);
  const std::string bad = std::string(TRISPACE_CLI) + " export-mjcf " + modelPath + " --integrator Verlet > /dev/null 2>&1";
  EXPECT_NE(std::system(bad.c_str()), 0);
}

}  // namespace
}  // namespace trispace
