#include "trispace/io/replay.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "trispace/control/geometry.hpp"
#include "trispace/io/json.hpp"
#include "trispace/io/model_io.hpp"
#include "trispace/kinematics/kinematics.hpp"
#include "trispace/model/data.hpp"

namespace trispace {

namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> splitCsvLine(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

double parseCell(const std::string& text) {
  if (text.empty()) return kNaN;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() ? v : kNaN;
}

// Positions to 0.01 mm and plotted values to 5 significant digits: what a page can show, at a
// third of the size of full precision.
double position(double v) { return std::round(v * 1e5) / 1e5; }

nlohmann::json significant(double v) {
  if (!std::isfinite(v)) return nullptr;
  char text[32];
  std::snprintf(text, sizeof text, "%.5g", v);
  return std::strtod(text, nullptr);
}

void pushPoint(nlohmann::json& flat, const Vec3& p, Vec3& lo, Vec3& hi) {
  for (int a = 0; a < 3; ++a) flat.push_back(position(p[a]));
  lo = lo.cwiseMin(p);
  hi = hi.cwiseMax(p);
}

// The closest cable-link pair of a pose: over every cable segment and every link the cable is not
// attached to (a cable touches its own links by construction), as the interference term pairs them.
struct ClosestPair {
  double distance = std::numeric_limits<double>::infinity();
  int cable = -1, link = 0;  // cable index, 1-based link number
  Vec3 onCable = Vec3::Zero(), onLink = Vec3::Zero();
};

ClosestPair closestCableLink(const Model& model, const Data& data, const std::vector<Vec3>& linkEnds) {
  ClosestPair best;
  for (int c = 0; c < model.m; ++c) {
    const auto& points = model.cables[static_cast<size_t>(c)].attachments;
    const int first = data.cableFirstAttachment[static_cast<size_t>(c)];
    for (int l = 1; l <= model.numLinks(); ++l) {
      if (std::any_of(points.begin(), points.end(), [&](const Attachment& a) { return a.link == l; })) continue;
      for (size_t s = 0; s + 1 < points.size(); ++s) {
        const SegmentDistance d =
            segmentDistance(data.attachmentWorld[static_cast<size_t>(first) + s],
                            data.attachmentWorld[static_cast<size_t>(first) + s + 1], data.o[static_cast<size_t>(l - 1)],
                            linkEnds[static_cast<size_t>(l - 1)]);
        if (d.distance < best.distance) best = {d.distance, c, l, d.onFirst, d.onSecond};
      }
    }
  }
  return best;
}

// Evenly spaced rows, the first and the last always among them.
std::vector<int> sampleRows(int rows, int maxFrames) {
  const int frames = std::min(rows, std::max(2, maxFrames));
  std::vector<int> out(static_cast<size_t>(frames));
  for (int i = 0; i < frames; ++i)
    out[static_cast<size_t>(i)] =
        static_cast<int>(std::lround(static_cast<double>(i) * (rows - 1) / static_cast<double>(frames - 1)));
  return out;
}

// "q<i>" (1-based), built by appending: GCC 12 warns falsely (-Wrestrict) on "q" + std::string.
std::string jointColumn(int i) {
  std::string name = "q";
  name += std::to_string(i);
  return name;
}

int requireColumn(const RunLogTable& log, const std::string& name, const std::string& source, const std::string& why) {
  const int c = log.column(name);
  if (c < 0) throw ConfigError(source + "/log.csv: no column '" + name + "' (" + why + ")");
  return c;
}

// The norm over the rows of the given columns that exist, per sampled row.
nlohmann::json normSeries(const RunLogTable& log, const std::vector<int>& columns, const std::vector<int>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (int k : rows) {
    double sum = 0.0;
    for (int c : columns) sum += log.values(k, c) * log.values(k, c);
    out.push_back(significant(std::sqrt(sum)));
  }
  return out;
}

nlohmann::json columnSeries(const RunLogTable& log, int column, const std::vector<int>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (int k : rows) out.push_back(significant(log.values(k, column)));
  return out;
}

nlohmann::json series(const std::string& key, const std::string& label, const std::string& unit, nlohmann::json values) {
  return {{"key", key}, {"label", label}, {"unit", unit}, {"values", std::move(values)}};
}

// A replay needs motion: at least two rows. A run that failed at its first step has one.
void requireMotion(const RunLogTable& log, const nlohmann::json& summary, const std::string& source) {
  if (log.rows() >= 2) return;
  const bool failed = summary.is_object() && !summary.value("success", true);
  std::ostringstream why;
  why << source << ": ";
  if (failed) {
    why << "the run failed at its first step";
    if (summary.contains("failure_time") && summary["failure_time"].is_number())
      why << " (t = " << summary["failure_time"].get<double>() << " s)";
    if (summary.contains("failure_reason") && summary["failure_reason"].is_string())
      why << ": " << summary["failure_reason"].get<std::string>();
    why << "; there is no motion to replay (summary.json has the run's outcome, `trispace plot` its first step)";
  } else {
    why << "log.csv has " << log.rows() << " row(s); a replay needs at least two";
  }
  throw ConfigError(why.str());
}

nlohmann::json readJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(path + ": not valid JSON (" + e.what() + ")");
  }
}

