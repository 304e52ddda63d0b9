#pragma once
// Why something stopped, as text in a fixed buffer: the real-time path sets it without
// allocating (snprintf into the buffer; a longer text is cut). Read as a C string.

#include <cstdarg>
#include <cstdio>

namespace trispace {

class Reason {
 public:
  static constexpr int kCapacity = 256;
  bool empty() const noexcept { return text_[0] == '\0'; }
  void clear() noexcept { text_[0] = '\0'; }
  const char* c_str() const noexcept { return text_; }
  void set(const char* text) noexcept { std::snprintf(text_, kCapacity, "%s", text); }
  // printf-style.
  __attribute__((format(printf, 2, 3))) void format(const char* fmt, ...) noexcept {
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(text_, kCapacity, fmt, args);
    va_end(args);
  }
  // Keeps the first reason: sets this one only when none is set yet.
  void setIfEmpty(const Reason& other) noexcept {
    if (empty() && !other.empty()) *this = other;
  }

 private:
  char text_[kCapacity] = {};
};

}  // namespace trispace
