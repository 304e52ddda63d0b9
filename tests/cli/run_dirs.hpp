#pragma once
// Run directories for the CLI tests: scratch folders, shipped experiments simulated into them,
// and environment variables set for one scope (the CLI and what it runs inherit them).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "support/files_and_cli.hpp"

namespace trispace::test {

namespace fs = std::filesystem;

// An empty directory under the test temp dir; the name has a space so quoting is tested too.
inline std::string scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("trispace cli " + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

inline std::string experiment(const std::string& name) {
  return std::string(TRISPACE_SOURCE_DIR) + "/experiments/" + name + ".yaml";
}

// One second of a shipped experiment, written into dir.
inline void simulate(const std::string& name, const std::string& dir, std::vector<std::string> sets,
                   const std::string& work) {
  std::vector<std::string> args = {"simulate", experiment(name), "-o", dir, "-q", "--set", "duration=1"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  const CliResult r = runCli(args, work);
  ASSERT_EQ(r.exitCode, 0) << r.err;
}

// Sets an environment variable for one scope (the CLI and the script it runs inherit it).
class ScopedEnv {
 public:
  ScopedEnv(const std::string& name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name.c_str())) old_ = old;
    setenv(name.c_str(), value.c_str(), 1);
  }
  ~ScopedEnv() { old_ ? setenv(name_.c_str(), old_->c_str(), 1) : unsetenv(name_.c_str()); }

 private:
  std::string name_;
  std::optional<std::string> old_;
};

}  // namespace trispace::test