nlohmann::json replayRunDirectory(const std::string& dir, const ReplayOptions& options, const std::string& label) {
  const std::string logPath = dir + "/log.csv";
  std::error_code ec;  // each test below is false for a path the file system rejects (too long, a loop)
  if (!fs::is_regular_file(logPath, ec))
    throw ConfigError(dir + ": no log.csv, so nothing to replay (a run directory holds log.csv, summary.json "
                            "and model.yaml, as `trispace simulate` writes them)");
  const nlohmann::json summary = readJsonFile(dir + "/summary.json");
  const RunLogTable log = readRunLog(logPath);
  requireMotion(log, summary, dir);
  const std::string modelPath = options.modelPath.empty() ? dir + "/model.yaml" : options.modelPath;
  if (!fs::is_regular_file(modelPath, ec))
    throw ConfigError(dir + ": no model.yaml beside log.csv (runs written before the replay existed lack it): "
                            "run the experiment again, or name the model with --model FILE");
  const Model model = loadModel(modelPath);
  nlohmann::json run = replayRun(model, log, summary, options, dir);
  run["label"] = label;
  return run;
}

}  // namespace

int RunLogTable::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

RunLogTable readRunLog(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(SourceLocation{path, 0, 0, ""}, "cannot read file");
  RunLogTable table;
  std::string line;
  if (!std::getline(in, line) || (table.names = splitCsvLine(line)).empty())
    throw ConfigError(SourceLocation{path, 1, 0, ""}, "empty file (expected a header line)");
  const int status = table.column("status");
  std::vector<std::vector<double>> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const auto cells = splitCsvLine(line);
    if (cells.size() != table.names.size())
      throw ConfigError(SourceLocation{path, number, 0, ""}, "expected " + std::to_string(table.names.size()) +
                                                                 " cells as in the header, got " +
                                                                 std::to_string(cells.size()));
    std::vector<double> values(cells.size());
    for (size_t j = 0; j < cells.size(); ++j) values[j] = static_cast<int>(j) == status ? kNaN : parseCell(cells[j]);
    if (status >= 0) table.status.push_back(cells[static_cast<size_t>(status)]);
    rows.push_back(std::move(values));
  }
  table.values.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(table.names.size()));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j)
      table.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  return table;
}

