// Dynamic identification (docs/calibration.md, "Dynamic identification"): the regressor against
// the model's own dynamics, the differentiation, and the recovery of the hardware-like robot's
// true masses and inertias (robotTruthModel from robot.mismatch) from an excitation run.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <cstdlib>

#include "support/files_and_cli.hpp"
#include "trispace/calibration/identification.hpp"
#include "trispace/dynamics/dynamics.hpp"
#include "trispace/io/experiment_io.hpp"
#include "trispace/io/identification_io.hpp"
#include "trispace/io/log_writer.hpp"
#include "trispace/io/model_io.hpp"
#include "trispace/online/online_runner.hpp"
#include "trispace/robots/sim/physics.hpp"
#include "trispace/robots/sim/sim_robot.hpp"

using namespace trispace;
using namespace trispace::test;

namespace {

const std::string kExperiment = "/experiments/calibration/bmarm_identification.yaml";

std::string runLogged(const Experiment& ex, const std::string& name) {
  const std::string path = scratchDir("identification_" + name) + "/log.csv";
  SimulatedRobot robot(*ex.model, ex.plant, ex.sensing, ex.robot);
  robot.reset(ex.run.q0, VecX::Zero(ex.model->n), ex.seed);
  OnlineSettings s;
  s.realtime = false;
  s.simulation = &robot;
  CsvLogWriter log(path, ex, true);
  OnlineRunner runner(ex, robot, s);
  runner.run(ex.theta0, &log);
  return path;
}

VecX randomIn(const VecX& lo, const VecX& hi, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  VecX v(lo.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = lo[i] + (hi[i] - lo[i]) * u(rng);
  return v;
}

}  // namespace

// Y pi is the model's M qdd + C + G at random states, for models with every kind of tree: a
// spherical shoulder and an elbow (BMArm), and a serial chain of revolute joints.
TEST(Regressor, MatchesTheModelsDynamicsAtRandomStates) {
  for (const char* file : {"/models/bmarm.yaml", "/models/spiderarm.yaml"}) {
    const Model model = loadModel(paths::sourceDir() + file);
    Data data(model);
    std::mt19937 rng(3);
    const VecX pi = inertialParameters(model);
    for (int trial = 0; trial < 20; ++trial) {
      const VecX q = randomIn(model.qMin, model.qMax, rng);
      const VecX qd = randomIn(VecX::Constant(model.n, -2.0), VecX::Constant(model.n, 2.0), rng);
      const VecX qdd = randomIn(VecX::Constant(model.n, -5.0), VecX::Constant(model.n, 5.0), rng);
      MatX Y;
      inertialRegressor(model, data, q, qd, qdd, Y);
      const VecX expected = data.M * qdd + data.C + data.G;
      const VecX got = Y * pi;
      EXPECT_LT((got - expected).norm(), 1e-11 * (1.0 + expected.norm())) << file << " trial " << trial;
    }
  }
}

// The parameters map back to the same model (mass, com, inertia about the com).
TEST(Regressor, ParametersRoundTrip) {
  const Model model = loadModel(paths::sourceDir() + "/models/bmarm.yaml");
  const Model back = withInertialParameters(model, inertialParameters(model));
  for (int k = 0; k < model.numLinks(); ++k) {
    EXPECT_NEAR(back.links[k].mass, model.links[k].mass, 1e-15);
    EXPECT_LT((back.links[k].com - model.links[k].com).norm(), 1e-15);
    EXPECT_LT((back.links[k].inertia - model.links[k].inertia).norm(), 1e-15);
  }
  VecX bad = inertialParameters(model);
  bad[0] = -1.0;
  EXPECT_THROW(withInertialParameters(model, bad), ModelError);
}

// The filter is exact on a cubic and has no phase lag on a sine.
TEST(Differentiation, SavitzkyGolayIsExactOnACubicAndZeroPhase) {
  const int N = 60;
  const double dt = 0.01;
  MatX x(N, 2);
  for (int k = 0; k < N; ++k) {
    const double t = k * dt;
    x(k, 0) = 1.0 - 2.0 * t + 3.0 * t * t - 4.0 * t * t * t;
    x(k, 1) = std::sin(2.0 * t);
  }
  MatX v, r, a;
  savitzkyGolay(x, dt, 11, 3, v, r, a);
  EXPECT_TRUE(std::isnan(r(4, 0)));
  for (int k = 5; k < N - 5; ++k) {
    const double t = k * dt;
    EXPECT_NEAR(r(k, 0), -2.0 + 6.0 * t - 12.0 * t * t, 1e-9);
    EXPECT_NEAR(a(k, 0), 6.0 - 24.0 * t, 1e-7);
    EXPECT_NEAR(r(k, 1), 2.0 * std::cos(2.0 * t), 1e-5);
    EXPECT_NEAR(a(k, 1), -4.0 * std::sin(2.0 * t), 4e-3);  // the quartic term a cubic cannot follow (2.9e-3)
  }
}

TEST(IdentifyDiag, Truth) {
  std::vector<std::string> sets;
  if (const char* e = std::getenv("IDSET")) { std::stringstream ss(e); std::string t; while (ss >> t) sets.push_back(t); }
  const Experiment ex = loadExperiment(paths::sourceDir() + kExperiment, sets);
  const std::string path = runLogged(ex, "diag");
  const Model truth = robotTruthModel(*ex.model, ex.plant, ex.robot.mismatch);
  IdentificationSettings st;
  if (const char* w = std::getenv("IDWIN")) st.window = std::atoi(w);
  const IdentificationSamples s = readIdentificationLogs({path}, *ex.model, st, 0);
  Data d(*ex.model);
  MatX Y;
  const VecX pt = inertialParameters(truth), p0 = inertialParameters(*ex.model);
  VecX r0 = VecX::Zero(4), rt = VecX::Zero(4);
  for (Eigen::Index k = 0; k < s.q.rows(); ++k) {
    inertialRegressor(*ex.model, d, s.q.row(k).transpose(), s.qdot.row(k).transpose(), s.qdd.row(k).transpose(), Y);
    const VecX tau = d.B * s.tensions.row(k).transpose();
    r0 += (Y * p0 - tau).cwiseAbs2();
    if (k % 100 == 0 && std::getenv("IDROWS")) std::cout << k << " tau " << tau.transpose() << " | Yp0 " << (Y * p0).transpose() << " | Ypt " << (Y * pt).transpose() << " | f " << s.tensions.row(k) << "\n";
    rt += (Y * pt - tau).cwiseAbs2();
  }
  const IdentificationResult r = identifyInertia(*ex.model, s, st);
  const VecX bt = baseValues(r, pt), b0 = baseValues(r, p0);
  for (size_t i = 0; i < r.base.size(); ++i)
    std::cout << "base " << i << " sv " << r.base[i].singularValue << " prior " << b0[i] << " truth " << bt[i] << " est " << r.base[i].estimate
              << " sigma " << r.base[i].sigma << " err/sigma " << (r.base[i].estimate - bt[i]) / r.base[i].sigma << " prior/sigma " << (b0[i] - bt[i]) / r.base[i].sigma << " relerr " << (r.base[i].estimate - bt[i]) / bt[i] << "\n";
  std::cout << "vf " << r.varianceFactor << " constraint " << r.unconstrainedDistance << " it " << r.iterations << "\n";
  for (int k = 0; k < 2; ++k) std::cout << "mass " << truth.links[k].mass << " est " << r.model.links[k].mass << "\n";
  std::cout << "rms prior " << (r0 / s.q.rows()).cwiseSqrt().transpose() << "\nrms truth " << (rt / s.q.rows()).cwiseSqrt().transpose() << "\n";
}
