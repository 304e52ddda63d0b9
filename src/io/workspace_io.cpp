#include "trispace/io/workspace_io.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace trispace {

namespace {

struct ConditionName {
  unsigned bit;
  const char* name;
};
constexpr ConditionName kConditionNames[] = {
    {kStatic, "static"}, {kWrenchClosure, "wrench_closure"}, {kInterference, "interference"}, {kDexterity, "dexterity"}};

void appendNumber(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

nlohmann::json rangeJson(const MetricRange& r) {
  nlohmann::json j;
  j["min"] = r.finite ? toJson(r.min) : nlohmann::json(nullptr);
  j["max"] = r.finite ? toJson(r.max) : nlohmann::json(nullptr);
  j["finite_points"] = r.finite;
  return j;
}

}  // namespace

unsigned parseConditions(const std::string& list) {
  unsigned bits = 0;
  std::istringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item == "all") {
      bits |= kAllConditions;
      continue;
    }
    bool found = false;
    for (const auto& c : kConditionNames)
      if (item == c.name) {
        bits |= c.bit;
        found = true;
      }
    if (!found)
      throw ConfigError("--conditions: unknown condition '" + item +
                        "'; expected a comma-separated list of static, wrench_closure, interference, dexterity or all");
  }
  if (bits == 0) throw ConfigError("--conditions: empty; expected for example 'static,interference'");
  return bits;
}

std::string workspaceCsvHeader(const Model& model, unsigned conditions) {
  std::string h = "index";
  for (int i = 0; i < model.n; ++i) h += ",q" + std::to_string(i + 1);
  h += ",px,py,pz";
  if (conditions & kStatic) h += ",static,capacity_margin";
  if (conditions & kWrenchClosure) h += ",wrench_closure,tension_factor";
  if (conditions & kInterference) h += ",interference_free,min_distance";
  if (conditions & kDexterity) h += ",manipulability,condition_number";
  return h + "\n";
}

void appendWorkspaceCsvRow(std::string& out, std::uint64_t index, const VecX& q, const PointResult& r,
                           unsigned conditions) {
  out += std::to_string(index);
  auto num = [&](double v) {
    out += ',';
    appendNumber(out, v);
  };
  auto flag = [&](std::uint8_t b) { out += b ? ",1" : ",0"; };
  for (Eigen::Index i = 0; i < q.size(); ++i) num(q[i]);
  for (double p : r.position) num(p);
  if (conditions & kStatic) flag(r.staticFeasible), num(r.capacityMargin);
  if (conditions & kWrenchClosure) flag(r.wrenchClosure), num(r.tensionFactor);
  if (conditions & kInterference) flag(r.interferenceFree), num(r.minDistance);
  if (conditions & kDexterity) num(r.manipulability), num(r.conditionNumber);
  out += '\n';
}

nlohmann::json workspaceSummary(const Model& model, const Grid& grid, const WorkspaceSettings& settings,
                                const WorkspaceStats& stats, const WorkspaceRunInfo& info) {
  nlohmann::json j;
  j["model"] = model.name;
  j["source"] = info.source;
  j["grid"]["spec"] = info.gridSpec;
  j["grid"]["base"] = toJson(grid.base);
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : grid.axes)
    axes.push_back({{"name", a.name}, {"dof", a.dof + 1}, {"min", a.min}, {"max", a.max}, {"count", a.count}});
  j["grid"]["axes"] = axes;
  nlohmann::json conds = nlohmann::json::array();
  for (const auto& c : kConditionNames)
    if (settings.conditions & c.bit) conds.push_back(c.name);
  j["conditions"] = conds;
  j["interference_threshold"] = settings.interferenceThreshold;
  nlohmann::json wrenches = nlohmann::json::array();
  for (const auto& w : settings.wrenches)
    wrenches.push_back({{"link", model.linkName(w.link)}, {"point", toJson(w.point)}, {"force", toJson(w.force)},
                        {"moment", toJson(w.moment)}});
  j["wrenches"] = wrenches;
  j["points"] = stats.points;
  const double n = stats.points > 0 ? static_cast<double>(stats.points) : 1.0;
  nlohmann::json frac;
  if (settings.conditions & kStatic) frac["static"] = stats.staticFeasible / n;
  if (settings.conditions & kWrenchClosure) frac["wrench_closure"] = stats.wrenchClosure / n;
  if (settings.conditions & kInterference) frac["interference_free"] = stats.interferenceFree / n;
  frac["all"] = stats.all / n;
  j["fraction"] = frac;
  nlohmann::json metrics;
  if (settings.conditions & kStatic) metrics["capacity_margin"] = rangeJson(stats.capacityMargin);
  if (settings.conditions & kWrenchClosure) metrics["tension_factor"] = rangeJson(stats.tensionFactor);
  if (settings.conditions & kInterference) metrics["min_distance"] = rangeJson(stats.minDistance);
  if (settings.conditions & kDexterity) {
    metrics["manipulability"] = rangeJson(stats.manipulability);
    metrics["condition_number"] = rangeJson(stats.conditionNumber);
  }
  j["metrics"] = metrics;
  j["wall_time_s"] = info.wallTimeS;
  j["points_per_second"] = info.wallTimeS > 0 ? stats.points / info.wallTimeS : 0.0;
  j["ranks"] = info.ranks;
  j["jobs_per_rank"] = info.jobsPerRank;
  return j;
}

}  // namespace trispace
