#pragma once
// Typed load-time errors. The real-time path never throws; everything that reads files or
// builds models does, with a message a person can act on: which file, which line, which key,
// what was expected.

#include <stdexcept>
#include <string>

namespace trispace {

// Where in a user's file something is: path, 1-based line and column (0 = unknown), and the key
// path inside the document (for example "links[1].joint.type").
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;
  std::string str() const;  // "file:line:column: key"
};

// Base of every trispace error raised at load time.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// A model (YAML or CASPR XML) that cannot be used, or a Model whose invariants do not hold.
class ModelError : public Error {
 public:
  ModelError(const SourceLocation& where, const std::string& message);
  explicit ModelError(const std::string& message) : Error(message) {}
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

// An experiment, study or command-line setting that cannot be used.
class ConfigError : public Error {
 public:
  ConfigError(const SourceLocation& where, const std::string& message);
  explicit ConfigError(const std::string& message) : Error(message), message_(message) {}
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }  // without the location

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace trispace
