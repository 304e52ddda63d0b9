#pragma once
// Load-time argument checks shared by the trajectory constructors. Each throws ConfigError with a
// message that starts with what is being built and names the parameter, its value and the rule.

#include <cmath>
#include <sstream>
#include <string>

#include "trispace/base/errors.hpp"

namespace trispace::detail {

template <typename... Parts>
[[noreturn]] void configError(const Parts&... parts) {
  std::ostringstream s;
  s.precision(12);  // enough to tell near-equal times apart, without 0.1 printing as 0.10000000000000001
  (s << ... << parts);
  throw ConfigError(s.str());
}

inline void requirePositive(const char* what, const char* name, double value, const char* unit) {
  if (!(std::isfinite(value) && value > 0.0))
    configError(what, ": ", name, " must be positive and finite (", unit, "), got ", value);
}

inline void requireFinite(const char* what, const char* name, double value, const char* unit) {
  if (!std::isfinite(value)) configError(what, ": ", name, " must be finite (", unit, "), got ", value);
}

inline void requireAtLeast(const char* what, const char* name, int value, int minimum) {
  if (value < minimum) configError(what, ": ", name, " must be at least ", minimum, ", got ", value);
}

}  // namespace trispace::detail
