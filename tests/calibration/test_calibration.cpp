// Kinematic calibration against the hardware-like robot, whose true model we know
// (robotTruthModel draws its attachment offsets from robot.mismatch.seed): the logs carry what the
// encoders and the motion capture read, and the calibration recovers the true attachment points
// within the tolerance its own covariance gives (docs/calibration.md).
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <fstream>
#include <sstream>

#include "logged_run.hpp"
#include "support/files_and_cli.hpp"
#include "trispace/calibration/calibration.hpp"
#include "trispace/io/calibration_io.hpp"
#include "trispace/io/experiment_io.hpp"
#include "trispace/io/log_writer.hpp"
#include "trispace/kinematics/kinematics.hpp"
#include "trispace/online/online_runner.hpp"
#include "trispace/robots/sim/physics.hpp"
#include "trispace/robots/sim/sim_robot.hpp"

using namespace trispace;
using namespace trispace::test;

namespace {

const std::string kExperiment = "/experiments/calibration/bmarm_calibration.yaml";

// The true value of every parameter (attachments from the robot's truth model; its encoders
// have no homing offset).
VecX truthOf(const Model& truth, const std::vector<CalibrationParameter>& params) {
  VecX v(static_cast<Eigen::Index>(params.size()));
  for (size_t k = 0; k < params.size(); ++k) {
    const auto& p = params[k];
    v[static_cast<Eigen::Index>(k)] =
        p.attachment < 0 ? 0.0 : truth.cables[static_cast<size_t>(p.cable)].attachments[static_cast<size_t>(p.attachment)].location[p.axis];
  }
  return v;
}

VecX estimateOf(const std::vector<CalibrationParameter>& params) {
  VecX v(static_cast<Eigen::Index>(params.size()));
  for (size_t k = 0; k < params.size(); ++k) v[static_cast<Eigen::Index>(k)] = params[k].estimate;
  return v;
}

}  // namespace

// The log's lm_ columns are what the encoders read (the true cable's length, quantised to the
// encoder's resolution), not the controller's model; mocap_ is the true tip plus its noise.
TEST(Logs, MeasuredLengthsAreTheEncodersQuantisedReadings) {
  const Experiment ex = loadExperiment(paths::sourceDir() + kExperiment, {"duration=1"});
  const std::string path = runLogged(ex, "calibration_columns");
  const Model truth = robotTruthModel(*ex.model, ex.plant, ex.robot.mismatch);
  const CalibrationSamples s = readCalibrationLogs({path}, *ex.model, 0);
  ASSERT_GT(s.lengths.rows(), 50);
  ASSERT_EQ(s.mocap.cols(), 3);
  ASSERT_EQ(s.tensions.cols(), ex.model->m);
  // The true q of each sample: from the log's q columns (the robot's ground truth).
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  Data dt(truth), dm(*ex.model);
  const double res = ex.robot.sensors.encoderResolution;
  double worstTruth = 0.0, worstModel = 0.0, quantised = 0.0, mocapWorst = 0.0;
  int taut = 0;
  for (Eigen::Index k = 0; k < s.lengths.rows(); ++k)
    for (int i = 0; i < ex.model->m; ++i)
      quantised = std::max(quantised, std::abs(s.lengths(k, i) / res - std::round(s.lengths(k, i) / res)));
  EXPECT_LT(quantised, 1e-6) << "the logged lengths are not multiples of the encoder's resolution";
  // Against the true and the nominal geometry at the robot's true q (log columns q1..qn).
  std::string line;
  std::vector<std::string> names;
  {
    std::stringstream ss(header);
    std::string c;
    while (std::getline(ss, c, ',')) names.push_back(c);
  }
  auto col = [&](const std::string& n) { return static_cast<int>(std::find(names.begin(), names.end(), n) - names.begin()); };
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) v.push_back(c == "ok" ? 0.0 : std::strtod(c.c_str(), nullptr));
    if (!std::isfinite(v[static_cast<size_t>(col("lm_cable1"))])) continue;
    VecX q(ex.model->n);
    for (int j = 0; j < ex.model->n; ++j) q[j] = v[static_cast<size_t>(col("q" + std::to_string(j + 1)))];
    linkPoses(truth, dt, q);
    cableLengths(truth, dt);
    operationalPose(truth, dt);
    linkPoses(*ex.model, dm, q);
    cableLengths(*ex.model, dm);
    for (int i = 0; i < ex.model->m; ++i) {
      const std::string name = ex.model->cables[static_cast<size_t>(i)].name;
      if (v[static_cast<size_t>(col("tm_" + name))] < 1.0) continue;  // slack: the reading is the winch's
      const double lm = v[static_cast<size_t>(col("lm_" + name))];
      worstTruth = std::max(worstTruth, std::abs(lm - dt.l[i]));
      worstModel = std::max(worstModel, std::abs(lm - dm.l[i]));
      ++taut;
    }
    for (int j = 0; j < 3; ++j)
      mocapWorst = std::max(mocapWorst, std::abs(v[static_cast<size_t>(col(std::string("mocap_") + "xyz"[j]))] - dt.x[j]));
    ++rows;
  }
  ASSERT_GT(taut, 100);
  // Quantisation (res / 2) plus the encoder noise (5 sigma).
  const double bound = res / 2 + 5 * ex.robot.sensors.encoderNoiseStd + 1e-9;
  EXPECT_LT(worstTruth, bound) << "the readings are not the true cables' lengths";
  EXPECT_GT(worstModel, 10 * bound) << "the readings match the controller's model, not the robot";
  EXPECT_LT(mocapWorst, 5 * ex.robot.sensors.mocapNoiseStd);
  EXPECT_GT(mocapWorst, 0.5 * ex.robot.sensors.mocapNoiseStd) << "the motion capture has no noise";
}

