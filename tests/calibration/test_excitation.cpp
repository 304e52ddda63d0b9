// Excitation trajectories (docs/calibration.md, "Excitation trajectory"; docs/trajectories.md,
// "Joint Fourier series"): the series and its operational map, the design, the shipped trajectory
// against the limits on a fine grid, and its run on the hardware-like robot against the helix's.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>

#include "logged_run.hpp"
#include "support/files_and_cli.hpp"
#include "trispace/calibration/identification.hpp"
#include "trispace/control/tension_distribution.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/excitation_io.hpp"
#include "trispace/io/experiment_io.hpp"
#include "trispace/io/identification_io.hpp"
#include "trispace/io/model_io.hpp"
#include "trispace/kinematics/kinematics.hpp"
#include "trispace/learning/excitation.hpp"
#include "trispace/robots/sim/physics.hpp"

using namespace trispace;
using namespace trispace::test;

namespace {

const std::string kHelix = "/experiments/calibration/bmarm_identification.yaml";
const std::string kExcitation = "/experiments/calibration/bmarm_excitation.yaml";

FourierCoefficients someSeries(int n, int H, double period) {
  FourierCoefficients c;
  c.period = period;
  c.a = MatX::Zero(n, H);
  c.b = MatX::Zero(n, H);
  for (int j = 0; j < n; ++j)
    for (int l = 1; l < H; ++l) {
      c.a(j, l) = 0.1 * std::sin(1.0 + j + 3.0 * l);
      c.b(j, l) = 0.1 * std::cos(2.0 + 2.0 * j + l);
    }
  fourierRestAtStart(c, VecX::LinSpaced(n, 0.1, -0.2));
  return c;
}

}  // namespace

// The series' derivatives against central differences, its periodicity, its start at rest at
// the asked start, its hold outside [0, T], and the refusal of a series that starts moving.
TEST(Excitation, FourierSeriesIsPeriodicSmoothAndStartsAtRest) {
  const JointFourier f(someSeries(4, 4, 2.0), 2);
  EXPECT_DOUBLE_EQ(f.duration(), 4.0);
  VecX q(4), qd(4), qdd(4), qp(4), qm(4), vp(4), vm(4), dummy(4);
  f.evaluate(0.0, q, qd, qdd);
  EXPECT_LT((q - VecX::LinSpaced(4, 0.1, -0.2)).norm(), 1e-14);
  EXPECT_LT(qd.norm(), 1e-14);
  EXPECT_LT(qdd.norm(), 1e-14);
  const double h = 1e-5;
  for (double t : {0.3, 1.1, 1.7}) {
    f.evaluate(t, q, qd, qdd);
    f.evaluate(t + h, qp, vp, dummy);
    f.evaluate(t - h, qm, vm, dummy);
    EXPECT_LT((qd - (qp - qm) / (2 * h)).norm(), 1e-8) << t;
    EXPECT_LT((qdd - (vp - vm) / (2 * h)).norm(), 1e-7) << t;
    EXPECT_GT(qd.norm(), 1e-3) << "it moves";
    f.evaluate(t + 2.0, qp, vp, dummy);  // a period later
    EXPECT_LT((qp - q).norm() + (vp - qd).norm(), 1e-12) << t;
  }
  f.evaluate(5.0, q, qd, qdd);
  f.evaluate(4.0, qp, vp, dummy);
  EXPECT_LT((q - qp).norm() + qd.norm() + qdd.norm(), 1e-12);
  FourierCoefficients moving = someSeries(4, 4, 2.0);
  moving.a(2, 3) += 0.01;
  EXPECT_THROW(JointFourier(moving, 1), ConfigError);
}

