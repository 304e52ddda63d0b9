#pragma once
// A study: a list of experiments, each learned (before and after), tabulated like the paper's
// Table II (study files: docs/experiment-format.md, "Studies").

#include <optional>
#include <string>
#include <vector>

#include "trispace/io/learn_io.hpp"

namespace trispace {

// The paper's numbers for one row, to print beside ours (any may be missing).
struct PaperRow {
  std::optional<VecX> rmseBefore, rmseAfter;  // x, y, z
  std::optional<double> forceBefore, forceAfter, directBefore, directAfter, controllerTime, netTime;
  bool failedBefore = false;
};

struct StudyRow {
  std::string name;        // directory name of the row
  std::string robot, trajectory;
  std::string experimentPath;
  std::vector<std::string> overrides;
  PaperRow paper;
  bool learn = true;  // false: theta0 only (a controller without theta, such as a baseline)
};

struct Study {
  std::string name, description, sourcePath;
  std::vector<StudyRow> rows;
};

Study loadStudy(const std::string& path);

struct StudyRowResult {
  StudyRow row;
  Experiment experiment;
  LearnOutputs outputs;
};

// One row's lines of the tables: its Markdown table row, its learning line and its CSV row. Rows
// learned by other processes arrive as these lines.
struct StudyTableLines {
  std::string markdown, learning, csv;
};
StudyTableLines studyTableLines(const StudyRowResult& row);

// Markdown and CSV tables: ours beside the paper's, the Table II columns.
std::string studyTableMarkdown(const Study& study, const std::vector<StudyTableLines>& rows, double wallTimeS);
std::string studyTableCsv(const std::vector<StudyTableLines>& rows);

}  // namespace trispace
