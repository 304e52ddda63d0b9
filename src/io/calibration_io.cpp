#include "trispace/io/calibration_io.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "csv_cells.hpp"
#include "trispace/base/errors.hpp"
#include "trispace/io/json.hpp"
#include "trispace/io/run_io.hpp"

namespace trispace {

namespace {

using csv::parseCell;
using csv::splitCsv;

struct Rows {
  std::vector<VecX> lengths, mocap, q, tensions;
  std::vector<std::string> sources;
};

void readOne(const std::string& path, const Model& model, bool wantMocap, bool wantTensions, Rows& rows) {
  std::ifstream in(path);
  if (!in) throw ConfigError(SourceLocation{path, 0, 0, ""}, "cannot read file");
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(SourceLocation{path, 1, 0, ""}, "empty file (expected a log.csv header)");
  const std::vector<std::string> header = splitCsv(line);
  auto column = [&](const std::string& name, const std::string& why) {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    throw ConfigError(SourceLocation{path, 1, 0, name}, "no column " + name + ": " + why);
  };
  std::string cables;
  for (const Cable& c : model.cables) cables += (cables.empty() ? "" : ", ") + c.name;
  std::vector<int> lm, mc, qe;
  for (const Cable& c : model.cables)
    lm.push_back(column("lm_" + c.name, "not a log of model " + model.name + " (cables " + cables +
                                            "), or a log written before measured lengths were logged"));
  for (int j = 0; j < model.n; ++j)
    qe.push_back(column("qest" + std::to_string(j + 1), "not a log of model " + model.name + " (" +
                                                            std::to_string(model.n) + " joints)"));
  if (wantMocap)
    for (const auto& l : operationalLabels(model)) mc.push_back(column("mocap_" + l, "the robot's motion capture"));
  std::vector<int> tm;
  if (wantTensions)
    for (const Cable& c : model.cables) tm.push_back(column("tm_" + c.name, "the robot's load cells"));
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty()) continue;
    const std::vector<std::string> cells = splitCsv(line);
    if (cells.size() != header.size())
      throw ConfigError(SourceLocation{path, lineNo, 0, ""}, "row has " + std::to_string(cells.size()) +
                                                                 " columns, the header " + std::to_string(header.size()));
    VecX l(model.m), x(static_cast<Eigen::Index>(mc.size())), q(model.n);
    int missing = 0;
    for (int i = 0; i < model.m; ++i) {
      l[i] = parseCell(cells[static_cast<size_t>(lm[static_cast<size_t>(i)])], path, lineNo, header[static_cast<size_t>(lm[static_cast<size_t>(i)])]);
      if (!std::isfinite(l[i])) ++missing;
    }
    if (missing == model.m) continue;  // no sample this step
    if (missing > 0)
      throw ConfigError(SourceLocation{path, lineNo, 0, ""},
                        "a NaN row: " + std::to_string(missing) + " of the " + std::to_string(model.m) +
                            " measured lengths are missing or not finite");
    for (size_t i = 0; i < mc.size(); ++i) {
      x[static_cast<Eigen::Index>(i)] = parseCell(cells[static_cast<size_t>(mc[i])], path, lineNo, header[static_cast<size_t>(mc[i])]);
      if (!std::isfinite(x[static_cast<Eigen::Index>(i)]))
        throw ConfigError(SourceLocation{path, lineNo, 0, header[static_cast<size_t>(mc[i])]}, "a NaN row: the motion capture is missing");
    }
    for (int j = 0; j < model.n; ++j) {
      q[j] = parseCell(cells[static_cast<size_t>(qe[static_cast<size_t>(j)])], path, lineNo, header[static_cast<size_t>(qe[static_cast<size_t>(j)])]);
      if (!std::isfinite(q[j]))
        throw ConfigError(SourceLocation{path, lineNo, 0, header[static_cast<size_t>(qe[static_cast<size_t>(j)])]}, "a NaN row: the estimate is not finite");
    }
    VecX tension(static_cast<Eigen::Index>(tm.size()));
    for (size_t i = 0; i < tm.size(); ++i)
      tension[static_cast<Eigen::Index>(i)] = parseCell(cells[static_cast<size_t>(tm[i])], path, lineNo, header[static_cast<size_t>(tm[i])]);
    rows.tensions.push_back(tension);
    rows.lengths.push_back(l);
    rows.mocap.push_back(x);
    rows.q.push_back(q);
    rows.sources.push_back(path + ":" + std::to_string(lineNo));
  }
}