namespace {

struct Recovery {
  CalibrationResult result;
  VecX error;        // estimate - truth, per parameter
  VecX priorError;   // prior - truth
};

// The 10 s run on the robot with attachment errors of up to `offset` per coordinate (1 mm unless
// said), calibrated.
Recovery recover(bool mocap, const std::string& offset = "0.001") {
  const Experiment ex = loadExperiment(paths::sourceDir() + kExperiment, {"robot.mismatch.attachment_offset=" + offset});
  // A folder per case: ctest runs the cases as separate processes at once, and scratchDir
  // empties the folder it is given (one shared folder had a case read a log another was writing).
  const std::string path = runLogged(ex, "calibration_" + std::string(mocap ? "recovery_mocap_" : "recovery_self_") + offset);
  const Model truth = robotTruthModel(*ex.model, ex.plant, ex.robot.mismatch);
  CalibrationSettings settings;
  settings.useMocap = mocap;
  // The sensors' specification: the encoder's quantisation (resolution / sqrt(12)) and noise; the mocap's.
  const double res = ex.robot.sensors.encoderResolution, enc = ex.robot.sensors.encoderNoiseStd;
  settings.lengthStd = std::sqrt(res * res / 12 + enc * enc);
  settings.mocapStd = ex.robot.sensors.mocapNoiseStd;
  // The build tolerance: the robot's attachment errors are U(-a, a) per coordinate, a standard
  // deviation of a / sqrt(3); the homing offsets are given the same (the default).
  settings.attachmentTolerance = std::stod(offset) / std::sqrt(3.0);
  Recovery r;
  r.result = calibrate(*ex.model, readCalibrationLogs({path}, *ex.model, 400), settings);
  const VecX t = truthOf(truth, r.result.parameters);
  r.error = estimateOf(r.result.parameters) - t;
  r.priorError = VecX(t.size());
  for (Eigen::Index k = 0; k < t.size(); ++k) r.priorError[k] = r.result.parameters[static_cast<size_t>(k)].prior - t[k];
  return r;
}

// Every identified direction within 4 sigma of the truth (its own covariance), the error over
// them all within chi-square's k + 4 sqrt(2 k), and the directions fixed to 0.1 mm closer to the
// truth than the prior was.
void expectIdentifiedRecovered(const Recovery& r, bool withinCovariance = true, bool closerThanThePrior = true) {
  const MatX& V = r.result.identified;
  ASSERT_GT(V.cols(), 0);
  const VecX z = V.transpose() * r.error;
  const MatX Cz = V.transpose() * r.result.covariance * V;
  for (Eigen::Index i = 0; i < z.size() && withinCovariance; ++i)
    EXPECT_LT(std::abs(z[i]), 4 * std::sqrt(Cz(i, i))) << "identified direction " << i << ": error " << z[i] * 1e3
                                                       << " mm, sigma " << std::sqrt(Cz(i, i)) * 1e3 << " mm";
  const double k = static_cast<double>(z.size());
  const double d2 = z.dot(Cz.ldlt().solve(z));
  if (withinCovariance) EXPECT_LT(d2, k + 4 * std::sqrt(2 * k)) << "Mahalanobis distance of the identified error";
  const VecX zPrior = V.transpose() * r.priorError;
  double before = 0.0, after = 0.0;
  for (Eigen::Index i = 0; i < z.size(); ++i)
    if (std::sqrt(Cz(i, i)) < 1e-4) {
      before += zPrior[i] * zPrior[i];
      after += z[i] * z[i];
    }
  if (closerThanThePrior)
    EXPECT_LT(std::sqrt(after), 0.5 * std::sqrt(before)) << "the well-fixed directions: error " << std::sqrt(after) * 1e3
                                                       << " mm, before " << std::sqrt(before) * 1e3 << " mm";
  std::printf("identified %ld directions: Mahalanobis d2 %.1f (k = %.0f); fixed to 0.1 mm: error %.4f mm, prior %.4f mm\n",
              static_cast<long>(z.size()), d2, k, std::sqrt(after) * 1e3, std::sqrt(before) * 1e3);
}

}  // namespace

