#pragma once
// A yaml-cpp node that knows where it came from (file, line, column, key path), so every reader
// in io/ can say exactly what is wrong and where. Private to the library.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "trispace/base/errors.hpp"

namespace trispace::io {

enum class ErrorKind { Model, Config };

class YamlNode {
 public:
  YamlNode(YAML::Node node, std::string file, std::string key, ErrorKind kind, YAML::Mark parentMark = YAML::Mark());

  // Parses a whole file (or text); a syntax error names the line.
  static YamlNode loadFile(const std::string& path, ErrorKind kind);
  static YamlNode loadString(const std::string& text, const std::string& sourceName, ErrorKind kind);

  const YAML::Node& raw() const { return node_; }
  const std::string& key() const { return key_; }
  const std::string& file() const { return file_; }
  SourceLocation location() const;

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }

  bool has(const std::string& name) const;
  // A required child: missing -> error naming the key and this node's line.
  YamlNode operator[](const std::string& name) const;
  std::optional<YamlNode> optional(const std::string& name) const;
  // Children of a sequence.
  size_t size() const;
  YamlNode at(size_t index) const;
  // Keys of a map, in file order.
  std::vector<std::string> keys() const;
  // Rejects keys not in `allowed` (catches typos such as "mas:" for "mass:").
  void allowKeys(std::initializer_list<const char*> allowed) const;
  // The same for a list built at run time; `context` goes after the key in the message
  // ("unknown key 'laps' for a spline trajectory").
  void allowKeys(const std::vector<const char*>& allowed, const std::string& context) const;

  std::string asString() const;
  bool asBool() const;
  int asInt() const;
  double asDouble() const;  // finite
  double asPositive() const;
  double asNonNegative() const;
  Eigen::Vector3d asVec3() const;
  // A list of finite numbers (or also +-.inf when allowInfinite); expectedSize < 0 accepts any
  // length.
  Eigen::VectorXd asVector(int expectedSize = -1, bool allowInfinite = false) const;
  // A list of rows; expectedRows/Cols < 0 accepts any.
  Eigen::MatrixXd asMatrix(int expectedRows = -1, int expectedCols = -1) const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string key_;
  ErrorKind kind_;
  YAML::Mark parentMark_;
  double scalarNumber(bool allowInfinite = false) const;
  std::string describe() const;
};

}  // namespace trispace::io
