#include "trispace/io/study_io.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "yaml_node.hpp"

namespace trispace {

namespace {

using io::ErrorKind;
using io::YamlNode;

PaperRow readPaper(const YamlNode& node) {
  node.allowKeys({"rmse_before", "rmse_after", "force_before", "force_after", "direct_before", "direct_after",
                  "controller_time", "net_time", "failed_before"});
  PaperRow p;
  if (node.has("rmse_before")) p.rmseBefore = node["rmse_before"].asVector(3);
  if (node.has("rmse_after")) p.rmseAfter = node["rmse_after"].asVector(3);
  auto opt = [&](const char* key, std::optional<double>& out) {
    if (node.has(key)) out = node[key].asDouble();
  };
  opt("force_before", p.forceBefore);
  opt("force_after", p.forceAfter);
  opt("direct_before", p.directBefore);
  opt("direct_after", p.directAfter);
  opt("controller_time", p.controllerTime);
  opt("net_time", p.netTime);
  if (node.has("failed_before")) p.failedBefore = node["failed_before"].asBool();
  return p;
}

std::string fmt(double v, int precision = 3, bool scientific = true) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  if (scientific) s << std::scientific;
  s << std::setprecision(precision - 1) << v;
  return s.str();
}

std::string fmtOpt(const std::optional<double>& v, bool scientific = false) {
  return v ? fmt(*v, 3, scientific) : "-";
}

}  // namespace

Study loadStudy(const std::string& path) {
  const YamlNode root = YamlNode::loadFile(path, ErrorKind::Config);
  root.allowKeys({"name", "description", "rows"});
  Study study;
  study.sourcePath = path;
  study.name = root.has("name") ? root["name"].asString() : std::filesystem::path(path).stem().string();
  if (root.has("description")) study.description = root["description"].asString();
  const std::string base = std::filesystem::path(path).parent_path().string();
  const YamlNode rows = root["rows"];
  if (rows.size() == 0) rows.fail("a study needs at least one row");
  for (size_t i = 0; i < rows.size(); ++i) {
    const YamlNode r = rows.at(i);
    r.allowKeys({"name", "robot", "trajectory", "experiment", "set", "paper", "learn"});
    StudyRow row;
    row.name = r["name"].asString();
    row.robot = r.has("robot") ? r["robot"].asString() : row.name;
    row.trajectory = r.has("trajectory") ? r["trajectory"].asString() : "";
    const std::string exp = r["experiment"].asString();
    row.experimentPath = std::filesystem::path(exp).is_absolute()
                             ? exp
                             : (std::filesystem::path(base.empty() ? "." : base) / exp).lexically_normal().string();
    std::error_code ec;  // a name too long for the file system is an error here, not a throw (fuzz_study)
    if (!std::filesystem::exists(row.experimentPath, ec))
      r["experiment"].fail((ec ? ec.message() + ": " : "no such file: ") + row.experimentPath);
    if (r.has("set")) {
      const YamlNode set = r["set"];
      for (size_t k = 0; k < set.size(); ++k) row.overrides.push_back(set.at(k).asString());
    }
    if (r.has("paper")) row.paper = readPaper(r["paper"]);
    if (r.has("learn")) row.learn = r["learn"].asBool();
    for (const auto& other : study.rows)
      if (other.name == row.name) r["name"].fail("duplicate row name '" + row.name + "'");
    study.rows.push_back(row);
  }
  return study;
}

namespace {
// A text field of the CSV (RFC 4180): quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}
}  // namespace