// The covariance, where the linearisation holds: with the robot built within 0.1 mm of its model,
// every identified direction's error within 4 of its sigmas and the Mahalanobis d2 within
// chi-square's k + 4 sqrt(2 k) (measured: 22.4 for k = 26 with mocap, 7.4 for k = 10 without; a
// covariance too small by 2x in every direction gives d2 about 4 k and fails). Not asked: that
// the directions end closer than the prior, which is itself within their sigmas here.
TEST(Recovery, WithMocapTheCovarianceHoldsWithinTheLinearRange) { expectIdentifiedRecovered(recover(true, "0.0001"), true, false); }
TEST(Recovery, SelfCalibrationTheCovarianceHoldsWithinTheLinearRange) {
  expectIdentifiedRecovered(recover(false, "0.0001"), true, false);
}

// Beyond the linear range, with 1 mm errors: the noise's covariance alone is optimistic (the
// identified error's d2 is about 100 for k = 24 with mocap and 500 for k = 11 without, and it does
// not shrink with the sensors' noise: a bias). The held directions' error reaches the identified
// ones at second order; the covariance with the build tolerance drawn through them (consider
// draws, docs/calibration.md) holds: every direction within 4 sigma, d2 within chi-square's band.
// The case is one that needs it: under the noise's covariance alone d2 is beyond that band.
void expectTheNoiseAloneIsOptimistic(const Recovery& r) {
  const MatX& V = r.result.identified;
  const VecX z = V.transpose() * r.error;
  const MatX Cn = V.transpose() * r.result.noiseCovariance * V;
  const double k = static_cast<double>(z.size()), d2 = z.dot(Cn.ldlt().solve(z));
  std::printf("under the noise's covariance alone: d2 %.1f (k = %.0f)\n", d2, k);
  EXPECT_GT(d2, k + 4 * std::sqrt(2 * k)) << "no bias beyond the noise: the case no longer tests the consider draws";
}

// With mocap, 1 mm errors: the directions the data fix to 0.1 mm are recovered (their error
// well below the prior's), some are, and the covariance holds.
TEST(Recovery, WithMocapTheWellFixedDirectionsAreRecoveredWithinTheirCovariance) {
  const Recovery r = recover(true);
  expectIdentifiedRecovered(r);
  expectTheNoiseAloneIsOptimistic(r);
  const MatX Cz = r.result.identified.transpose() * r.result.covariance * r.result.identified;
  int claimed = 0;
  for (Eigen::Index i = 0; i < Cz.rows(); ++i)
    if (std::sqrt(Cz(i, i)) < 1e-4) ++claimed;
  EXPECT_GT(claimed, 0);
  std::printf("with mocap: %d directions with sigma < 0.1 mm; %zu held\n", claimed, r.result.held.size());
}

