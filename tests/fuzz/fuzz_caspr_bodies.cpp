// libFuzzer harness: the CASPR bodies XML reader. The input replaces the bodies file of our
// all-kinds fixture (tests/fixtures/caspr/allkinds); the other files stay as they are.
#include "fuzz_support.hpp"
#include "trispace/io/caspr.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string fixture = trispace::fuzz::sourcePath("tests/fixtures/caspr/allkinds/allkinds_");
  std::string bodies = fixture + "bodies.xml", cables = fixture + "cables.xml",
              opspaces = fixture + "operational_spaces.xml";
  bodies = trispace::fuzz::writeScratch("fuzz_bodies.xml", data, size);
  trispace::fuzz::onlyTrispaceErrors([&] { trispace::loadCasprModel(bodies, cables, opspaces); });
  return 0;
}
