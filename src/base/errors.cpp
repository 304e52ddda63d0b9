#include "trispace/base/errors.hpp"

#include <sstream>

namespace trispace {

std::string SourceLocation::str() const {
  std::ostringstream s;
  s << (file.empty() ? std::string("<input>") : file);
  if (line > 0) {
    s << ':' << line;
    if (column > 0) s << ':' << column;
  }
  if (!key.empty()) s << ": " << key;
  return s.str();
}

ModelError::ModelError(const SourceLocation& where, const std::string& message)
    : Error(where.str() + ": " + message), where_(where) {}

ConfigError::ConfigError(const SourceLocation& where, const std::string& message)
    : Error(where.str() + ": " + message), where_(where), message_(message) {}

}  // namespace trispace
