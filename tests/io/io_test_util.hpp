#pragma once
// Helpers for the io tests: fixture paths, scratch directories, running the built CLI, and
// comparing two models that should be the same robot.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "support/random_models.hpp"
#include "trispace/dynamics/dynamics.hpp"

namespace trispace::test {

inline std::string casprFixtureDir() { return std::string(TRISPACE_TEST_DIR) + "/fixtures/caspr/allkinds"; }

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  ASSERT_TRUE(out.good()) << "cannot write " << path;
  out << text;
}

// An empty directory under the test temp dir, unique per test name.
inline std::string scratchDir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / ("trispace_io_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

inline std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct CliResult {
  int exitCode = -1;
  std::string out, err;
};

// Runs the trispace CLI with these arguments; stdout and stderr are captured.
inline CliResult runCli(const std::vector<std::string>& args, const std::string& scratch) {
  const std::string errPath = scratch + "/stderr.txt";
  std::string command = shellQuote(TRISPACE_CLI);
  for (const auto& a : args) command += " " + shellQuote(a);
  command += " 2>" + shellQuote(errPath);
  CliResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  size_t got = 0;
  while ((got = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.out.append(buffer.data(), got);
  const int status = pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = readFile(errPath);
  return result;
}

// Two models that should be the same robot give identical terms at random states and have the
// same bounds (exactly: the YAML writer prints enough digits to round-trip every double).
inline void expectSameTerms(const Model& a, const Model& b, std::mt19937& rng, int states) {
  ASSERT_EQ(a.n, b.n);
  ASSERT_EQ(a.m, b.m);
  ASSERT_EQ(a.p, b.p);
  ASSERT_EQ(a.r, b.r);
  EXPECT_EQ(a.aMin, b.aMin);
  EXPECT_EQ(a.aMax, b.aMax);
  EXPECT_EQ(a.qMin, b.qMin);
  EXPECT_EQ(a.qMax, b.qMax);
  Data da(a), db(b);
  for (int s = 0; s < states; ++s) {
    const VecX q = randomState(rng, a), qd = randomVector(rng, a.n, 1.0);
    updateModel(a, da, q, qd);
    updateModel(b, db, q, qd);
    EXPECT_EQ(da.l, db.l);
    EXPECT_EQ(da.L, db.L);
    EXPECT_EQ(da.x, db.x);
    EXPECT_EQ(da.J, db.J);
    EXPECT_EQ(da.Jdot_qdot, db.Jdot_qdot);
    EXPECT_EQ(da.M, db.M);
    EXPECT_EQ(da.B, db.B);
    EXPECT_EQ(da.C + da.G, db.C + db.G);
  }
}

}  // namespace trispace::test
