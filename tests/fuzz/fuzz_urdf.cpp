// libFuzzer harness: the URDF reader (docs/urdf.md). The input replaces the URDF of the BMArm
// written by hand (tests/fixtures/urdf); its sidecar stays as it is. Without liburdfdom every
// input ends in the same error, which is still no crash.
#include "fuzz_support.hpp"
#include "trispace/io/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string urdf = trispace::fuzz::writeScratch("fuzz.urdf", data, size);
  const std::string sidecar = trispace::fuzz::sourcePath("tests/fixtures/urdf/bmarm.cables.yaml");
  const trispace::UrdfOptions quiet{[](const std::string&) {}};
  trispace::fuzz::onlyTrispaceErrors([&] { trispace::loadUrdfModel(urdf, sidecar, quiet); });
  return 0;
}