bool hasColumn(const std::string& path, const std::string& first) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) return false;
  const auto header = splitCsv(line);
  for (const auto& h : header)
    if (h == first) return true;
  return false;
}

}  // namespace

CalibrationSamples readCalibrationLogs(const std::vector<std::string>& paths, const Model& model, int maxSamples) {
  if (paths.empty()) throw ConfigError("calibrate: no log given");
  bool mocap = model.r > 0;
  bool tensions = model.m > 0;
  for (const auto& p : paths) {
    mocap = mocap && hasColumn(p, "mocap_" + operationalLabels(model).front());
    tensions = tensions && hasColumn(p, "tm_" + model.cables.front().name);
  }
  Rows rows;
  for (const auto& p : paths) {
    const size_t before = rows.lengths.size();
    readOne(p, model, mocap, tensions, rows);
    if (rows.lengths.size() == before)
      throw ConfigError(SourceLocation{p, 0, 0, ""}, "no samples: every row's measured lengths are empty (a run with "
                                                     "sensing.perfect measures nothing)");
  }
  const size_t total = rows.lengths.size();
  const size_t keep = maxSamples > 0 ? std::min(total, static_cast<size_t>(maxSamples)) : total;
  CalibrationSamples s;
  s.lengths.resize(static_cast<Eigen::Index>(keep), model.m);
  s.mocap.resize(static_cast<Eigen::Index>(keep), mocap ? model.r : 0);
  s.qInitial.resize(static_cast<Eigen::Index>(keep), model.n);
  s.tensions.resize(static_cast<Eigen::Index>(keep), tensions ? model.m : 0);
  for (size_t k = 0; k < keep; ++k) {
    const size_t i = keep > 1 ? k * (total - 1) / (keep - 1) : 0;
    const auto K = static_cast<Eigen::Index>(k);
    s.lengths.row(K) = rows.lengths[i].transpose();
    if (mocap) s.mocap.row(K) = rows.mocap[i].transpose();
    s.qInitial.row(K) = rows.q[i].transpose();
    if (tensions) s.tensions.row(K) = rows.tensions[i].transpose();
    s.sources.push_back(rows.sources[i]);
  }
  return s;
}

nlohmann::json calibrationJson(const Model& model, const CalibrationResult& r) {
  nlohmann::json out;
  out["model"] = model.name;
  out["samples"] = r.samples;
  out["slack_lengths_left_out"] = r.slackLengths;
  out["iterations"] = r.iterations;
  out["converged"] = r.converged;
  out["length_sigma"] = r.lengthSigma;
  out["mocap_sigma"] = r.mocapSigma;
  out["variance_factor"] = r.varianceFactor;
  out["identified_dimension"] = r.identified.cols();
  nlohmann::json params = nlohmann::json::array();
  for (const auto& p : r.parameters)
    params.push_back({{"name", p.name},
                      {"prior", p.prior},
                      {"estimate", p.estimate},
                      {"change", p.estimate - p.prior},
                      {"sigma", p.sigma},
                      {"noise_sigma", p.noiseSigma},
                      {"identifiable", p.identifiable}});
  out["parameters"] = params;
  nlohmann::json held = nlohmann::json::array();
  for (const auto& d : r.held) {
    nlohmann::json combo = nlohmann::json::object();
    for (Eigen::Index i = 0; i < d.vector.size(); ++i)
      if (std::abs(d.vector[i]) > 0.1) combo[r.parameters[static_cast<size_t>(i)].name] = d.vector[i];
    held.push_back({{"singular_value", d.singularValue},
                    {"sigma", std::isfinite(d.sigma) ? nlohmann::json(d.sigma) : nlohmann::json("inf")},
                    {"combination", combo}});
  }
  out["held_directions"] = held;
  nlohmann::json cables = nlohmann::json::object();
  for (int i = 0; i < model.m; ++i)
    cables[model.cables[static_cast<size_t>(i)].name] = {{"rms_before", r.lengthRmsBefore[i]}, {"rms_after", r.lengthRms[i]}};
  out["length_residuals"] = cables;
  if (r.mocapRms.size() > 0) {
    const auto labels = operationalLabels(model);
    nlohmann::json m = nlohmann::json::object();
    for (Eigen::Index i = 0; i < r.mocapRms.size(); ++i)
      m[labels[static_cast<size_t>(i)]] = {{"rms_before", r.mocapRmsBefore[i]}, {"rms_after", r.mocapRms[i]}};
    out["mocap_residuals"] = m;
  }
  return out;
}

}  // namespace trispace
