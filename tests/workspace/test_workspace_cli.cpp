// trispace workspace, study and learn give the same outputs on 1 process and under mpirun -np N
// (loopback only). The mpirun cases skip when mpirun is not installed.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "support/files_and_cli.hpp"

namespace trispace {
namespace {

using test::readFile;
using test::runCli;
using test::scratchDir;
using test::shellQuote;

bool haveMpirun() { return std::system("command -v mpirun >/dev/null 2>&1") == 0; }

// mpirun -np N trispace ARGS on this machine only; returns the exit code. Under the sanitizers
// (make test-sanitize) the ranks unwind every allocation's stack fully: what Open MPI's own
// uninstrumented code allocates (and keeps) in MPI_Init then carries the MPI frames that
// tests/sanitize/lsan.supp names; fast unwinding stops at the first library without frame
// pointers. Without AddressSanitizer the variable is unused.
int runMpi(int ranks, const std::vector<std::string>& args, const std::string& scratch) {
  std::string cmd = "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}fast_unwind_on_malloc=0\" "
                    "OMPI_MCA_btl=self,vader OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo "
                    "mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " " +
                    shellQuote(TRISPACE_CLI);
  for (const auto& a : args) cmd += " " + shellQuote(a);
  cmd += " >" + shellQuote(scratch + "/mpi_out.txt") + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json withoutTimes(const std::string& path) {
  nlohmann::json j = nlohmann::json::parse(readFile(path));
  for (const char* k : {"wall_time_s", "points_per_second", "ranks", "jobs_per_rank"}) j.erase(k);
  return j;
}

const std::string kGrid = "q1=-1:1:7,q2=-1:1:5,q4=-1:1:9";

TEST(WorkspaceCli, WritesOneRowPerPointAndASummary) {
  const std::string dir = scratchDir("ws_single");
  const auto r = runCli({"workspace", paths::sourceDir() + "/models/bmarm.yaml", "--grid", kGrid, "-o", dir + "/out",
                         "-q", "-j", "2"}, dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string csv = readFile(dir + "/out/workspace.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7 * 5 * 9 + 1);
  const nlohmann::json s = nlohmann::json::parse(readFile(dir + "/out/summary.json"));
  EXPECT_EQ(s["points"], 315);
  // Some of the grid is statically feasible (its centre, near the initial state) and some not.
  const double f = s["fraction"]["static"];
  EXPECT_GT(f, 0.0);
  EXPECT_LT(f, 1.0);
  // The figures of trispace plot: a 3D scatter per condition, a slice per metric.
  for (const char* png : {"workspace_3d_static.png", "workspace_3d_manipulability.png", "workspace_slice_capacity_margin.png"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/out/" + png)) << png << "\n" << r.out << r.err;
}

TEST(WorkspaceCli, BadGridSpecIsAClearError) {
  const std::string dir = scratchDir("ws_bad");
  const auto r = runCli({"workspace", paths::sourceDir() + "/models/bmarm.yaml", "--grid", "q7=0:1:3", "-o",
                         dir + "/out", "--no-plots"}, dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--grid: 'q7=0:1:3': 'q7' is not a joint coordinate of BMArm (it has q1..q4)"),
            std::string::npos) << r.err;
  const auto c = runCli({"workspace", paths::sourceDir() + "/models/bmarm.yaml", "--grid", "q1=0:1:3", "--conditions",
                         "static,reach", "-o", dir + "/out", "--no-plots"}, dir);
  EXPECT_EQ(c.exitCode, 2);
  EXPECT_NE(c.err.find("unknown condition 'reach'"), std::string::npos) << c.err;
}

TEST(WorkspaceCli, AnOutputDirectoryThatCannotBeMadeIsAClearError) {
  const std::string dir = scratchDir("ws_out");
  { std::ofstream(dir + "/a_file") << "not a directory\n"; }
  const auto r = runCli({"workspace", paths::sourceDir() + "/models/bmarm.yaml", "--grid", "rest=2", "-o",
                         dir + "/a_file/out", "--no-plots", "-q"}, dir);
  EXPECT_EQ(r.exitCode, 2) << r.err;  // was 3, "unexpected error: filesystem error: ..."
  EXPECT_NE(r.err.find(dir + "/a_file/out: cannot create directory: Not a directory"), std::string::npos) << r.err;
}

TEST(WorkspaceCli, ThreeRanksGiveTheOneProcessOutputs) {
  if (!haveMpirun()) GTEST_SKIP() << "mpirun not installed (Debian: openmpi-bin)";
  const std::string dir = scratchDir("ws_mpi");
  const std::string model = paths::sourceDir() + "/models/bmarm.yaml";
  const auto one = runCli({"workspace", model, "--grid", kGrid, "-o", dir + "/one", "--no-plots", "-q", "-j", "2"}, dir);
  ASSERT_EQ(one.exitCode, 0) << one.err;
  ASSERT_EQ(runMpi(3, {"workspace", model, "--grid", kGrid, "-o", dir + "/three", "--no-plots", "-q", "-j", "1"}, dir), 0)
      << readFile(dir + "/mpi_out.txt");
  EXPECT_EQ(readFile(dir + "/one/workspace.csv"), readFile(dir + "/three/workspace.csv"));
  EXPECT_EQ(withoutTimes(dir + "/one/summary.json"), withoutTimes(dir + "/three/summary.json"));
}

// table.md without what the clock decides: the last three cells of each row, the seconds of each
// learning line, and the whole study's wall time.
std::string withoutTimings(const std::string& table) {
  std::string t = std::regex_replace(table, std::regex(R"((\|[^|\n]*){3}\|\n)"), "|\n");
  t = std::regex_replace(t, std::regex(R"(evaluations, [^ ]+ s\))"), "evaluations)");
  return std::regex_replace(t, std::regex(R"(Whole study: .*)"), "");
}

// Under AddressSanitizer one learned row and the baseline (one row on each rank, the same
// distribution and gathering; the three learned rows took 113 s there).
#if defined(__SANITIZE_ADDRESS__)
constexpr const char* kLearnedRows[] = {"bmarm_star"};
#else
constexpr const char* kLearnedRows[] = {"bmarm_star", "fastkit_star", "bmarm_toroidal"};
#endif

TEST(StudyCli, TwoRanksGiveTheOneProcessTable) {
  if (!haveMpirun()) GTEST_SKIP() << "mpirun not installed (Debian: openmpi-bin)";
  const std::string dir = scratchDir("study_mpi");
  const std::string ex = paths::sourceDir() + "/experiments/table2/";
  std::string study = "name: tiny\nrows:\n";
  for (const char* row : kLearnedRows)
    study += std::string("  - name: ") + row + "\n    experiment: " + ex + row + ".yaml\n    set: [learning.iterations=1]\n";
  // A baseline row (not learned) on the second rank.
  study += "  - name: bmarm_star_ct\n    experiment: " + ex + "bmarm_star.yaml\n    set: [control.type=computed_torque_joint]\n"
           "    learn: false\n";
  test::writeFile(dir + "/tiny.yaml", study);
  const auto one = runCli({"study", dir + "/tiny.yaml", "-o", dir + "/one", "--no-plots", "-q", "-j", "2"}, dir);
  ASSERT_EQ(one.exitCode, 0) << one.err;
  ASSERT_EQ(runMpi(2, {"study", dir + "/tiny.yaml", "-o", dir + "/two", "--no-plots", "-q", "-j", "1"}, dir), 0)
      << readFile(dir + "/mpi_out.txt");
  EXPECT_NE(readFile(dir + "/two/table.md").find("- bmarm_star_ct : not learned"), std::string::npos);
  const std::string a = readFile(dir + "/one/table.md"), b = readFile(dir + "/two/table.md");
  EXPECT_NE(a.find("| bmarm_star | "), std::string::npos) << a;
  EXPECT_EQ(withoutTimings(a), withoutTimings(b));
  for (const char* row : kLearnedRows)
    EXPECT_EQ(readFile(dir + "/one/" + row + "/iterations.csv"), readFile(dir + "/two/" + row + "/iterations.csv")) << row;
}

// A row with `learn: false` (a baseline: no theta to learn) runs theta0 once: the same run as
// `simulate` with its overrides, no search, no after/ directory, and the table says so.
TEST(StudyCli, ARowThatDoesNotLearnIsTheSimulateRun) {
  const std::string dir = scratchDir("study_nolearn");
  const std::string ex = paths::sourceDir() + "/experiments/table2/bmarm_star.yaml";
  test::writeFile(dir + "/s.yaml", "name: s\nrows:\n  - name: ct\n    robot: BMArm\n    trajectory: Star, CT\n"
                                   "    experiment: " + ex + "\n    set: [control.type=computed_torque_joint]\n"
                                   "    learn: false\n");
  const auto study = runCli({"study", dir + "/s.yaml", "-o", dir + "/out", "--no-plots", "-q"}, dir);
  ASSERT_EQ(study.exitCode, 0) << study.err;
  const auto sim = runCli({"simulate", ex, "--set", "control.type=computed_torque_joint", "-o", dir + "/sim", "-q"}, dir);
  ASSERT_EQ(sim.exitCode, 0) << sim.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/ct/after"));
  const nlohmann::json learn = nlohmann::json::parse(readFile(dir + "/out/ct/learn.json"));
  EXPECT_FALSE(learn["learned"].get<bool>());
  EXPECT_EQ(learn["evaluations"].get<int>(), 0);
  const nlohmann::json before = nlohmann::json::parse(readFile(dir + "/out/ct/before/summary.json"));
  const nlohmann::json simulated = nlohmann::json::parse(readFile(dir + "/sim/summary.json"));
  EXPECT_EQ(before["rmse"], simulated["rmse"]);
  EXPECT_EQ(before["avg_cable_force_norm"], simulated["avg_cable_force_norm"]);
  const std::string table = readFile(dir + "/out/table.md");
  EXPECT_NE(table.find("| BMArm | Star, CT | "), std::string::npos) << table;
  EXPECT_NE(table.find("not learned"), std::string::npos) << table;
  // The CSV quotes a field with a comma, and leaves the after columns empty.
  const std::string csv = readFile(dir + "/out/table.csv");
  EXPECT_NE(csv.find("\nBMArm,\"Star, CT\",1,,"), std::string::npos) << csv;
}

TEST(LearnCli, TwoRanksGiveTheOneProcessSearch) {
  if (!haveMpirun()) GTEST_SKIP() << "mpirun not installed (Debian: openmpi-bin)";
  const std::string dir = scratchDir("learn_mpi");
  const std::string ex = paths::sourceDir() + "/experiments/table2/bmarm_star.yaml";
  const auto one = runCli({"learn", ex, "--set", "learning.iterations=2", "-o", dir + "/one", "-q", "-j", "2"}, dir);
  ASSERT_EQ(one.exitCode, 0) << one.err;
  ASSERT_EQ(runMpi(2, {"learn", ex, "--set", "learning.iterations=2", "-o", dir + "/two", "-q", "-j", "1"}, dir), 0)
      << readFile(dir + "/mpi_out.txt");
  EXPECT_EQ(readFile(dir + "/one/iterations.csv"), readFile(dir + "/two/iterations.csv"));
}

}  // namespace
}  // namespace trispace
