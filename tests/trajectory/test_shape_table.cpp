// The shape table (shape_table.hpp) against the shapes it describes and against the docs' tables
// of shape keys (docs/experiment-format.md) and shape fields (docs/trajectories.md): a shape
// added to one and not the others, a key renamed, or a default changed in the params struct but
// not in the docs fails here.
#include "trispace/trajectory/shape_table.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <set>
#include <sstream>

namespace trispace {
namespace {

std::vector<std::string> docLines(const std::string& doc) {
  std::ifstream in(std::string(TRISPACE_SOURCE_DIR) + "/docs/" + doc);
  EXPECT_TRUE(in) << "cannot read docs/" << doc;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  const size_t b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// The cells of a Markdown table row "| a | b |".
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream in(row.substr(1));
  for (std::string cell; std::getline(in, cell, '|');) out.push_back(trim(cell));
  return out;
}

// The rows of the first table at or after line `from` (header and separator left out).
std::vector<std::vector<std::string>> tableAfter(const std::vector<std::string>& lines, size_t from) {
  std::vector<std::vector<std::string>> rows;
  size_t i = from;
  while (i < lines.size() && lines[i].rfind("|", 0) != 0) ++i;
  for (i += 2; i < lines.size() && lines[i].rfind("|", 0) == 0; ++i) rows.push_back(cells(lines[i]));
  return rows;
}

size_t lineStarting(const std::vector<std::string>& lines, const std::string& start) {
  for (size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind(start, 0) == 0) return i;
  ADD_FAILURE() << "no line starts with " << start;
  return lines.size();
}

// The `quoted` names in a cell, in order.
std::vector<std::string> backticked(const std::string& cell) {
  std::vector<std::string> names;
  const std::regex re("`([^`]+)`");
  for (auto it = std::sregex_iterator(cell.begin(), cell.end(), re); it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1]);
  return names;
}

std::vector<std::string> splitComma(const std::string& cell) {
  std::vector<std::string> out;
  std::stringstream in(cell);
  for (std::string part; std::getline(in, part, ',');) out.push_back(trim(part));
  return out;
}

// A default as the docs write it, from its start: "pi/2", "pi", "0.1 (along u)", "2: four petals".
double docNumber(const std::string& text) {
  if (text.rfind("pi/2", 0) == 0) return std::numbers::pi / 2;
  if (text.rfind("pi", 0) == 0) return std::numbers::pi;
  size_t used = 0;
  const double v = std::stod(text, &used);
  EXPECT_GT(used, 0u) << text;
  return v;
}

std::string camelCase(const std::string& key) {
  std::string out;
  for (size_t i = 0; i < key.size(); ++i)
    out += key[i] == '_' && i + 1 < key.size() ? static_cast<char>(std::toupper(key[++i])) : key[i];
  return out;
}

TEST(ShapeTable, DefaultsAreTheParamsStructsAndMakeShapeBuildsEveryType) {
  struct NoValues final : ShapeValues {
    bool has(const char*) const override { return false; }
    double real(const char*) const override { return 0; }
    int integer(const char*) const override { return 0; }
  };
  EXPECT_EQ(shapeTypes().size(), std::tuple_size_v<std::decay_t<decltype(shapeSpecs())>>);
  EXPECT_DOUBLE_EQ(findShapeType("star")->fields[1].defaultValue, StarParams{}.firstVertexAngle);
  EXPECT_EQ(findShapeType("hexagon"), nullptr);
  for (const auto& t : shapeTypes()) {
    const auto shape = makeShape(t.type, ShapeFrame{}, NoValues{});
    ASSERT_NE(shape, nullptr) << t.type;
    EXPECT_EQ(shape->dim(), 3);
    std::set<std::string> keys;
    for (const auto& f : t.fields) EXPECT_TRUE(keys.insert(f.key).second) << t.type << " lists " << f.key << " twice";
  }
  EXPECT_EQ(makeShape("spline", ShapeFrame{}, NoValues{}), nullptr);
}

TEST(ShapeTable, ValuesGivenSetTheirMembers) {
  struct Given final : ShapeValues {
    bool has(const char* key) const override { return std::string(key) == "radius" || std::string(key) == "laps"; }
    double real(const char*) const override { return 0.25; }
    int integer(const char*) const override { return 3; }
  };
  const StarParams p = shapeParams(std::get<0>(shapeSpecs()), ShapeFrame{}, Given{});
  EXPECT_EQ(p.radius, 0.25);
  EXPECT_EQ(p.laps, 3);
  EXPECT_EQ(p.duration, StarParams{}.duration);
}

TEST(ShapeTable, ExperimentFormatListsEveryShapeWithTheTablesKeysAndDefaults) {
  const auto lines = docLines("experiment-format.md");
  // The section heading names the shapes in the table's order.
  const size_t heading = lineStarting(lines, "### Shapes: ");
  std::vector<std::string> types;
  for (const auto& t : shapeTypes()) types.push_back(t.type);
  EXPECT_EQ(backticked(lines[heading]), types);

  // The frame keys.
  std::set<std::string> frameKeys;
  for (const auto& row : tableAfter(lines, lineStarting(lines, "normal, or the axis of the torus")))
    for (const auto& k : backticked(row[0])) frameKeys.insert(k);
  EXPECT_EQ(frameKeys, std::set<std::string>(std::begin(kShapeFrameKeys), std::end(kShapeFrameKeys)));

  // The table of types: each shape's keys.
  std::map<std::string, std::set<std::string>> listed;
  for (const auto& row : tableAfter(lines, lineStarting(lines, "| `type` | Dimension | Keys |"))) {
    const auto names = backticked(row[0]);
    if (names.size() == 1 && findShapeType(names[0])) {
      const auto keys = backticked(row[2]);
      listed[names[0]] = std::set<std::string>(keys.begin(), keys.end());
    }
  }
  // The keys and their defaults, a row per key or per few keys ("`width`, `height` | 0.2, 0.1").
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> defaults;
  std::string type;
  for (const auto& row : tableAfter(lines, lineStarting(lines, "The shape keys and their defaults"))) {
    if (!row[0].empty()) type = backticked(row[0]).at(0);
    const auto keys = backticked(row[1]);
    const auto values = splitComma(row[2]);
    ASSERT_EQ(keys.size(), values.size()) << "experiment-format.md, " << type << ": " << row[1] << " | " << row[2];
    for (size_t i = 0; i < keys.size(); ++i) defaults[type].push_back({keys[i], values[i]});
  }

  for (const auto& t : shapeTypes()) {
    SCOPED_TRACE("experiment-format.md, " + t.type);
    std::set<std::string> keys;
    for (const auto& f : t.fields) keys.insert(f.key);
    EXPECT_EQ(listed[t.type], keys);
    const auto& rows = defaults[t.type];
    ASSERT_EQ(rows.size(), t.fields.size());
    for (size_t i = 0; i < rows.size(); ++i) {
      EXPECT_EQ(rows[i].first, t.fields[i].key);
      EXPECT_NEAR(docNumber(rows[i].second), t.fields[i].defaultValue, 1e-12) << rows[i].first;
    }
  }
  EXPECT_EQ(defaults.size(), shapeTypes().size());
}

TEST(ShapeTable, TrajectoriesDocGivesEveryFieldsUnitAndDefault) {
  const auto lines = docLines("trajectories.md");
  for (const auto& t : shapeTypes()) {
    SCOPED_TRACE("trajectories.md, " + t.className);
    const size_t heading = [&] {
      for (size_t i = 0; i < lines.size(); ++i)
        if (lines[i].rfind("### ", 0) == 0 && lines[i].find("(`" + t.className + "`, `" + t.className + "Params`)") !=
                                                  std::string::npos)
          return i;
      ADD_FAILURE() << "no heading for " << t.className;
      return lines.size();
    }();
    std::vector<std::vector<std::string>> rows;
    for (const auto& row : tableAfter(lines, heading))
      if (backticked(row[0]).at(0) != "frame") rows.push_back(row);
    ASSERT_EQ(rows.size(), t.fields.size());
    for (size_t i = 0; i < rows.size(); ++i) {
      EXPECT_EQ(backticked(rows[i][0]).at(0), camelCase(t.fields[i].key));
      EXPECT_EQ(rows[i][1], t.fields[i].unit) << t.fields[i].key;
      EXPECT_NEAR(docNumber(rows[i][2]), t.fields[i].defaultValue, 1e-12) << t.fields[i].key;
    }
  }
}

}  // namespace
}  // namespace trispace
