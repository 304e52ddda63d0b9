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
  // The non-throwing status: a name longer than the file system allows (found by fuzz_experiment),
  // a loop of links or a parent without permission is an error naming the path, not a
  // std::filesystem_error.
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status))
    throw ModelError(SourceLocation{path, 0, 0, ""},
                     ec && ec != std::errc::no_such_file_or_directory ? ec.message() : "no such file or directory");
  if (fs::is_directory(status)) return loadCasprModel(path, caspr);
  return loadModelYaml(path);
}

}  // namespace trispace