nlohmann::json replayRun(const Model& model, const RunLogTable& log, const nlohmann::json& summary,
                         const ReplayOptions& options, const std::string& source) {
  requireMotion(log, summary, source);
  const bool failed = summary.is_object() && !summary.value("success", true);
  const int tColumn = requireColumn(log, "t", source, "is this a trispace log?");
  std::vector<int> qColumns;
  for (int i = 0; i < model.n; ++i)
    qColumns.push_back(requireColumn(log, jointColumn(i + 1), source,
                                     "the model " + model.name + " has " + std::to_string(model.n) + " joints"));
  if (log.column(jointColumn(model.n + 1)) >= 0)
    throw ConfigError(source + "/log.csv: more joint columns than the " + std::to_string(model.n) + " of the model " +
                      model.name + " (is model.yaml this run's model?)");

  const std::vector<int> rows = sampleRows(log.rows(), options.maxFrames);
  Data data(model);
  VecX q(model.n);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  nlohmann::json t = nlohmann::json::array(), joints = nlohmann::json::array(), ends = nlohmann::json::array(),
                 attachments = nlohmann::json::array(), forces = nlohmann::json::array(),
                 closest = nlohmann::json::array(), closestPair = nlohmann::json::array(),
                 closestDistance = nlohmann::json::array();
  std::vector<Vec3> linkEnds(static_cast<size_t>(model.numLinks()));
  struct Path {
    const OperationalSpace* space;
    std::array<int, 3> reference;  // xd_ column per axis, -1 where the space does not track it
    nlohmann::json actual = nlohmann::json::array(), desired = nlohmann::json::array();
  };
  std::vector<Path> paths;
  for (const auto& op : model.opSpaces) {
    if (op.kind == OpSpaceKind::Orientation) continue;
    const std::string prefix = model.opSpaces.size() > 1 ? op.name + "." : "";
    Path path{&op, {-1, -1, -1}};
    for (int a = 0; a < 3; ++a)
      if (op.axes[a] || op.kind == OpSpaceKind::Pose) path.reference[a] = log.column("xd_" + prefix + "xyz"[a]);
    paths.push_back(std::move(path));
  }
  std::vector<int> forceColumns;
  for (const auto& c : model.cables) forceColumns.push_back(log.column("f_" + c.name));

  for (int k : rows) {
    for (int i = 0; i < model.n; ++i) q[i] = log.values(k, qColumns[static_cast<size_t>(i)]);
    if (!q.allFinite()) continue;  // a diverged run's last rows: nothing to draw
    linkPoses(model, data, q);
    cableLengths(model, data);
    t.push_back(significant(log.values(k, tColumn)));
    for (int l = 0; l < model.numLinks(); ++l) {
      linkEnds[static_cast<size_t>(l)] = pointWorld(data, l + 1, model.links[static_cast<size_t>(l)].end);
      pushPoint(joints, data.o[static_cast<size_t>(l)], lo, hi);
      pushPoint(ends, linkEnds[static_cast<size_t>(l)], lo, hi);
    }
    const ClosestPair pair = closestCableLink(model, data, linkEnds);
    if (pair.cable >= 0) {
      pushPoint(closest, pair.onCable, lo, hi);
      pushPoint(closest, pair.onLink, lo, hi);
      closestPair.push_back({pair.cable, pair.link});
      closestDistance.push_back(significant(pair.distance));
    }
    for (const Vec3& p : data.attachmentWorld) pushPoint(attachments, p, lo, hi);
    for (int c : forceColumns) forces.push_back(c >= 0 ? significant(log.values(k, c)) : nlohmann::json(nullptr));
    for (Path& path : paths) {
      const Vec3 actual = pointWorld(data, path.space->link, path.space->offset);
      Vec3 desired = actual;  // axes the space does not track follow the arm
      for (int a = 0; a < 3; ++a)
        if (path.reference[a] >= 0 && std::isfinite(log.values(k, path.reference[a])))
          desired[a] = log.values(k, path.reference[a]);
      pushPoint(path.actual, actual, lo, hi);
      pushPoint(path.desired, desired, lo, hi);
    }
  }
  if (t.size() < 2) throw ConfigError(source + "/log.csv: fewer than two rows with finite joint positions q");

  // Sampled rows whose q was finite: the time series follow the same frames.
  std::vector<int> drawn;
  for (int k : rows) {
    bool finite = true;
    for (int c : qColumns) finite = finite && std::isfinite(log.values(k, c));
    if (finite) drawn.push_back(k);
  }
  std::vector<int> positionErrors, orientationErrors;
  for (size_t j = 0; j < log.names.size(); ++j) {
    const std::string& name = log.names[j];
    if (name.rfind("e_", 0) != 0) continue;
    const char axis = name.back();
    (axis == 'a' || axis == 'b' || axis == 'g' ? orientationErrors : positionErrors).push_back(static_cast<int>(j));
  }
  nlohmann::json plots = nlohmann::json::array();
  if (!positionErrors.empty())
    plots.push_back(series("error", "tracking error ‖e_p‖", "m", normSeries(log, positionErrors, drawn)));
  if (!orientationErrors.empty())
    plots.push_back(series("error_o", "orientation error ‖e_o‖", "rad", normSeries(log, orientationErrors, drawn)));
  if (const int c = log.column("K"); c >= 0) plots.push_back(series("K", "manipulability K(q)", "", columnSeries(log, c, drawn)));
  // The interference term's own delta_min when the run had one (its pairs, at the estimate), else
  // the distance of the closest cable-link pair drawn in the scene.
  nlohmann::json logged = log.column("dmin") >= 0 ? columnSeries(log, log.column("dmin"), drawn) : nlohmann::json();
  if (std::any_of(logged.begin(), logged.end(), [](const nlohmann::json& v) { return v.is_number(); }))
    plots.push_back(series("dmin", "smallest cable-link distance δ_min", "m", std::move(logged)));
  else if (!closestDistance.empty())
    plots.push_back(series("dmin", "closest cable-link distance", "m", closestDistance));

  nlohmann::json run;
  run["experiment"] = summary.is_object() ? summary.value("experiment", model.name) : model.name;
  run["model"] = model.name;
  run["success"] = !failed;
  run["failure_reason"] = failed ? summary.value("failure_reason", nlohmann::json(nullptr)) : nlohmann::json(nullptr);
  run["failure_time"] = failed ? summary.value("failure_time", nlohmann::json(nullptr)) : nlohmann::json(nullptr);
  run["steps"] = log.rows();
  run["frames"] = t.size();
  nlohmann::json links = nlohmann::json::array();
  for (const auto& l : model.links) links.push_back({{"name", l.name}, {"parent", l.parent}});
  run["links"] = links;
  nlohmann::json cables = nlohmann::json::array();
  for (const auto& c : model.cables) {
    nlohmann::json on = nlohmann::json::array();
    for (const auto& a : c.attachments) on.push_back(a.link);
    cables.push_back({{"name", c.name}, {"f_min", c.fMin}, {"f_max", c.fMax}, {"links", on}});
  }
  run["cables"] = cables;
  run["t"] = std::move(t);
  run["joints"] = std::move(joints);
  run["ends"] = std::move(ends);
  run["attachments"] = std::move(attachments);
  run["forces"] = std::move(forces);
  run["closest"] = std::move(closest);            // per frame: the point on the cable, then on the link
  run["closest_pair"] = std::move(closestPair);   // per frame: [cable index, link number]
  run["closest_distance"] = std::move(closestDistance);
  nlohmann::json pathJson = nlohmann::json::array();
  for (Path& path : paths)
    pathJson.push_back(
        {{"name", path.space->name}, {"actual", std::move(path.actual)}, {"reference", std::move(path.desired)}});
  run["paths"] = pathJson;
  run["series"] = plots;
  run["box"] = {{"min", {position(lo[0]), position(lo[1]), position(lo[2])}},
                {"max", {position(hi[0]), position(hi[1]), position(hi[2])}}};
  return run;
}

