// libFuzzer harness: the CASPR cables XML reader. The input replaces the cables file of our
// all-kinds fixture (tests/fixtures/caspr/allkinds); the other files stay as they are.
#include "fuzz_support.hpp"
#include "trispace/io/caspr.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string fixture = trispace::fuzz::sourcePath("tests/fixtures/caspr/allkinds/allkinds_");
  std::string bodies = fixture + "bodies.xml", cables = fixture + "cables.xml",
              opspaces = fixture + "operational_spaces.xml";
  cables = trispace::fuzz::writeScratch("fuzz_cables.xml", data, size);
  trispace::fuzz::onlyTrispaceErrors([&] { trispace::loadCasprModel(bodies, cables, opspaces); });
  return 0;
}
