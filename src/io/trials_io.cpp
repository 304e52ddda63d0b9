#include "trispace/io/trials_io.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace trispace {

namespace {

constexpr const char* kColumns =
    "trial,iteration,success,P_E,P_C,P_D,steps,planned_steps,max_error_norm,rmse_norm,min_cable_force,"
    "max_cable_force,step_mean_us,step_p99_us,step_max_us,score_time_us,wall_time_s,return_error_norm";

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

double parse(const std::string& text) {
  if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (text == "inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  size_t used = 0;
  const double v = std::stod(text, &used);
  if (used != text.size()) throw std::invalid_argument(text);
  return v;
}

nlohmann::json trialJson(const TrialRecord& t) {
  return {{"trial", t.index},
          {"iteration", t.iteration},
          {"theta", toJson(t.theta)},
          {"success", t.success},
          {"failure_reason", t.failureReason},
          {"P_E", toJson(t.PE)},
          {"P_C", toJson(t.PC)},
          {"max_error_norm", toJson(t.maxErrorNorm)},
          {"rmse_norm", toJson(t.rmseNorm)},
          {"min_cable_force", toJson(t.minCableForce)},
          {"max_cable_force", toJson(t.maxCableForce)},
          {"step_mean_us", toJson(t.stepMeanUs)},
          {"step_max_us", toJson(t.stepMaxUs)},
          {"score_time_us", toJson(t.scoreTimeUs)},
          {"return_error_norm", toJson(t.returnErrorNorm)},
          {"P_E_run", toJson(t.runPE)},
          {"loop",
           {{"deadline_misses", t.deadlineMisses},
            {"overruns", t.overruns},
            {"skipped_periods", t.skippedPeriods},
            {"jitter_p99_us", toJson(t.jitterP99Us)},
            {"jitter_max_us", toJson(t.jitterMaxUs)},
            {"feedback_age_max_us", toJson(t.feedbackAgeMaxUs)},
            {"feedback_samples", t.feedbackSamples},
            {"feedback_rejected", t.feedbackRejected},
            {"stale_events", t.staleEvents},
            {"mocap_fused", t.mocapFused},
            {"log_dropped", t.logDropped}}}};
}

// Reference learning's view of a trial (only when the session learns the reference).
nlohmann::json referenceJson(const TrialRecord& t) {
  return {{"correction_max", toJson(t.correctionMax)},
          {"learned_P_E", toJson(t.learnedPE)},
          {"contraction", toJson(t.contraction)},
          {"contraction_per_row", t.contractionPerRow.size() ? toJson(t.contractionPerRow) : nlohmann::json(nullptr)},
          {"contraction_band_hz", toJson(t.contractionBandHz)}};
}

}  // namespace

std::string trialsCsvHeader(int thetaSize) {
  std::string h = kColumns;
  for (int i = 0; i < thetaSize; ++i) h += ",theta_" + std::to_string(i + 1);
  return h + ",failure_reason";
}

std::string trialsCsvRow(const TrialRecord& t) {
  std::ostringstream s;
  s << t.index << "," << t.iteration << "," << (t.success ? 1 : 0) << "," << number(t.PE) << "," << number(t.PC)
    << "," << number(t.PD) << "," << t.steps << "," << t.plannedSteps << "," << number(t.maxErrorNorm) << ","
    << number(t.rmseNorm) << "," << number(t.minCableForce) << "," << number(t.maxCableForce) << ","
    << number(t.stepMeanUs) << "," << number(t.stepP99Us) << "," << number(t.stepMaxUs) << ","
    << number(t.scoreTimeUs) << "," << number(t.wallTimeS) << "," << number(t.returnErrorNorm);
  for (Eigen::Index i = 0; i < t.theta.size(); ++i) s << "," << number(t.theta[i]);
  // The reason last, commas made harmless.
  std::string why = t.failureReason;
  for (char& ch : why)
    if (ch == ',' || ch == '\n') ch = ';';
  s << "," << why;
  return s.str();
}

std::vector<TrialRecord> readTrialsCsv(const std::string& path) {
  std::vector<TrialRecord> out;
  std::ifstream in(path);
  if (!in) return out;
  std::string line;
  int lineNo = 0;
  int columns = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.push_back("");
    if (lineNo == 1) {
      if (line.rfind(kColumns, 0) != 0) throw ConfigError(SourceLocation{path, lineNo, 1, ""}, "not a trials.csv header");
      columns = static_cast<int>(f.size());
      continue;
    }
    const int fixed = 18;
    const int thetaSize = columns - fixed - 1;
    if (static_cast<int>(f.size()) != columns || thetaSize < 0)
      throw ConfigError(SourceLocation{path, lineNo, 1, ""}, "expected " + std::to_string(columns) + " fields");
    try {
      TrialRecord t;
      t.index = std::stoi(f[0]);
      t.iteration = std::stoi(f[1]);
      t.success = f[2] == "1";
      t.PE = parse(f[3]);
      t.PC = parse(f[4]);
      t.PD = parse(f[5]);
      t.steps = std::stoi(f[6]);
      t.plannedSteps = std::stoi(f[7]);
      t.maxErrorNorm = parse(f[8]);
      t.rmseNorm = parse(f[9]);
      t.minCableForce = parse(f[10]);
      t.maxCableForce = parse(f[11]);
      t.stepMeanUs = parse(f[12]);
      t.stepP99Us = parse(f[13]);
      t.stepMaxUs = parse(f[14]);
      t.scoreTimeUs = parse(f[15]);
      t.wallTimeS = parse(f[16]);
      t.returnErrorNorm = parse(f[17]);
      t.theta.resize(thetaSize);
      for (int i = 0; i < thetaSize; ++i) t.theta[i] = parse(f[fixed + i]);
      t.failureReason = f.back();
      if (t.index != static_cast<int>(out.size()))
        throw ConfigError(SourceLocation{path, lineNo, 1, ""}, "trials are not numbered 0, 1, 2, ... in order");
      out.push_back(t);
    } catch (const std::logic_error&) {
      throw ConfigError(SourceLocation{path, lineNo, 1, ""}, "a field is not a number");
    }
  }
  return out;
}

