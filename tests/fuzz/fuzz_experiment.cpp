// libFuzzer harness: the experiment reader with --set overrides. The input is an experiment file;
// lines after a line "#--set" are overrides, one per line, as the CLI's --set passes them.
// Relative paths resolve from experiments/, so the shipped models load.
#include <sstream>
#include <vector>

#include "fuzz_support.hpp"
#include "trispace/io/experiment_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string marker = "\n#--set\n";
  const size_t split = input.find(marker);
  const std::string text = input.substr(0, split);
  std::vector<std::string> overrides;
  if (split != std::string::npos) {
    std::istringstream lines(input.substr(split + marker.size()));
    for (std::string line; std::getline(lines, line);) overrides.push_back(line);
  }
  trispace::fuzz::onlyTrispaceErrors([&] {
    trispace::parseExperiment(text, "fuzz_experiment.yaml", trispace::fuzz::sourcePath("experiments"), overrides);
  });
  return 0;
}
