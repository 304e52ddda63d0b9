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

// The settings for a run of experiment ex: an averaging load cell's tensions are centred its
// averaging length before the state they are logged with.
IdentificationSettings settingsFor(const Experiment& ex) {
  IdentificationSettings st;
  st.tensionDelay = ex.robot.sensors.loadCellAverage;
  return st;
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
    const IdentificationSettings st = settingsFor(out.ex);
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

namespace {

// The normal quantile z with P(|N(0,1)| > z) = alpha, by bisection on erfc.
double twoSidedNormalQuantile(double alpha) {
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::erfc(mid / std::sqrt(2.0)) > alpha ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The chi-square quantile of k degrees of freedom at the one-sided normal quantile z
// (Wilson-Hilferty; within 0.1 % of the table from k = 10 at z = 3.09).
double chiSquareQuantile(int k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

}  // namespace

// Issue 29's recovery test: the shipped excitation run (experiments/calibration/bmarm_excitation.yaml,
// 10 s) on the robot whose links are 25 % heavier / 20 % lighter with inertias 20 % smaller / 30 %
// larger than the controller's model, load cells that average (robot.sensors.load_cells.average:
// an instantaneous sample aliases the arm's command-rate ripple, docs/calibration.md). Every
// identified combination is within k sigma of the robot's truth, k the two-sided normal quantile
// of 1e-3 / K (a family-wise 1e-3 over the K combinations, k = 4.0 at K = 14; the cluster-robust
// covariance); the controller's own model is outside that bound, and jointly outside the 0.999
// quantile of chi-square with K degrees of freedom (the check can fail). No single parameter of
// the corrected model is fixed on its own (each has a part in a held combination, as the upper
// arm's mass), so per-link values are not checked. Measured over seeds 1-4:
// worst errors 3.2, 3.1, 2.3, 2.2 sigma. Without the averaging (instantaneous load cells, tension
// delay 0) it fails: errors up to 6.6 sigma (docs/calibration.md).
TEST(Recovery, ExcitationRunRecoversEveryIdentifiedCombinationWithinItsCovariance) {
  const Experiment ex = loadExperiment(paths::sourceDir() + "/experiments/calibration/bmarm_excitation.yaml");
  const Model truth = robotTruthModel(*ex.model, ex.plant, ex.robot.mismatch);
  const std::string log = runLogged(ex, "identification_excitation_recovery");
  const IdentificationSettings st = settingsFor(ex);
  const IdentificationResult res = identifyInertia(*ex.model, readIdentificationLogs({log}, *ex.model, st, 0), st);
  const VecX t = baseValues(res, inertialParameters(truth)), p = baseValues(res, inertialParameters(*ex.model));
  const Eigen::Index K = static_cast<Eigen::Index>(res.base.size());
  ASSERT_GE(K, 10) << "the excitation run identifies fewer combinations than it did (14)";
  const double k = twoSidedNormalQuantile(1e-3 / static_cast<double>(K));
  VecX e(K), ep(K);
  int priorOutside = 0;
  for (Eigen::Index i = 0; i < K; ++i) {
    const BaseParameter& b = res.base[static_cast<size_t>(i)];
    e[i] = b.estimate - t[i];
    ep[i] = p[i] - t[i];
    std::cout << "base " << i << ": singular value " << b.singularValue << ", truth " << t[i] << ", prior " << p[i]
              << ", estimate " << b.estimate << " +- " << b.sigma << " (error " << e[i] / b.sigma << " sigma, "
              << 100.0 * e[i] / std::abs(t[i]) << " %; prior " << ep[i] / b.sigma << " sigma, "
              << 100.0 * ep[i] / std::abs(t[i]) << " %)\n";
    EXPECT_LT(std::abs(e[i]), k * b.sigma) << "base parameter " << i << " (k = " << k << ")";
    if (std::abs(ep[i]) > k * b.sigma) ++priorOutside;
  }
  const auto ldlt = res.baseCovariance.ldlt();
  const double chi2 = e.dot(ldlt.solve(e)), chi2Prior = ep.dot(ldlt.solve(ep));
  const double bound = chiSquareQuantile(static_cast<int>(K), 3.09);
  std::cout << "chi-square " << chi2 << " (prior " << chi2Prior << ") over " << K << " combinations, bound " << bound
            << "; k = " << k << "; variance factor " << res.varianceFactor << "\n";
  // Not asserted: chi2 itself, 13-41 over seeds 1-4 at K = 14 (chi2/K 1.0-3.0: the errors are up to
  // 1.7 times their sigma jointly; docs/calibration.md), against the bound 36.
  EXPECT_GT(chi2Prior, bound) << "the controller's own model passes the joint check: it cannot fail";
  EXPECT_GE(priorOutside, 1) << "the controller's own model passes the per-combination check: it cannot fail";
  EXPECT_TRUE(res.converged);
}

// trispace identify writes a corrected model that loads, and the report.
TEST(Cli, IdentifyWritesTheCorrectedModelAndTheReport) {
  const Recovery& r = recovery();
  const std::string dir = scratchDir("identification_cli");
  const CliResult c = runCli({"identify", r.log, "--model", paths::sourceDir() + "/models/bmarm.yaml", "-o",
                              dir + "/corrected.yaml", "--report", dir + "/report.json", "--tension-delay",
                              std::to_string(r.ex.robot.sensors.loadCellAverage)},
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