// Without mocap the cables alone cannot fix a rotation of every base point about the shoulder
// (3) nor of the forearm's points about the elbow (1): q absorbs them. They are held, the rest
// recovered: the directions fixed to 0.1 mm well closer to the truth than the prior.
TEST(Recovery, SelfCalibrationHoldsTheGaugeAndRecoversTheRestWithinTheirCovariance) {
  const Recovery r = recover(false);
  EXPECT_GE(r.result.held.size(), 4u);
  expectIdentifiedRecovered(r);
  expectTheNoiseAloneIsOptimistic(r);
  std::printf("without mocap: %ld of %zu directions identified, %zu held\n", static_cast<long>(r.result.identified.cols()),
              r.result.parameters.size(), r.result.held.size());
}

// Bad input: each a ConfigError that names the file (and line) and the problem.
TEST(BadInput, ErrorsNameTheFileAndTheProblem) {
  const Experiment ex = loadExperiment(paths::sourceDir() + kExperiment, {"duration=0.5"});
  const std::string good = runLogged(ex, "calibration_bad");
  const std::string dir = scratchDir("calibration_bad_files");
  const std::string text = readFile(good);
  auto expectError = [&](const std::string& path, const std::string& what, int maxSamples = 400) {
    try {
      calibrate(*ex.model, readCalibrationLogs({path}, *ex.model, maxSamples), CalibrationSettings{});
      ADD_FAILURE() << "no error for " << what;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  // Another robot's log: its cables are named otherwise.
  std::string other = text;
  for (size_t at = other.find("lm_cable"); at != std::string::npos; at = other.find("lm_cable", at + 1)) other[at + 3] = 'C';
  writeFile(dir + "/other.csv", other);
  expectError(dir + "/other.csv", "no column lm_cable1");
  // A NaN row: one reading missing.
  std::stringstream in(text);
  std::string header, first, line, rest;
  std::getline(in, header);
  std::getline(in, first);  // step 0: no sample
  std::getline(in, line);
  while (std::getline(in, first)) rest += first + "\n";
  const std::vector<std::string> names = [&] {
    std::vector<std::string> n;
    std::stringstream ss(header);
    std::string c;
    while (std::getline(ss, c, ',')) n.push_back(c);
    return n;
  }();
  std::vector<std::string> cells;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
  }
  const size_t lm2 = static_cast<size_t>(std::find(names.begin(), names.end(), "lm_cable2") - names.begin());
  cells[lm2] = "nan";
  std::string bad;
  for (size_t i = 0; i < cells.size(); ++i) bad += (i ? "," : "") + cells[i];
  writeFile(dir + "/nan.csv", header + "\n" + bad + "\n" + rest);
  expectError(dir + "/nan.csv", "nan.csv:2");
  // Too few samples.
  expectError(good, "too few samples", 5);
  // No excitation: the same sample 200 times.
  std::string still = header + "\n";
  for (int k = 0; k < 200; ++k) still += line + "\n";
  writeFile(dir + "/still.csv", still);
  expectError(dir + "/still.csv", "no excitation");
  // A negative tolerance or draw count, from any front end (the CLI and Python pass them through).
  const CalibrationSamples samples = readCalibrationLogs({good}, *ex.model, 400);
  CalibrationSettings build, homing, draws, buildAsHoming;
  build.attachmentTolerance = -1e-4;
  build.offsetTolerance = 0.0;  // the build tolerance checked on its own
  homing.offsetTolerance = -1e-4;
  draws.considerDraws = -1;
  buildAsHoming.attachmentTolerance = -1e-4;  // the homing tolerance not given: the build's, negative too
  for (const CalibrationSettings& s : {build, homing, draws, buildAsHoming})
    EXPECT_THROW(calibrate(*ex.model, samples, s), ConfigError);
}
