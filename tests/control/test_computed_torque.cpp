// The computed-torque baselines: the actuation they return produces the desired acceleration
// (every row of the equations of motion, the unactuated joints' included), the operational law is
// achieved, failures keep the last feasible actuation, a step allocates nothing, and whole runs of
// a shipped experiment track their reference.
#include <gtest/gtest.h>

#include <random>

#include "support/alloc_counter.hpp"
#include "support/random_models.hpp"
#include "trispace/control/computed_torque.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/experiment_io.hpp"
#include "trispace/sim/simulation.hpp"

namespace trispace {
namespace {

Model shipped(const std::string& name) { return loadModelYaml(test::shippedModelPath(name)); }

ControllerSettings baseline(ControllerType type, DistributionMethod method = DistributionMethod::MinTwoNorm) {
  ControllerSettings s;
  s.type = type;
  s.computedTorque.distribution = method;
  return s;
}

// A reference a little away from the pose at q, moving slowly.
Reference nearbyReference(const Model& model, const VecX& q, std::mt19937& rng) {
  Data data(model);
  updateModel(model, data, q, VecX::Zero(model.n));
  Reference ref(model.r);
  ref.x = data.x + test::randomVector(rng, model.r, 0.003);
  ref.xd = test::randomVector(rng, model.r, 0.01);
  ref.xdd = test::randomVector(rng, model.r, 0.05);
  return ref;
}

TEST(ComputedTorque, ControllerTypesAndNames) {
  const Model model = shipped("bmarm");
  for (ControllerType t :
       {ControllerType::TriSpace, ControllerType::ComputedTorqueJoint, ControllerType::ComputedTorqueOperational}) {
    ControllerType back = ControllerType::TriSpace;
    ASSERT_TRUE(parseControllerType(controllerTypeName(t), back));
    EXPECT_EQ(back, t);
    ControllerSettings s;
    s.type = t;
    const auto c = makeController(model, s);
    EXPECT_EQ(dynamic_cast<const ReactiveController*>(c.get()) != nullptr, t == ControllerType::TriSpace);
  }
  ControllerType t;
  EXPECT_FALSE(parseControllerType("pid", t));
  ControllerSettings bad = baseline(ControllerType::ComputedTorqueJoint);
  bad.computedTorque.jointKp = VecX::Ones(model.n + 1);
  EXPECT_THROW(ComputedTorqueController(model, bad), ConfigError);
  // FASTKIT has m + p = n + 1 actuators: no puncture method (BMArm and SpiderArm have n + 2).
  EXPECT_THROW(ComputedTorqueController(shipped("fastkit_planar"),
                                        baseline(ControllerType::ComputedTorqueJoint, DistributionMethod::Puncture)),
               ConfigError);
  EXPECT_NO_THROW(ComputedTorqueController(model, baseline(ControllerType::ComputedTorqueJoint, DistributionMethod::Puncture)));
}

// B a = M qdd_d + C + G on every row, passive joints included, so the model's acceleration under
// the returned actuation is qdd_d; and in operational space J qdd_d = b (the PD law) away from
// singularities.
TEST(ComputedTorque, ActuationProducesTheDesiredAcceleration) {
  std::mt19937 rng(7);
  for (const char* name : {"bmarm", "spiderarm", "fastkit_planar"}) {
    const Model model = shipped(name);
    for (ControllerType type : {ControllerType::ComputedTorqueJoint, ControllerType::ComputedTorqueOperational}) {
      for (DistributionMethod method :
           {DistributionMethod::MinTwoNorm, DistributionMethod::MinOneNorm, DistributionMethod::MinInfinityNorm,
            DistributionMethod::ImprovedClosedForm, DistributionMethod::Puncture}) {
        if (method == DistributionMethod::Puncture && model.m + model.p != model.n + 2) continue;
        ComputedTorqueController c(model, baseline(type, method));
        StepOutput out(model);
        const VecX q = model.qInitial, qdot = VecX::Zero(model.n);
        const Reference ref = nearbyReference(model, q, rng);
        const std::string what = std::string(name) + " " + controllerTypeName(type) + " " + distributionMethodName(method);
        ASSERT_EQ(c.step(q, qdot, ref, VecX::Zero(model.n + 2), 0.01, out), StepStatus::Ok)
            << what << ": " << distributionStatusName(c.distributionStatus());
        Data d(model);
        updateModel(model, d, q, qdot);
        const VecX w = d.M * c.desiredAcceleration() + d.C + d.G;
        EXPECT_LE((d.B * out.a - w).lpNorm<Eigen::Infinity>(), 1e-8 * (1 + w.lpNorm<Eigen::Infinity>())) << what;
        EXPECT_LE((out.qdd - c.desiredAcceleration()).lpNorm<Eigen::Infinity>(),
                  1e-7 * (1 + c.desiredAcceleration().lpNorm<Eigen::Infinity>()))
            << what;
        EXPECT_TRUE(((out.a.array() >= model.aMin.array()) && (out.a.array() <= model.aMax.array())).all()) << what;
        if (type == ControllerType::ComputedTorqueOperational) {
          VecX e(model.r), edot(model.r), b(model.r);
          ControllerSettings s = withSharedDefaults(model, ControllerSettings{});
          operationalPdLaw(model, d, ref, s.kp, s.kd, e, edot, b);
          EXPECT_LE((d.Jtask * c.desiredAcceleration() - b).lpNorm<Eigen::Infinity>(), 1e-6 * (1 + b.norm())) << what;
        }
      }
    }
  }
}

// The joint-space reference starts at the first estimate and follows the operational reference.
TEST(ComputedTorque, JointReferenceFollowsTheOperationalOne) {
  const Model model = shipped("bmarm");
  ComputedTorqueController c(model, baseline(ControllerType::ComputedTorqueJoint));
  StepOutput out(model);
  Data d(model);
  updateModel(model, d, model.qInitial, VecX::Zero(model.n));
  Reference ref(model.r);
  ref.x = d.x;
  ref.x[0] += 0.01;  // a step of 1 cm, held
  for (int k = 0; k < 300; ++k) c.step(model.qInitial, VecX::Zero(model.n), ref, VecX::Zero(model.n + 2), 0.01, out);
  updateModel(model, d, c.jointReference(), VecX::Zero(model.n));
  VecX e(model.r);
  operationalError(model, d, ref.x, e);
  EXPECT_LT(e.norm(), 1e-5);
  c.reset();
  c.step(model.qInitial, VecX::Zero(model.n), ref, VecX::Zero(model.n + 2), 0.01, out);
  EXPECT_LT((c.jointReference() - model.qInitial).norm(), 1e-3);  // started again from the estimate
}

// A wrench beyond the cables' reach: the distribution says so, the last feasible actuation stays.
TEST(ComputedTorque, InfeasibleWrenchKeepsTheLastFeasibleActuation) {
  const Model model = shipped("bmarm");
  for (DistributionMethod method : {DistributionMethod::MinTwoNorm, DistributionMethod::MinOneNorm,
                                    DistributionMethod::ClosedForm, DistributionMethod::ImprovedClosedForm}) {
    ComputedTorqueController c(model, baseline(ControllerType::ComputedTorqueOperational, method));
    StepOutput out(model);
    std::mt19937 rng(3);
    const Reference near = nearbyReference(model, model.qInitial, rng);
    ASSERT_EQ(c.step(model.qInitial, VecX::Zero(model.n), near, VecX::Zero(model.n + 2), 0.01, out), StepStatus::Ok);
    const VecX good = out.a;
    Reference far = near;
    far.xdd.setConstant(1e5);
    EXPECT_EQ(c.step(model.qInitial, VecX::Zero(model.n), far, VecX::Zero(model.n + 2), 0.01, out),
              StepStatus::QpInfeasible)
        << distributionMethodName(method);
    EXPECT_EQ(out.a, good) << distributionMethodName(method);
    Reference nan = near;
    nan.x[0] = std::nan("");
    EXPECT_EQ(c.step(model.qInitial, VecX::Zero(model.n), nan, VecX::Zero(model.n + 2), 0.01, out),
              StepStatus::InvalidInput);
    EXPECT_EQ(out.a, good);
  }
}

TEST(ComputedTorque, StepAllocatesNothing) {
  for (const char* name : {"bmarm", "spiderarm"}) {
    const Model model = shipped(name);
    for (ControllerType type : {ControllerType::ComputedTorqueJoint, ControllerType::ComputedTorqueOperational}) {
      for (DistributionMethod method : {DistributionMethod::MinTwoNorm, DistributionMethod::MinOneNorm,
                                        DistributionMethod::MinInfinityNorm, DistributionMethod::ClosedForm,
                                        DistributionMethod::ImprovedClosedForm, DistributionMethod::Puncture}) {
        ComputedTorqueController c(model, baseline(type, method));
        StepOutput out(model);
        std::mt19937 rng(5);
        const Reference ref = nearbyReference(model, model.qInitial, rng);
        VecX q = model.qInitial;
        const VecX qdot = VecX::Zero(model.n), theta = VecX::Zero(model.n + 2);
        c.step(q, qdot, ref, theta, 0.01, out);
        test::AllocationScope scope;
        for (int k = 0; k < 10; ++k) {
          q[k % model.n] += 1e-3;
          c.step(q, qdot, ref, theta, 0.01, out);
        }
        EXPECT_EQ(scope.count(), 0u) << name << " " << controllerTypeName(type) << " " << distributionMethodName(method);
      }
    }
  }
}

// Whole runs through the same runner, plant and sensing as the tri-space controller: Table I's
// first BMArm star, every step solved, the error within a centimetre.
TEST(ComputedTorque, ShippedExperimentRunsAndTracks) {
  for (const char* type : {"computed_torque_joint", "computed_torque_operational"}) {
    const Experiment ex = loadExperiment(paths::sourceDir() + "/experiments/bmarm_star_row1.yaml",
                                             {std::string("control.type=") + type});
    Simulation sim = ex.makeSimulation();
    const RunResult r = sim.run(ex.theta0, ex.seed, false);
    EXPECT_TRUE(r.success) << type << ": " << r.failureReason;
    EXPECT_EQ(r.metrics.qpFailures, 0) << type;
    EXPECT_LT(r.metrics.rmse.norm(), 0.01) << type;
    EXPECT_GT(r.metrics.avgCableForceNorm, 0.0) << type;
  }
}

// Gains too stiff to integrate the joint reference over a whole period (the hardware helix's kd 282
// and kp 20000 at 100 Hz: kd Ts = 2.8, where semi-implicit Euler diverges): the inverse
// kinematics substeps, and the run tracks. Before the substeps it failed at 0.07 s.
TEST(ComputedTorque, JointReferenceStaysStableWithStiffGains) {
  const Experiment ex = loadExperiment(paths::sourceDir() + "/experiments/hardware/bmarm_helix.yaml",
                                       {"control.type=computed_torque_joint", "duration=2"});
  Simulation sim = ex.makeSimulation();
  const RunResult r = sim.run(ex.theta0, ex.seed, false);
  EXPECT_TRUE(r.success) << r.failureReason;
  EXPECT_EQ(r.metrics.qpFailures, 0);
  EXPECT_LT(r.metrics.rmse.norm(), 0.005);
}

}  // namespace
}  // namespace trispace
