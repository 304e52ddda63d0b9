#pragma once
// The cells of a log.csv row, for the readers of logs in io (calibration_io.cpp,
// identification_io.cpp): split on commas (a trailing comma is an empty last cell), and a cell
// read as a number, empty or nan as NaN, anything else a ConfigError naming file, line and column.

#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "trispace/base/errors.hpp"

namespace trispace::csv {

inline std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

inline double parseCell(const std::string& text, const std::string& file, int line, const std::string& column) {
  if (text.empty() || text == "nan" || text == "-nan") return std::numeric_limits<double>::quiet_NaN();
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw ConfigError(SourceLocation{file, line, 0, column}, "expected a number, got '" + text + "'");
}

}  // namespace trispace::csv