// Off the knots, the operational reference is the forward kinematics of the joint path (x, J qd,
// J qdd + Jdot qd) to the spline's interpolation error.
TEST(Excitation, OperationalReferenceIsTheForwardKinematicsOfTheJointPath) {
  const Model model = loadModel(paths::sourceDir() + "/models/bmarm.yaml");
  FourierCoefficients c = someSeries(model.n, 4, 5.0);
  fourierRestAtStart(c, model.qInitial);
  const JointFourier joint(c, 1);
  const QuinticSpline ref = operationalReference(model, joint, 0.01);
  Data data(model);
  VecX q(model.n), qd(model.n), qdd(model.n), x(model.r), xd(model.r), xdd(model.r);
  double ex = 0, exd = 0, exdd = 0;
  for (double t = 0.0037; t < 5.0; t += 0.0731) {
    joint.evaluate(t, q, qd, qdd);
    ref.evaluate(t, x, xd, xdd);
    linkPoses(model, data, q);
    linkVelocities(model, data, qd);
    operationalPose(model, data);
    operationalJacobian(model, data);
    operationalBias(model, data);
    ex = std::max(ex, (x - data.x).norm());
    exd = std::max(exd, (xd - data.J * qd).norm());
    exdd = std::max(exdd, (xdd - data.J * qdd - data.Jdot_qdot).norm());
  }
  EXPECT_LT(ex, 1e-9);
  EXPECT_LT(exd, 1e-7);
  EXPECT_LT(exdd, 1e-5);
  EXPECT_GT(ref.duration(), 4.99);
}

// The design is deterministic with a seed, and lowers the condition number from its start.
TEST(Excitation, DesignIsDeterministicAndLowersTheCondition) {
  const Model model = loadModel(paths::sourceDir() + "/models/bmarm.yaml");
  ExcitationSettings s;
  s.harmonics = 3;
  s.samples = 40;
  s.period = 5.0;
  s.search.iterations = 3;
  s.start = VecX::Zero(model.n);
  s.start << 0.18, 0, 0, -0.45;
  const ExcitationResult a = designExcitation(model, s), b = designExcitation(model, s);
  EXPECT_EQ(a.coefficients.a, b.coefficients.a);
  EXPECT_EQ(a.coefficients.b, b.coefficients.b);
  EXPECT_LT(a.condition, 0.9 * a.initialCondition);
  EXPECT_GT(a.rank, 0);
  EXPECT_TRUE(a.feasible);
  s.seed = 2;
  EXPECT_NE(designExcitation(model, s).coefficients.a, a.coefficients.a);
}

// The shipped excitation (trispace excite on the identification experiment) within the limits,
// checked here on a 1 ms grid, apart from the design's own cost: the joint limits of the model,
// the speed limit it was designed for (1.5 rad/s), and tensions in the model's [f_min, f_max]
// for the model's dynamics at every sample (the exact 2-norm distribution; the design used the
// infinity-norm one, with a margin, on a grid of 100 samples).
TEST(Excitation, ShippedTrajectoryStaysWithinTheLimitsOnAFineGrid) {
  const JointFourier joint = loadJointFourier(paths::sourceDir() + kExcitation);
  const Experiment ex = loadExperiment(paths::sourceDir() + kExcitation);
  const Model& model = *ex.model;
  auto dist = makeTensionDistribution(DistributionMethod::MinTwoNorm, model);
  Data data(model);
  VecX q(model.n), qd(model.n), qdd(model.n), a(model.m + model.p);
  double jointExcess = -1e9, speed = 0.0, fmin = 1e9, fmax = -1e9;
  int infeasible = 0, samples = 0;
  for (double t = 0.0; t <= joint.duration(); t += 1e-3, ++samples) {
    joint.evaluate(t, q, qd, qdd);
    for (int j = 0; j < model.n; ++j) {
      jointExcess = std::max({jointExcess, q[j] - model.qMax[j], model.qMin[j] - q[j]});
      speed = std::max(speed, std::abs(qd[j]));
    }
    updateDynamics(model, data, q, qd);
    const VecX tau = data.M * qdd + data.C + data.G;
    if (dist->solve(data.B, tau, a) != DistributionStatus::Optimal) {
      ++infeasible;
      continue;
    }
    EXPECT_LT((data.B * a - tau).norm(), 1e-6 * std::max(1.0, tau.norm()));
    fmin = std::min(fmin, a.head(model.m).minCoeff());
    fmax = std::max(fmax, a.head(model.m).maxCoeff());
  }
  std::cout << samples << " samples: largest joint excess " << jointExcess << " rad, largest speed " << speed
            << " rad/s, tensions in [" << fmin << ", " << fmax << "] N, infeasible " << infeasible << "\n";
  EXPECT_LT(jointExcess, 0.0);
  EXPECT_LE(speed, 1.5 + 1e-9);
  EXPECT_EQ(infeasible, 0);
  EXPECT_GE(fmin, model.fMin.minCoeff() - 1e-6);
  EXPECT_LE(fmax, model.fMax.maxCoeff() + 1e-6);
  // The experiment starts where the series does.
  joint.evaluate(0.0, q, qd, qdd);
  EXPECT_LT((ex.run.q0 - q).norm(), 1e-12);
  // It moves: a constant trajectory would pass every limit.
  EXPECT_GT(speed, 0.1);
}

