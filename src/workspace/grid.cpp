#include "trispace/workspace/grid.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace trispace {

namespace {

[[noreturn]] void fail(const std::string& part, const std::string& why) {
  throw ConfigError("--grid: '" + part + "': " + why);
}

double number(const std::string& part, const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
    fail(part, "'" + text + "' is not a number");
  return v;
}

int countOf(const std::string& part, const std::string& text) {
  const double v = number(part, text);
  if (v < 1 || v != std::floor(v) || v > 1e9) fail(part, "the count '" + text + "' must be a whole number >= 1");
  return static_cast<int>(v);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// For a single-body robot whose joint is its pose: the dof of x, y, z (translations) or a, b, c
// (rotations about x, y, z); -1 when the name is not one of these or the robot is not such a body.
int poseDof(const Model& model, const std::string& name) {
  static const std::string names = "xyzabc";
  const auto at = names.find(name);
  if (name.size() != 1 || at == std::string::npos) return -1;
  if (model.numLinks() != 1) return -2;
  const bool revolute = at >= 3;
  const int axis = static_cast<int>(at % 3);
  for (int i = 0; i < model.n; ++i)
    if (model.dofPrimitive[i].revolute == revolute && model.dofPrimitive[i].axis == axis) return i;
  return -2;
}

}  // namespace

std::uint64_t Grid::size() const {
  std::uint64_t n = 1;
  for (const auto& a : axes) n *= static_cast<std::uint64_t>(a.count);
  return n;
}

void Grid::point(std::uint64_t index, Eigen::Ref<VecX> q) const noexcept {
  q = base;
  for (size_t k = axes.size(); k-- > 0;) {
    const auto c = static_cast<std::uint64_t>(axes[k].count);
    q[axes[k].dof] = axes[k].value(static_cast<int>(index % c));
    index /= c;
  }
}

Grid parseGrid(const Model& model, const std::string& spec, const VecX& base) {
  if (base.size() != model.n) throw ConfigError("--grid: the base configuration has " + std::to_string(base.size()) +
                                                " entries, the model " + std::to_string(model.n) + " dofs");
  Grid grid;
  grid.base = base;
  std::vector<bool> named(static_cast<size_t>(model.n), false);
  int restCount = 0;
  std::string restPart;
  if (trim(spec).empty()) throw ConfigError("--grid: empty; expected for example 'q1=-1:1:11,q2=0:1:5' or 'rest=5'");
  for (const std::string& raw : split(spec, ',')) {
    const std::string part = trim(raw);
    const auto eq = part.find('=');
    if (part.empty()) fail(part, "empty axis (two commas in a row?)");
    if (eq == std::string::npos) fail(part, "expected NAME=min:max:count or NAME=value");
    const std::string name = trim(part.substr(0, eq)), value = trim(part.substr(eq + 1));
    if (name == "rest") {
      restCount = countOf(part, value);
      restPart = part;
      continue;
    }
    int dof = -1;
    if (name.size() > 1 && name[0] == 'q' && name.find_first_not_of("0123456789", 1) == std::string::npos) {
      dof = name.size() > 6 ? -1 : std::stoi(name.substr(1)) - 1;
      if (dof < 0 || dof >= model.n)
        fail(part, "'" + name + "' is not a joint coordinate of " + model.name + " (it has q1..q" + std::to_string(model.n) + ")");
    } else {
      dof = poseDof(model, name);
      if (dof == -2)
        fail(part, "'" + name + "' names a pose coordinate, which only a single-body robot with that joint "
                   "coordinate has; use q1..q" + std::to_string(model.n));
      if (dof < 0) fail(part, "unknown axis '" + name + "'; expected q1..q" + std::to_string(model.n) + ", x, y, z, a, b, c or rest");
    }
    if (named[dof]) fail(part, "q" + std::to_string(dof + 1) + " is named twice");
    named[dof] = true;
    const auto f = split(value, ':');
    GridAxis axis{dof, name, 0, 0, 1};
    if (f.size() == 1) {
      grid.base[dof] = number(part, trim(f[0]));
      continue;
    }
    if (f.size() != 3) fail(part, "expected min:max:count, for example -1:1:11");
    axis.min = number(part, trim(f[0]));
    axis.max = number(part, trim(f[1]));
    axis.count = countOf(part, trim(f[2]));
    if (axis.min > axis.max) fail(part, "min " + trim(f[0]) + " is above max " + trim(f[1]));
    const double lo = model.qMin[dof], hi = model.qMax[dof];
    if (axis.min < lo || axis.max > hi) {
      std::ostringstream s;
      s << "the range [" << axis.min << ", " << axis.max << "] leaves the joint limits [" << lo << ", " << hi << "] of q"
        << dof + 1;
      fail(part, s.str());
    }
    grid.axes.push_back(axis);
  }
  if (restCount > 0)
    for (int i = 0; i < model.n; ++i) {
      if (named[i]) continue;
      if (!std::isfinite(model.qMin[i]) || !std::isfinite(model.qMax[i]))
        fail(restPart, "q" + std::to_string(i + 1) + " has no finite joint limits to sample; give its range");
      grid.axes.push_back({i, "q" + std::to_string(i + 1), model.qMin[i], model.qMax[i], restCount});
    }
  long double total = 1;
  for (const auto& a : grid.axes) total *= a.count;
  if (total > static_cast<long double>(kMaxGridPoints)) {
    std::ostringstream s;
    s << "--grid: " << static_cast<double>(total) << " points, more than the limit of " << static_cast<double>(kMaxGridPoints);
    throw ConfigError(s.str());
  }
  return grid;
}

}  // namespace trispace
