// libFuzzer harness: the CLI's number-list arguments ("--q 0.1,0.2,-0.3"). The first byte picks
// the expected count (0 to 7), the rest is the argument text.
#include <cmath>

#include "../../apps/trispace/cli_util.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const int expected = data[0] % 8;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  trispace::fuzz::onlyTrispaceErrors([&] {
    const Eigen::VectorXd v = trispace::cli::parseVectorOption(text, "--q", expected);
    // What it accepts must be what it promised: the expected count of finite numbers.
    if (v.size() != expected || !v.allFinite()) __builtin_trap();
  });
  return 0;
}