namespace {

// The noise floor a learning gain is read against: P, P_E and P_C over the successful trials run
// with theta0 (their mean, sample standard deviation, minimum and maximum).
nlohmann::json theta0Spread(const std::vector<TrialRecord>& trials, const LearningResult& scores, size_t scored) {
  std::vector<const TrialRecord*> same;
  std::vector<double> P;
  for (size_t k = 0; k < scored; ++k)
    if (trials[k].success && trials[k].theta == scores.theta0 && !(trials[k].correctionMax > 0.0)) {
      same.push_back(&trials[k]);
      P.push_back(scores.evaluations[k].P);
    }
  auto spread = [&](auto value) {
    const double n = static_cast<double>(same.size());
    double mean = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (size_t i = 0; i < same.size(); ++i) {
      const double v = value(i);
      mean += v / n;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    double ss = 0.0;
    for (size_t i = 0; i < same.size(); ++i) ss += (value(i) - mean) * (value(i) - mean);
    return nlohmann::json{{"mean", toJson(mean)},
                          {"std", same.size() > 1 ? toJson(std::sqrt(ss / (n - 1.0))) : nlohmann::json(nullptr)},
                          {"min", toJson(lo)},
                          {"max", toJson(hi)}};
  };
  nlohmann::json j;
  j["count"] = same.size();
  if (same.empty()) return j;
  j["P"] = spread([&](size_t i) { return P[i]; });
  j["P_E"] = spread([&](size_t i) { return same[i]->PE; });
  j["P_C"] = spread([&](size_t i) { return same[i]->PC; });
  return j;
}

}  // namespace

nlohmann::json trialSessionJson(const Experiment& ex, const std::vector<TrialRecord>& trials,
                                const LearningResult& scores, bool finished, bool learning) {
  const LearningSettings& s = ex.learning;
  const Normalisers& norm = scores.normalisers;
  nlohmann::json j;
  j["experiment"] = ex.name;
  j["method"] = !learning ? "none"
                : s.method == LearningSettings::Method::PatternSearch ? "pattern_search" : "pso";
  j["normalisation"] = s.normalisation == LearningSettings::Normalisation::RunningBest ? "running_best"
                       : s.normalisation == LearningSettings::Normalisation::Separate  ? "separate"
                                                                                        : "initial";
  j["normalisers"] = {{"P_E", norm.E}, {"P_C", norm.C}, {"P_D", norm.D}};
  j["weights"] = {{"rho_e", s.rhoE}, {"rho_c", s.rhoC}, {"rho_d", s.rhoD}};
  int best = -1;
  nlohmann::json history = nlohmann::json::array(), list = nlohmann::json::array();
  const size_t scored = std::min(trials.size(), scores.evaluations.size());  // equal: one evaluation a trial
  for (size_t k = 0; k < scored; ++k) {
    const double p = scores.evaluations[k].P;
    if (best < 0 || p < scores.evaluations[best].P) best = static_cast<int>(k);
    nlohmann::json t = trialJson(trials[k]);
    t["P"] = toJson(p);
    if (s.reference.enabled) t["reference_learning"] = referenceJson(trials[k]);
    list.push_back(t);
  }
  for (double p : scores.PHistory) history.push_back(toJson(p));
  j["theta0"] = toJson(scores.theta0);
  j["theta_star"] = best >= 0 ? toJson(trials[best].theta) : toJson(ex.theta0);
  j["P0"] = scored == 0 ? nlohmann::json(nullptr) : toJson(scores.evaluations[0].P);
  j["P_star"] = best >= 0 ? toJson(scores.evaluations[best].P) : nlohmann::json(nullptr);
  j["P_history"] = history;
  j["theta0_trials"] = theta0Spread(trials, scores, scored);
  j["evaluations"] = trials.size();
  j["iterations"] = scores.iterationsRun;
  j["stop_reason"] = scores.stopReason;
  double wall = 0.0, score = 0.0;
  for (const auto& t : trials) {
    wall += t.wallTimeS;
    score += t.scoreTimeUs;
  }
  j["wall_time_s"] = finished ? scores.wallTimeS : wall;
  j["evaluation_time_s"] = trials.empty() ? 0.0 : wall / static_cast<double>(trials.size());
  j["theta_update_time_us"] = finished ? nlohmann::json(scores.updateTimeUs) : nlohmann::json(nullptr);
  j["score_time_us"] = trials.empty() ? 0.0 : score / static_cast<double>(trials.size());
  if (!trials.empty()) {
    j["before"] = list[0];
    j["after"] = list[best >= 0 ? best : 0];
  }
  if (s.reference.enabled) {
    const ReferenceLearningSettings& r = s.reference;
    nlohmann::json pe = nlohmann::json::array(), learned = nlohmann::json::array(), contraction = nlohmann::json::array();
    bool monotonic = true;
    int checked = 0;
    for (size_t k = 0; k < scored; ++k) {
      pe.push_back(toJson(trials[k].PE));
      learned.push_back(toJson(trials[k].learnedPE));
      contraction.push_back(toJson(trials[k].contraction));
      if (std::isfinite(trials[k].contraction)) {
        ++checked;
        monotonic = monotonic && trials[k].contraction < 1.0;
      }
    }
    j["reference_learning"] = {{"gain", toJson(r.gain)},
                               {"lead", r.lead},
                               {"q_cutoff_hz", r.qCutoffHz},
                               {"error", r.source == ReferenceLearningSettings::Source::Mocap ? "mocap" : "estimate"},
                               {"reset_on_theta", r.resetOnTheta},
                               {"P_E", pe},
                               {"learned_P_E", learned},
                               {"contraction", contraction},
                               {"contraction_checked", checked},
                               {"monotonic", checked > 0 ? nlohmann::json(monotonic) : nlohmann::json(nullptr)}};
  }
  j["trials"] = list;
  return j;
}

}  // namespace trispace
