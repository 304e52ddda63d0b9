// libFuzzer harness: the study reader. The study is written to SCRATCH/studies/ beside a link to
// the source tree's experiments/, so the shipped study's relative paths resolve.
#include "fuzz_support.hpp"
#include "trispace/io/study_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  const fs::path experiments = trispace::fuzz::scratchDir() / "experiments";
  std::error_code ec;
  if (!fs::exists(experiments, ec)) fs::create_directory_symlink(trispace::fuzz::sourcePath("experiments"), experiments, ec);
  const std::string path = trispace::fuzz::writeScratch("studies/fuzz_study.yaml", data, size);
  trispace::fuzz::onlyTrispaceErrors([&] { trispace::loadStudy(path); });
  return 0;
}
