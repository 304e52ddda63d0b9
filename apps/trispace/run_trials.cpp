#include "run_trials.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "trispace/io/log_writer.hpp"
#include "trispace/io/online_io.hpp"
#include "trispace/io/run_io.hpp"
#include "trispace/io/trials_io.hpp"
#include "trispace/online/async_recorder.hpp"

namespace trispace::cli {

namespace {

// DIR/trial_NNN/correction.csv: the reference correction u the trial tracked on top of x_d.
void writeCorrectionCsv(const std::string& dir, const TrialRecord& t, double Ts) {
  std::ostringstream name;
  name << dir << "/trial_" << std::setw(3) << std::setfill('0') << t.index;
  createOutputDirectory(name.str());
  const std::string path = name.str() + "/correction.csv";
  std::ofstream out(path);
  if (!out) throw ConfigError(SourceLocation{path, 0, 0, ""}, "cannot write file");
  out << "t";
  for (Eigen::Index i = 0; i < t.correction.rows(); ++i) out << ",u_" << i + 1;
  out << "\n" << std::setprecision(10);
  for (Eigen::Index j = 0; j < t.correction.cols(); ++j) {
    out << static_cast<double>(j) * Ts;
    for (Eigen::Index i = 0; i < t.correction.rows(); ++i) out << "," << t.correction(i, j);
    out << "\n";
  }
}

}  // namespace

int runTrials(const Experiment& ex, Robot& robot, const OnlineSettings& settings, const TrialCliOptions& o,
              const std::string& dir, const std::string& robotKind) {
  if (o.learn && !ex.hasLearning)
    std::cerr << "trispace run: the experiment has no learning section; learning with the defaults\n";
  const std::string csvPath = dir + "/trials.csv";
  const std::vector<TrialRecord> previous = o.resume.empty() ? std::vector<TrialRecord>{} : readTrialsCsv(csvPath);
  if (!o.resume.empty()) std::cout << "  resuming after " << previous.size() << " finished trials in " << dir << "\n";
  if (previous.empty()) {  // a fresh session starts the file; a resumed one appends to it
    std::ofstream csv(csvPath, std::ios::trunc);
    if (!csv) throw ConfigError(SourceLocation{csvPath, 0, 0, ""}, "cannot write file");
    csv << trialsCsvHeader(static_cast<int>(ex.theta0.size())) << "\n";
  }
  TrialSettings ts;
  ts.trials = o.trials;
  ts.learn = o.learn;
  ts.returnDuration = o.returnTime;
  ts.settleDuration = o.settleTime;

  std::unique_ptr<CsvLogWriter> log;
  std::unique_ptr<AsyncRecorder> recorder;
  const int pairs =
      ex.controller.interference.common.enabled ? static_cast<int>(ex.controller.interference.pairs.size()) : 0;
  TrialCallbacks cb;
  cb.recorderFor = [&](int index) -> RunRecorder* {
    std::ostringstream name;
    name << dir << "/trial_" << std::setw(3) << std::setfill('0') << index;
    createOutputDirectory(name.str());
    recorder.reset();
    log = std::make_unique<CsvLogWriter>(name.str() + "/log.csv", ex, true);
    recorder = std::make_unique<AsyncRecorder>(*log, *ex.model, pairs);
    recorder->setWaitWhenFull(!settings.realtime);  // unpaced: no period to delay, so no row lost
    return recorder.get();
  };
  cb.trialDone = [&](int) {
    recorder.reset();  // joins the writer: the log is complete
    log.reset();
  };
  cb.afterTrial = [&](const std::vector<TrialRecord>& trials, const LearningResult& scores) {
    const TrialRecord& t = trials.back();
    std::ofstream(csvPath, std::ios::app) << trialsCsvRow(t) << "\n";
    if (t.correction.size() > 0) writeCorrectionCsv(dir, t, 1.0 / ex.run.frequency);
    writeJson(dir + "/learn.json", trialSessionJson(ex, trials, scores, false, o.learn));
    if (!o.quiet)
      std::cout << std::setprecision(4) << "  trial " << t.index << " (iteration " << t.iteration << "): "
                << (t.success ? "ok" : "FAILED " + t.failureReason) << ", max |e| " << t.maxErrorNorm
                << ", P " << t.P << " (P_E " << t.PE << ", P_C " << t.PC << "), forces [" << t.minCableForce << ", "
                << t.maxCableForce << "] N, " << t.wallTimeS << " s";
    if (!o.quiet && ex.learning.reference.enabled)
      std::cout << std::setprecision(4) << "; reference learning: max |u| " << t.correctionMax << ", learned P_E "
                << t.learnedPE << ", |Q(1-LP)| " << t.contraction;
    if (!o.quiet) std::cout << std::endl;
  };
  const TrialSessionResult r = runTrialSession(ex, ex.learning, robot, settings, ts, previous, cb);
  nlohmann::json j = trialSessionJson(ex, r.trials, r.scores, r.learned, o.learn);
  j["robot"] = robotKind;
  if (r.interrupted) j["interrupted"] = r.interruption;
  writeJson(dir + "/learn.json", j);
  int failed = 0;
  for (const auto& t : r.trials) failed += t.success ? 0 : 1;
  std::cout << "  " << r.trials.size() << " trials, " << failed << " failed";
  if (!r.trials.empty()) {
    double scoreUs = 0.0;
    for (const auto& t : r.trials) scoreUs += t.scoreTimeUs;
    std::cout << std::setprecision(4) << "; P0 " << r.scores.evaluations.front().P << ", P* " << r.scores.PStar;
    if (r.learned) std::cout << "; theta update " << r.scores.updateTimeUs << " us";
    std::cout << ", P evaluated in " << scoreUs / static_cast<double>(r.trials.size()) << " us per trial";
  }
  std::cout << "\n  wrote " << csvPath << " and " << dir << "/learn.json\n";
  if (r.interrupted) {
    std::cerr << "trispace run: the session stopped: " << r.interruption << " (continue with --resume " << dir << ")\n";
    return 4;
  }
  return 0;
}

}  // namespace trispace::cli
