#pragma once
// Where the source tree and the built CLI are, for tests and benchmarks. Found at run time (ctest
// sets TRISPACE_SOURCE_DIR; the CLI is BUILD/apps/trispace/trispace beside BUILD/tests and
// BUILD/bench), so no absolute path is compiled into a test: two checkouts then compile to the
// same objects and share a compiler cache. A program started by hand finds the source tree above
// its own executable. TRISPACE_TEST_DIR and TRISPACE_CLI override.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace trispace::paths {

inline std::string fromEnvOr(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

inline const std::string& sourceDir() {
  static const std::string dir = fromEnvOr("TRISPACE_SOURCE_DIR", [] {
    namespace fs = std::filesystem;
    std::error_code ec;
    for (fs::path p = fs::read_symlink("/proc/self/exe", ec).parent_path(); !p.empty() && p != p.root_path();
         p = p.parent_path())
      if (fs::exists(p / "include" / "trispace") && fs::exists(p / "experiments")) return p.string();
    return fs::current_path(ec).string();
  }());
  return dir;
}

inline const std::string& testDir() {
  static const std::string dir = fromEnvOr("TRISPACE_TEST_DIR", sourceDir() + "/tests");
  return dir;
}

inline const std::string& cli() {
  static const std::string path = fromEnvOr("TRISPACE_CLI", [] {
    namespace fs = std::filesystem;
    std::error_code ec;
    // Tests live in BUILD/tests, benchmarks in BUILD/bench; the CLI in BUILD/apps/trispace.
    const fs::path build = fs::read_symlink("/proc/self/exe", ec).parent_path().parent_path();
    return (build / "apps" / "trispace" / "trispace").string();
  }());
  return path;
}

}  // namespace trispace::paths

#define TRISPACE_SOURCE_DIR (::trispace::paths::sourceDir().c_str())
#define TRISPACE_TEST_DIR (::trispace::paths::testDir().c_str())
#define TRISPACE_CLI (::trispace::paths::cli().c_str())
