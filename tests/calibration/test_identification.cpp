// Dynamic identification (docs/calibration.md, "Dynamic identification"): the regressor against
// the model's own dynamics, the differentiation, and the recovery of the hardware-like robot's
// true masses and inertias (robotTruthModel from robot.mismatch) from an excitation run.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <cstdlib>

#include "logged_run.hpp"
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

namespace {

struct Recovery {
  Experiment ex;
  Model truth;
  std::string log;
  IdentificationResult result;
};

// One excitation run of the experiment, identified (shared by the tests below).
const Recovery& recovery() {
  static const Recovery r = [] {
    Recovery out{loadExperiment(paths::sourceDir() + kExperiment, {}), Model{}, "", {}};
    out.truth = robotTruthModel(*out.ex.model, out.ex.plant, out.ex.robot.mismatch);
    // A folder per test: ctest runs each test in its own process, at once, and two sharing one
    // folder had one read a log the other was writing.
    out.log = runLogged(out.ex, std::string("identification_recovery_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const IdentificationSettings st;
    out.result = identifyInertia(*out.ex.model, readIdentificationLogs({out.log}, *out.ex.model, st, 0), st);
    return out;
  }();
  return r;
}

}  // namespace

// The robot's links are 25 % heavier / 20 % lighter and their inertias 20 % smaller / 30 %
// larger than the controller's model. The combinations the run fixes to 2 % of their value at 3
// sigma (the cluster-robust covariance: the arm's gravity moments) are recovered within 3 sigma;
// the controller's own model lies outside that bound (the check can fail). Not checked: the
// lower arm's first moment, fixed to 3.7 % at 3 sigma, is biased by 1.9-3.9 sigma over seeds
// 1-4 and 7 sigma with noise-free sensors (docs/calibration.md, Open).
TEST(Recovery, WellFixedBaseParametersAreRecoveredWithinTheirCovariance) {
  const Recovery& r = recovery();
  const IdentificationResult& res = r.result;
  const VecX truth = baseValues(res, inertialParameters(r.truth));
  const VecX prior = baseValues(res, inertialParameters(*r.ex.model));
  int checked = 0, priorOutside = 0;
  for (size_t i = 0; i < res.base.size(); ++i) {
    const BaseParameter& b = res.base[i];
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    std::cout << "base " << i << ": singular value " << b.singularValue << ", truth " << truth[k] << ", prior "
              << prior[k] << ", estimate " << b.estimate << " +- " << b.sigma << " (error "
              << (b.estimate - truth[k]) / b.sigma << " sigma, " << 100.0 * (b.estimate - truth[k]) / truth[k]
              << " %; prior " << (prior[k] - truth[k]) / b.sigma << " sigma; unconstrained "
              << (b.unconstrained - truth[k]) / b.sigma << " sigma)\n";
    // Checked: the combinations the covariance says the run fixes to 2 % (3 sigma); the others
    // are printed (docs/calibration.md gives them).
    if (3.0 * b.sigma > 0.02 * std::abs(truth[k])) continue;
    ++checked;
    EXPECT_LT(std::abs(b.estimate - truth[k]), 3.0 * b.sigma) << "base parameter " << i;
    if (std::abs(prior[k] - truth[k]) > 3.0 * b.sigma) ++priorOutside;
  }
  EXPECT_GE(checked, 2) << "the excitation run fixes fewer combinations than it did (docs/calibration.md)";
  EXPECT_GE(priorOutside, 1) << "the controller's own model passes the check: it cannot fail";
  EXPECT_TRUE(res.converged);
  // The corrected model is physical (withInertialParameters checks it) and fits the run better.
  for (int j = 0; j < r.ex.model->n; ++j) EXPECT_LT(res.rmsAfter[j], res.rmsBefore[j]) << "joint " << j + 1;
}

// trispace identify writes a corrected model that loads, and the report.
TEST(Cli, IdentifyWritesTheCorrectedModelAndTheReport) {
  const Recovery& r = recovery();
  const std::string dir = scratchDir("identification_cli");
  const CliResult c = runCli({"identify", r.log, "--model", paths::sourceDir() + "/models/bmarm.yaml", "-o",
                              dir + "/corrected.yaml", "--report", dir + "/report.json"},
                             dir);
  ASSERT_EQ(c.exitCode, 0) << c.err;
  const Model corrected = loadModel(dir + "/corrected.yaml");
  EXPECT_NEAR(corrected.links[0].mass, r.result.model.links[0].mass, 1e-9);
  EXPECT_NE(readFile(dir + "/report.json").find("base_parameters"), std::string::npos);
}

// Bad input: another robot's log, no tension columns, too few samples, no excitation.
TEST(BadInput, IdentifyErrorsNameTheFileAndTheProblem) {
  const Recovery& r = recovery();
  const Model& model = *r.ex.model;
  const std::string dir = scratchDir("identification_bad");
  const std::string text = readFile(r.log);
  auto expectError = [&](const std::string& name, const std::string& body, const std::string& what) {
    const std::string path = dir + "/" + name + ".csv";
    writeFile(path, body);
    try {
      const IdentificationSettings st;
      identifyInertia(model, readIdentificationLogs({path}, model, st, 0), st);
      ADD_FAILURE() << "no error for " << name;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  auto replaceAll = [](std::string s, const std::string& from, const std::string& to) {
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
    return s;
  };
  expectError("other_robot", replaceAll(text, "f_cable", "f_Cable"), "no column f_cable1: not a log of model BMArm");
  expectError("no_tensions", replaceAll(text, "tm_cable", "tx_cable"), "no column tm_cable1: identification needs the measured tensions");
  std::stringstream in(text);
  std::string line, shortLog, still;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  for (size_t i = 0; i < 12; ++i) shortLog += lines[i] + "\n";
  expectError("too_few", shortLog, "too few samples");
  // No excitation: every row at the same pose (the estimate columns of row 2 throughout).
  std::vector<std::string> header;
  {
    std::stringstream ss(lines[0]);
    std::string c;
    while (std::getline(ss, c, ',')) header.push_back(c);
  }
  auto cellsOf = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    std::string c;
    while (std::getline(ss, c, ',')) out.push_back(c);
    if (!l.empty() && l.back() == ',') out.emplace_back();
    return out;
  };
  const std::vector<std::string> pose = cellsOf(lines[2]);
  still = lines[0] + "\n";
  for (size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> cells = cellsOf(lines[i]);
    for (size_t j = 0; j < header.size(); ++j)
      if (header[j].rfind("qest", 0) == 0) cells[j] = pose[j];
    for (size_t j = 0; j < cells.size(); ++j) still += (j ? "," : "") + cells[j];
    still += "\n";
  }
  expectError("still", still, "no excitation");
}
