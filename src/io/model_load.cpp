#include <filesystem>

#include "trispace/io/caspr.hpp"
#include "trispace/io/model_io.hpp"

namespace trispace {

Model loadModel(const std::string& path, const std::string& format, const CasprOptions& caspr) {
  namespace fs = std::filesystem;
  if (format == "yaml") return loadModelYaml(path);
  if (format == "caspr") return loadCasprModel(path, caspr);
  if (format != "auto")
    throw ModelError(SourceLocation{path, 0, 0, ""}, "unknown model format '" + format + "' (expected yaml, caspr or auto)");
  if (!fs::exists(path)) throw ModelError(SourceLocation{path, 0, 0, ""}, "no such file or directory");
  if (fs::is_directory(path)) return loadCasprModel(path, caspr);
  return loadModelYaml(path);
}

}  // namespace trispace
