// `trispace plot` on run, learn and study directories, as a user runs it: the figures it
// promises exist and are PNGs, failed runs still plot, and what it cannot plot it says so.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "cli/run_dirs.hpp"
#include "support/files_and_cli.hpp"

namespace trispace {
namespace {

namespace fs = std::filesystem;
using test::ScopedEnv;
using test::scratch;
using test::simulate;

std::uint32_t bigEndian(const std::string& bytes, size_t at) {
  std::uint32_t v = 0;
  for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

// A PNG: the signature, an IHDR chunk first with a non-empty image, an IEND chunk last.
void expectPng(const std::string& path) {
  SCOPED_TRACE(path);
  ASSERT_TRUE(fs::is_regular_file(path)) << "missing";
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1000u) << "suspiciously small";
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_GT(bigEndian(bytes, 16), 100u) << "width";
  EXPECT_GT(bigEndian(bytes, 20), 100u) << "height";
  EXPECT_EQ(bytes.substr(bytes.size() - 8, 4), "IEND");
}

void expectFigures(const std::string& dir, const std::vector<std::string>& names, const std::string& listing) {
  for (const auto& n : names) {
    const std::string path = dir + "/" + n + ".png";
    expectPng(path);
    EXPECT_NE(listing.find(path + "\n"), std::string::npos) << path << " not listed in:\n" << listing;
  }
}

const std::vector<std::string> kRunFigures = {"tracking", "error_norm", "actuation", "manipulability", "joints",
                                              "path3d"};

TEST(Plot, RunDirectoryWithInterferenceGivesEveryFigure) {
  const std::string work = scratch("run");
  const std::string run = work + "/run", out = work + "/plots out";
  simulate("bmarm_star_row3", run,
           {"control.interference={links: [upper_arm, lower_arm], buffer: 0.05, hard_limit: 0.01}"}, work);
  const test::CliResult r = test::runCli({"plot", run, "-o", out}, work);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::vector<std::string> figures = kRunFigures;
  figures.push_back("interference");
  expectFigures(out, figures, r.out);
  EXPECT_FALSE(fs::exists(run + "/tracking.png")) << "-o must redirect every figure";
}

// A run that fails at its first step (one logged row, dmin NaN, no interference term) still
// gets its figures, next to its log by default, and none for interference.
TEST(Plot, FailedRunStillPlotsIntoItsOwnDirectory) {
  const std::string work = scratch("failed");
  const std::string run = work + "/failed run";
  simulate("bmarm_star_row1", run, {"failure.max_error=1e-5"}, work);
  ASSERT_NE(test::readFile(run + "/summary.json").find("\"success\": false"), std::string::npos);
  const test::CliResult r = test::runCli({"plot", run}, work);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  expectFigures(run, kRunFigures, r.out);
  EXPECT_FALSE(fs::exists(run + "/interference.png"));
}

// A learn directory as `trispace learn` writes it, built from two runs and handwritten results:
// iterations.csv with one row per evaluation.
void makeLearnDirectory(const std::string& dir, const std::string& work) {
  simulate("bmarm_star_row1", dir + "/before", {}, work);
  simulate("bmarm_star_row1", dir + "/after", {"control.d=[1, -1, 0, 0]"}, work);
  test::writeFile(dir + "/learn.json", R"({
  "experiment": "bmarm_star_row1",
  "theta0": [0, 0, 0, 0, -13.8155, null],
  "theta_star": [1, -1, 0, 0, -13.8155, null],
  "P0": 2.0, "P_star": 0.15, "P_history": [1.2, 0.4, 0.15],
  "evaluations": 7, "wall_time_s": 1.5,
  "before": {}, "after": {}
})");
  test::writeFile(dir + "/iterations.csv",
                  "iteration,evaluation,success,P,P_E,P_C,P_D,best_P,theta_1,theta_2,theta_3,theta_4,theta_5,theta_6\n"
                  "0,0,1,2.0,0.2,900,0,2.0,0,0,0,0,-13.8155,-inf\n"
                  "1,1,1,1.2,0.15,880,0,1.2,1,0,0,0,-13.8155,-inf\n"
                  "1,2,0,30,nan,nan,nan,1.2,-1,0,0,0,-13.8155,-inf\n"
                  "2,3,1,0.4,0.12,870,0,0.4,1,-1,0,0,-13.8155,-inf\n"
                  "2,4,1,0.9,0.13,875,0,0.4,2,-1,0,0,-13.8155,-inf\n"
                  "3,5,1,0.15,0.1,860,0,0.15,1,-1,0,0,-13.8155,-inf\n"
                  "3,6,1,0.5,0.11,865,0,0.15,1,-2,0,0,-13.8155,-inf\n");
}

TEST(Plot, LearnDirectoryGivesLearningAndBothRunsFigures) {
  const std::string work = scratch("learn");
  const std::string learn = work + "/learn";
  makeLearnDirectory(learn, work);
  const std::string out = work + "/out";
  const test::CliResult r = test::runCli({"plot", learn, "-o", out}, work);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  expectFigures(out, {"performance", "theta", "learn_comparison", "learn_path3d"}, r.out);
  expectFigures(out + "/before", kRunFigures, r.out);
  expectFigures(out + "/after", kRunFigures, r.out);
}

// A study: its table and one learn directory per row. Row a has only learn.json and a
// per-iteration iterations.csv (no runs) and still gets its learning figures; row b's learn.json
// is broken, which is reported (non-zero exit) without losing row a's figures.
TEST(Plot, StudyDirectoryPlotsEachRowAndReportsABrokenOne) {
  const std::string study = scratch("study");
  test::writeFile(study + "/table.md", "| row | P0 | P* |\n|---|---|---|\n| row_a | 2 | 0.5 |\n");
  fs::create_directories(study + "/row_a");
  test::writeFile(study + "/row_a/learn.json",
                  R"({"theta0": [0, 0, 0, 0, -13.8, -4.6], "theta_star": [0.5, 0, 0, 0, -13.8, -4.6],)"
                  R"( "P0": 2.0, "P_star": 0.5, "P_history": [1.0, 0.5], "evaluations": 26})");
  test::writeFile(study + "/row_a/iterations.csv",
                  "iteration,evaluations,P,P_E,P_C,P_D,best_P,theta_1,theta_2,theta_3,theta_4,theta_5,theta_6\n"
                  "1,13,1.0,0.2,900,0,1.0,0.25,0,0,0,-13.8,-4.6\n"
                  "2,26,0.5,0.1,890,0,0.5,0.5,0,0,0,-13.8,-4.6\n");
  fs::create_directories(study + "/row_b");
  test::writeFile(study + "/row_b/learn.json", "{\"P0\": 2.0,");
  const test::CliResult r = test::runCli({"plot", study}, study);
  EXPECT_EQ(r.exitCode, 2);
  expectFigures(study + "/row_a", {"performance", "theta"}, r.out);
  expectFigures(study, {"study_performance"}, r.out);
  EXPECT_NE(r.err.find("row_a: no before/log.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("row row_b: " + study + "/row_b/learn.json: not valid JSON"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("could not plot row(s) row_b"), std::string::npos) << r.err;
}

TEST(Plot, DirectoriesItCannotUseGiveAMessageAndNonZeroExit) {
  const std::string work = scratch("bad");
  test::CliResult r = test::runCli({"plot", work + "/nonexistent"}, work);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("nonexistent: no such directory"), std::string::npos) << r.err;

  fs::create_directories(work + "/empty");
  r = test::runCli({"plot", work + "/empty"}, work);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("not a run directory (log.csv), a learn directory"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(work + "/empty"));

  fs::create_directories(work + "/not a log");
  test::writeFile(work + "/not a log/log.csv", "a,b\n1,2\n");
  r = test::runCli({"plot", work + "/not a log"}, work);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.err.find("log.csv: no column 't'"), std::string::npos) << r.err;
}

// Without the interpreter, the script or matplotlib, the message names what to install or set.
TEST(Plot, MissingPythonScriptOrMatplotlibIsExplained) {
  const std::string work = scratch("missing");
  fs::create_directories(work + "/run");
  test::writeFile(work + "/run/log.csv", "t,K\n0,1\n");
  {
    ScopedEnv python("TRISPACE_PYTHON", work + "/no/python3");
    const test::CliResult r = test::runCli({"plot", work + "/run"}, work);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("no/python3 not found"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("python3-matplotlib"), std::string::npos) << r.err;
  }
  {
    ScopedEnv tools("TRISPACE_TOOLS", work);
    const test::CliResult r = test::runCli({"plot", work + "/run"}, work);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("plot.py not found; set TRISPACE_TOOLS"), std::string::npos) << r.err;
  }
  {
    // A matplotlib that cannot be imported, found first on the module path.
    fs::create_directories(work + "/fake/matplotlib");
    test::writeFile(work + "/fake/matplotlib/__init__.py", "raise ImportError('no matplotlib here')\n");
    ScopedEnv path("PYTHONPATH", work + "/fake");
    const test::CliResult r = test::runCli({"plot", work + "/run"}, work);
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_NE(r.err.find("install the Debian package python3-matplotlib"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace trispace