namespace {

struct IdentifiedRun {
  Experiment ex;
  IdentificationSamples samples;
  IdentificationResult result;
  double condition = 0.0;  // of the samples identification sees (qest and its derivatives)
};

IdentifiedRun runAndIdentify(const std::string& experiment, const std::string& folder, int rank) {
  IdentifiedRun out{loadExperiment(paths::sourceDir() + experiment), {}, {}, 0.0};
  const std::string log = runLogged(out.ex, folder);
  IdentificationSettings st;
  st.tensionDelay = out.ex.robot.sensors.loadCellAverage;  // the load cells' averaging (docs/calibration.md)
  out.samples = readIdentificationLogs({log}, *out.ex.model, st, 0);
  out.condition = regressorCondition(*out.ex.model, out.samples.q, out.samples.qdot, out.samples.qdd, rank);
  out.result = identifyInertia(*out.ex.model, out.samples, st);
  return out;
}

}  // namespace

// The excitation run (the shipped trajectory on the hardware-like robot, as
// bmarm_identification.yaml's helix: the same robot, sensors and duration) against the helix: the
// regressor of what identification sees (qest and its Savitzky-Golay derivatives) is better
// conditioned. Measured 2026-12-21: helix 2479, excitation 1365 (factor 1.82, 1.81-1.93 over
// the robot's seeds 1-4; 740 along the series itself: the controller does not track the twist, a
// null-space motion); the bound is a factor 1.5. The identified combinations are printed against the robot's truth
// (docs/calibration.md has them); not checked: the run recovers them no better than the helix.
TEST(Excitation, RunIsBetterConditionedThanTheHelix) {
  const Model model = loadModel(paths::sourceDir() + "/models/bmarm.yaml");
  const int rank = structuralRank(model);
  const IdentifiedRun helix = runAndIdentify(kHelix, "excitation_helix", rank);
  const IdentifiedRun exc = runAndIdentify(kExcitation, "excitation_run", rank);
  std::cout << "structural rank " << rank << "; condition number: helix " << helix.condition << ", excitation "
            << exc.condition << " (factor " << helix.condition / exc.condition << ")\n";
  EXPECT_LT(exc.condition * 1.5, helix.condition);
  // identify reports the same number for its run.
  EXPECT_NEAR(exc.result.condition, exc.condition, 1e-9 * exc.condition);
  EXPECT_EQ(exc.result.structuralRank, rank);
  for (const IdentifiedRun* r : {&helix, &exc}) {
    const Model truth = robotTruthModel(*r->ex.model, r->ex.plant, r->ex.robot.mismatch);
    const VecX t = baseValues(r->result, inertialParameters(truth));
    const VecX prior = baseValues(r->result, inertialParameters(*r->ex.model));
    for (size_t i = 0; i < r->result.base.size(); ++i) {
      const BaseParameter& b = r->result.base[i];
      const Eigen::Index k = static_cast<Eigen::Index>(i);
      std::cout << (r == &helix ? "helix" : "excitation") << " base " << i << ": singular value " << b.singularValue
                << ", truth " << t[k] << ", prior " << prior[k] << ", estimate " << b.estimate << " +- " << b.sigma
                << " (" << (b.estimate - t[k]) / b.sigma << " sigma, " << 100.0 * (b.estimate - t[k]) / t[k]
                << " %)\n";
    }
    std::cout << "variance factor " << r->result.varianceFactor << ", " << r->result.base.size() << " identified\n";
  }
}