StudyTableLines studyTableLines(const StudyRowResult& r) {
  StudyTableLines lines;
  {
    std::ostringstream s;
    s << std::setprecision(6);
    const RunMetrics& b = r.outputs.before.metrics;
    const RunMetrics& a = r.outputs.after.metrics;
    auto val = [&](double v) -> std::string { return std::isfinite(v) ? std::to_string(v) : ""; };
    const bool learned = r.outputs.learned;  // else the after columns stay empty
    s << csvField(r.row.robot) << "," << csvField(r.row.trajectory) << "," << r.outputs.before.success << ","
      << (learned ? std::to_string(r.outputs.after.success) : "");
    for (const RunMetrics* m : {&b, &a})
      for (int i = 0; i < 3; ++i) s << "," << (i < m->rmse.size() && (learned || m == &b) ? val(m->rmse[i]) : "");
    s << "," << val(b.avgCableForceNorm) << "," << (learned ? val(a.avgCableForceNorm) : "") << ","
      << val(b.avgDirectNorm) << "," << (learned ? val(a.avgDirectNorm) : "") << "," << val(b.stepMeanUs * 1e-6)
      << "," << val(r.outputs.before.wallTimeS) << ","
      << val(r.outputs.learning.wallTimeS) << ","
      << val(r.outputs.learning.P0) << "," << val(r.outputs.learning.PStar) << "," << r.outputs.learning.evaluations.size()
      << "\n";
    lines.csv = s.str();
  }
  std::ostringstream s;
  const RunResult& before = r.outputs.before;
  const RunResult& after = r.outputs.after;
  auto rmse = [&](const RunResult& run, const std::optional<VecX>& paper, bool paperFailed) {
    std::string ours;
    if (!run.success) ours = "Fail (t = " + fmt(run.failureTime, 3, false) + " s)";
    else
      for (int i = 0; i < 3 && i < run.metrics.rmse.size(); ++i) ours += (i ? ", " : "") + fmt(run.metrics.rmse[i]);
    std::string theirs = paperFailed ? "Fail" : "-";
    if (paper && !paperFailed) theirs = fmt((*paper)[0]) + ", " + fmt((*paper)[1]) + ", " + fmt((*paper)[2]);
    return ours + " / " + theirs;
  };
  auto num = [&](const RunResult& run, double ours, const std::optional<double>& paper, bool paperFailed) {
    const std::string o = run.success ? fmt(ours, 3, false) : "Fail";
    return o + " / " + (paperFailed ? std::string("Fail") : fmtOpt(paper));
  };
  const bool direct = r.experiment.model->p > 0, learned = r.outputs.learned;
  const std::string notLearned = "not learned";
  s << "| " << r.row.robot << " | " << r.row.trajectory << " | " << rmse(before, r.row.paper.rmseBefore, r.row.paper.failedBefore)
    << " | " << (learned ? rmse(after, r.row.paper.rmseAfter, false) : notLearned) << " | "
    << num(before, before.metrics.avgCableForceNorm, r.row.paper.forceBefore, false) << " | "
    << (learned ? num(after, after.metrics.avgCableForceNorm, r.row.paper.forceAfter, false) : notLearned) << " | "
    << (direct ? num(before, before.metrics.avgDirectNorm, r.row.paper.directBefore, r.row.paper.failedBefore) : "- / -")
    << " | "
    << (!learned ? notLearned : direct ? num(after, after.metrics.avgDirectNorm, r.row.paper.directAfter, false) : "- / -")
    << " | "
    << fmt(before.metrics.stepMeanUs * 1e-6, 2) << " / " << fmtOpt(r.row.paper.controllerTime) << " | "
    << fmt(before.wallTimeS, 3, false) << " / " << fmtOpt(r.row.paper.netTime) << " | "
    << fmt(r.outputs.learning.wallTimeS, 3, false) << " |\n";
  lines.markdown = s.str();
  if (learned)
    lines.learning = "- " + r.row.robot + " " + r.row.trajectory + ": " + fmt(r.outputs.learning.P0, 4, false) + " -> " +
                     fmt(r.outputs.learning.PStar, 4, false) + " (" +
                     std::to_string(r.outputs.learning.evaluations.size()) + " evaluations, " +
                     fmt(r.outputs.learning.wallTimeS, 3, false) + " s)\n";
  else
    lines.learning = "- " + r.row.robot + " " + r.row.trajectory + ": not learned (`learn: false`: theta0 only)\n";
  return lines;
}

std::string studyTableCsv(const std::vector<StudyTableLines>& rows) {
  std::string s =
      "robot,trajectory,success_before,success_after,rmse_x_before,rmse_y_before,rmse_z_before,rmse_x_after,"
      "rmse_y_after,rmse_z_after,force_before,force_after,direct_before,direct_after,controller_time_s,"
      "net_time_s,learning_time_s,P0,P_star,evaluations\n";
  for (const auto& r : rows) s += r.csv;
  return s;
}

std::string studyTableMarkdown(const Study& study, const std::vector<StudyTableLines>& rows, double wallTimeS) {
  std::ostringstream s;
  s << "# " << study.name << "\n\n";
  if (!study.description.empty()) s << study.description << "\n\n";
  s << "Each cell: ours / the paper's. RMSE in m; forces in N (direct actuation in N or N m); controller time: "
       "mean per control step; net time: one whole run of the trajectory (ours: wall time on this machine, "
       "including the simulated plant); learning: the whole learning run.\n\n";
  s << "| Robot | Trajectory | RMSE before (x, y, z) | RMSE after (x, y, z) | Cable force before | Cable force after | "
       "Direct before | Direct after | Controller time (s) | Net time (s) | Learning (s) |\n";
  s << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) s << r.markdown;
  s << "\nLearning: P(theta0) -> P(theta*) per row (lower is better; evaluations):\n\n";
  for (const auto& r : rows) s << r.learning;
  s << "\nWhole study: " << fmt(wallTimeS, 4, false) << " s wall time.\n";
  return s.str();
}

}  // namespace trispace
