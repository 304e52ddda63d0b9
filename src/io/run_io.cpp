#include "trispace/io/run_io.hpp"

#include "trispace/io/log_writer.hpp"
#include "trispace/io/model_io.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>

namespace trispace {

namespace {

std::ofstream openForWriting(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw ConfigError(SourceLocation{path, 0, 0, ""}, "cannot write file");
  out << std::setprecision(10);
  return out;
}

}  // namespace

std::vector<std::string> operationalLabels(const Model& model) {
  std::vector<std::string> labels;
  static const char* pos[3] = {"x", "y", "z"};
  static const char* ori[3] = {"a", "b", "g"};
  for (const auto& op : model.opSpaces) {
    const std::string prefix = model.opSpaces.size() > 1 ? op.name + "." : "";
    if (op.kind != OpSpaceKind::Orientation)
      for (int a = 0; a < 3; ++a)
        if (op.axes[a]) labels.push_back(prefix + pos[a]);
    if (op.kind != OpSpaceKind::Position)
      for (const char* a : ori) labels.push_back(prefix + a);
  }
  return labels;
}

nlohmann::json runSummary(const Experiment& experiment, const VecX& theta, const RunResult& result) {
  const Model& model = *experiment.model;
  const RunMetrics& m = result.metrics;
  nlohmann::json s;
  s["experiment"] = experiment.name;
  s["model"] = model.name;
  s["success"] = result.success;
  s["failure_reason"] = result.success ? nlohmann::json(nullptr) : nlohmann::json(result.failureReason);
  s["failure_time"] = toJson(result.failureTime);
  nlohmann::json rmse = nlohmann::json::object();
  const auto labels = operationalLabels(model);
  for (size_t i = 0; i < labels.size(); ++i) rmse[labels[i]] = toJson(m.rmse[static_cast<Eigen::Index>(i)]);
  s["rmse"] = rmse;
  s["avg_cable_force_norm"] = toJson(m.avgCableForceNorm);
  s["avg_direct_actuation_norm"] = model.p > 0 ? toJson(m.avgDirectNorm) : nlohmann::json(nullptr);
  s["min_manipulability"] = toJson(m.minManipulability);
  s["min_interference_distance"] = toJson(m.minDistance);
  s["controller_time_us"] = {{"mean", toJson(m.stepMeanUs)},
                             {"p50", toJson(m.stepP50Us)},
                             {"p99", toJson(m.stepP99Us)},
                             {"max", toJson(m.stepMaxUs)}};
  s["steps"] = m.steps;
  s["qp_failures"] = m.qpFailures;
  nlohmann::json status;
  for (int k = 0; k < kStepStatusCount; ++k)
    status[stepStatusName(static_cast<StepStatus>(k))] = m.statusCounts[static_cast<size_t>(k)];
  s["step_status"] = status;
  s["wall_time_s"] = result.wallTimeS;
  s["frequency_hz"] = experiment.run.frequency;
  s["theta"] = toJson(theta);
  s["performance"] = {{"P_E", m.PE}, {"P_C", m.PC}, {"P_D", m.PD}};
  // What the plots draw limits from.
  nlohmann::json actuators = nlohmann::json::array();
  for (int i = 0; i < model.m; ++i)
    actuators.push_back({{"name", "f_" + model.cables[i].name}, {"min", model.aMin[i]}, {"max", model.aMax[i]}});
  for (int j = 0; j < model.p; ++j)
    actuators.push_back({{"name", "tau" + std::to_string(model.activeDofs[j] + 1)},
                         {"min", model.aMin[model.m + j]},
                         {"max", model.aMax[model.m + j]}});
  s["actuators"] = actuators;
  const InterferenceSettings& inter = experiment.controller.interference;
  if (inter.common.enabled)
    s["interference"] = {{"buffer", inter.buffer}, {"hard_limit", inter.hardLimit}, {"pairs", inter.pairs.size()}};
  return s;
}

void writeJson(const std::string& path, const nlohmann::json& value) {
  std::ofstream out = openForWriting(path);
  out << value.dump(2) << "\n";
}

void writeLogCsv(const std::string& path, const Experiment& experiment, const RunResult& result) {
  const RunLog& log = result.log;
  CsvLogWriter writer(path, experiment);
  writer.begin(log.rows);
  VecX xd, x, e, q, qdot, qEst, qdd, a, pairs;
  StepRecord rec;
  rec.xd = &xd;
  rec.x = &x;
  rec.e = &e;
  rec.q = &q;
  rec.qdot = &qdot;
  rec.qEst = &qEst;
  rec.qdd = &qdd;
  rec.a = &a;
  rec.pairDistances = log.pairDistance.cols() > 0 ? &pairs : nullptr;
  for (int k = 0; k < log.rows; ++k) {
    rec.k = k;
    rec.t = log.t[k];
    xd = log.xd.row(k).transpose();
    x = log.x.row(k).transpose();
    e = log.e.row(k).transpose();
    q = log.q.row(k).transpose();
    qdot = log.qdot.row(k).transpose();
    qEst = log.qEst.row(k).transpose();
    qdd = log.qdd.row(k).transpose();
    a = log.a.row(k).transpose();
    if (rec.pairDistances) pairs = log.pairDistance.row(k).transpose();
    rec.K = log.K[k];
    rec.dmin = log.dmin[k];
    rec.status = log.status[k];
    rec.stepTimeUs = log.stepTimeUs[k];
    writer.record(rec);
  }
  writer.end(log.rows);
}

void writeRunModel(const std::string& directory, const Model& model) {
  saveModelYaml(model, directory + "/model.yaml");
}

void createOutputDirectory(const std::string& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw ConfigError(SourceLocation{directory, 0, 0, ""}, "cannot create directory: " + ec.message());
}

void writeRunOutputs(const std::string& directory, const Experiment& experiment, const VecX& theta,
                     const RunResult& result) {
  createOutputDirectory(directory);
  writeLogCsv(directory + "/log.csv", experiment, result);
  writeJson(directory + "/summary.json", runSummary(experiment, theta, result));
  writeRunModel(directory, *experiment.model);
}

}  // namespace trispace
