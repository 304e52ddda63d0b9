#include "trispace/io/caspr.hpp"

namespace trispace {

Model loadCasprModel(const std::string& directory) {
  throw ModelError(SourceLocation{directory, 0, 0, ""}, "CASPR models are not supported yet");
}

}  // namespace trispace