// Bad input in the trajectory section: an unknown key, a matrix of the wrong shape, a series
// that does not start at rest; each named with the file, its line and the key.
TEST(Excitation, BadJointFourierSectionsNameTheFileLineAndKey) {
  const std::string head = "name: x\nmodel: " + paths::sourceDir() + "/models/bmarm.yaml\ntrajectory:\n  type: joint_fourier\n";
  const std::string good = "  period: 5\n  q0: [0, 0, 0, 0]\n  a: [[0, 0], [0, 0], [0, 0], [0, 0]]\n  b: [[0, 0], [0, 0], [0, 0], [0, 0]]\n";
  auto message = [&](const std::string& body) {
    try {
      parseExperiment(head + body, "bad.yaml", ".");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(good), "no error");
  const std::string unknown = message(good + "  harmonic: 3\n");
  EXPECT_NE(unknown.find("bad.yaml:9"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("harmonic"), std::string::npos) << unknown;
  const std::string shape = message("  period: 5\n  q0: [0, 0, 0, 0]\n  a: [[0, 0], [0, 0]]\n  b: [[0, 0], [0, 0], [0, 0], [0, 0]]\n");
  EXPECT_NE(shape.find("bad.yaml:7"), std::string::npos) << shape;
  const std::string moving = message("  period: 5\n  q0: [0, 0, 0, 0]\n  a: [[0.1, 0], [0, 0], [0, 0], [0, 0]]\n  b: [[0, 0], [0, 0], [0, 0], [0, 0]]\n");
  EXPECT_NE(moving.find("does not start at rest"), std::string::npos) << moving;
  EXPECT_NE(moving.find("bad.yaml:4"), std::string::npos) << moving;
  const std::string tooMany = message(good + "  periods: 1000000\n  knot_step: 1.0e-6\n");
  EXPECT_NE(tooMany.find("1e7 knots"), std::string::npos) << tooMany;
  EXPECT_NE(tooMany.find("bad.yaml:4"), std::string::npos) << tooMany;
  const std::string noPeriod = message("  q0: [0, 0, 0, 0]\n  a: [[0, 0], [0, 0], [0, 0], [0, 0]]\n  b: [[0, 0], [0, 0], [0, 0], [0, 0]]\n");
  EXPECT_NE(noPeriod.find("period"), std::string::npos) << noPeriod;
}

// trispace excite writes an experiment that loads, starts where its series does, keeps the
// robot section, and names the problem when the search finds nothing within the limits.
TEST(Excitation, CliWritesAnExperimentThatLoads) {
  const std::string dir = scratchDir("excitation_cli");
  const CliResult c = runCli({"excite", paths::sourceDir() + kHelix, "-o", dir + "/exc.yaml", "--harmonics", "3",
                              "--samples", "40", "--iterations", "2", "--period", "5"},
                             dir);
  ASSERT_EQ(c.exitCode, 0) << c.err;
  EXPECT_NE(c.out.find("condition number"), std::string::npos) << c.out;
  const Experiment ex = loadExperiment(dir + "/exc.yaml");
  const JointFourier joint = loadJointFourier(dir + "/exc.yaml");
  VecX q(ex.model->n), qd(ex.model->n), qdd(ex.model->n);
  joint.evaluate(0.0, q, qd, qdd);
  EXPECT_LT((ex.run.q0 - q).norm(), 1e-12);
  EXPECT_EQ(joint.coefficients().a.cols(), 3);
  EXPECT_GT(ex.robot.mismatch.massScale.size(), 0) << "the robot section was kept";
  // A singular-value bound no pose of the arm reaches (5 m/rad): every trajectory violates it.
  const CliResult bad = runCli({"excite", paths::sourceDir() + kHelix, "-o", dir + "/bad.yaml", "--harmonics", "3",
                                "--samples", "40", "--iterations", "1", "--min-jacobian-sigma", "5"},
                               dir);
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.err.find("no trajectory within the limits"), std::string::npos) << bad.err;
}
