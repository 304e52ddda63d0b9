// libFuzzer harness: the YAML model reader (docs/model-format.md), from text.
#include "fuzz_support.hpp"
#include "trispace/io/model_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  trispace::fuzz::onlyTrispaceErrors([&] { trispace::parseModelYaml(text, "fuzz_model.yaml"); });
  return 0;
}
