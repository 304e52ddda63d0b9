// libFuzzer harness: the URDF cable sidecar (docs/urdf.md). The input replaces the sidecar of the
// BMArm written by hand (tests/fixtures/urdf); the URDF stays as it is.
#include "fuzz_support.hpp"
#include "trispace/io/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string urdf = trispace::fuzz::sourcePath("tests/fixtures/urdf/bmarm.urdf");
  const std::string sidecar = trispace::fuzz::writeScratch("fuzz.cables.yaml", data, size);
  const trispace::UrdfOptions quiet{[](const std::string&) {}};
  trispace::fuzz::onlyTrispaceErrors([&] { trispace::loadUrdfModel(urdf, sidecar, quiet); });
  return 0;
}
