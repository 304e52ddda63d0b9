#pragma once
// Shared by the libFuzzer harnesses and their replay driver: the source tree, scratch files for
// readers that take a path, and the one rule every reader must keep: bad input ends in a
// trispace::Error (a message naming file, line and key), never another exception or a crash.
// Anything else escapes the harness, and libFuzzer (or the replay test) reports it.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/paths.hpp"
#include "trispace/base/errors.hpp"

namespace trispace::fuzz {

// A per-process scratch directory: parallel fuzzers and ctest jobs do not share files.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("trispace-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratchDir(), ec);
    });
    return d;
  }();
  return dir;
}

inline std::string writeScratch(const std::string& name, const uint8_t* data, size_t size) {
  const auto path = scratchDir() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path.string();
}

inline std::string sourcePath(const std::string& relative) { return paths::sourceDir() + "/" + relative; }

template <class F>
void onlyTrispaceErrors(F&& readInput) {
  try {
    readInput();
  } catch (const trispace::Error&) {
    // The expected outcome for bad input.
  }
}

}  // namespace trispace::fuzz