nlohmann::json replayDirectory(const std::string& directory, const ReplayOptions& options) {
  std::error_code ec;  // each test below is false for a path the file system rejects (too long, a loop)
  if (!fs::is_directory(directory, ec)) throw ConfigError(directory + ": no such directory");
  const bool hasLog = fs::is_regular_file(directory + "/log.csv", ec);
  const bool learn = !hasLog && (fs::is_regular_file(directory + "/learn.json", ec) ||
                                 (fs::is_directory(directory + "/before", ec) && fs::is_directory(directory + "/after", ec)));
  nlohmann::json out;
  if (!learn) {
    nlohmann::json run = replayRunDirectory(directory, options, "run");
    out["kind"] = "run";
    out["title"] = run["experiment"];
    out["runs"] = nlohmann::json::array({std::move(run)});
    return out;
  }
  const nlohmann::json summary = readJsonFile(directory + "/learn.json");
  out["kind"] = "learn";
  out["title"] = summary.is_object() ? summary.value("experiment", fs::path(directory).filename().string())
                                     : fs::path(directory).filename().string();
  out["runs"] = nlohmann::json::array();
  for (const char* which : {"before", "after"}) {
    nlohmann::json run = replayRunDirectory(directory + "/" + which, options, which);
    const char* key = std::string(which) == "before" ? "P0" : "P_star";
    run["P"] = summary.is_object() ? summary.value(key, nlohmann::json(nullptr)) : nlohmann::json(nullptr);
    out["runs"].push_back(std::move(run));
  }
  return out;
}

}  // namespace trispace
