// libFuzzer harness: the CASPR trajectories XML reader (operational quintic splines), once with any
// waypoint size and once asking for a 3-dimensional operational space.
#include "fuzz_support.hpp"
#include "trispace/io/caspr.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = trispace::fuzz::writeScratch("fuzz_trajectories.xml", data, size);
  trispace::fuzz::onlyTrispaceErrors([&] { trispace::loadCasprOperationalTrajectories(path); });
  trispace::fuzz::onlyTrispaceErrors([&] { trispace::loadCasprOperationalTrajectories(path, 3); });
  return 0;
}
