#include "yaml_node.hpp"

#include <yaml-cpp/depthguard.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace trispace::io {

namespace {

[[noreturn]] void raise(ErrorKind kind, const SourceLocation& where, const std::string& message) {
  if (kind == ErrorKind::Model) throw ModelError(where, message);
  throw ConfigError(where, message);
}

std::string joinKey(const std::string& parent, const std::string& child) {
  if (parent.empty()) return child;
  return parent + "." + child;
}

// An alias repeats its anchor's node wherever it is used, so ten nested lists of ten aliases are
// 10^10 nodes to visit (an "alias bomb"): a document may expand to at most this many nodes, far
// above any model, experiment or study we know of (the largest shipped file has about 500).
constexpr std::size_t kMaxExpandedNodes = 1000000;
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{64} << 20;

// yaml-cpp keeps both entries of a key given twice and every lookup finds the first, so the
// second would be ignored without a word: a document must not repeat a key in any mapping.
void rejectDuplicateKeys(const YAML::Node& node, const std::string& key, const std::string& file, ErrorKind kind,
                         std::size_t& visited) {
  if (++visited > kMaxExpandedNodes) {
    const YAML::Mark here = node.Mark();
    raise(kind, SourceLocation{file, here.line + 1, here.column + 1, key},
          "the document expands to more than " + std::to_string(kMaxExpandedNodes) +
              " values (aliases repeating aliases?)");
  }
  if (node.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (const auto& kv : node) {
      const std::string name = kv.first.as<std::string>();
      const std::string path = joinKey(key, name);
      const auto [first, isNew] = seen.emplace(name, kv.first.Mark());
      if (!isNew) {
        const YAML::Mark here = kv.first.Mark();
        raise(kind, SourceLocation{file, here.line + 1, here.column + 1, path},
              "key '" + name + "' given twice (first on line " + std::to_string(first->second.line + 1) + ")");
      }
      rejectDuplicateKeys(kv.second, path, file, kind, visited);
    }
  } else if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i)
      rejectDuplicateKeys(node[i], key + "[" + std::to_string(i) + "]", file, kind, visited);
  }
}

}  // namespace

YamlNode::YamlNode(YAML::Node node, std::string file, std::string key, ErrorKind kind, YAML::Mark parentMark)
    : node_(std::move(node)), file_(std::move(file)), key_(std::move(key)), kind_(kind), parentMark_(parentMark) {}

YamlNode YamlNode::loadFile(const std::string& path, ErrorKind kind) {
  // A directory opens as an empty stream, and a device or pipe may never end: only a regular
  // file of a sensible size is read.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) raise(kind, SourceLocation{path, 0, 0, ""}, "is a directory, expected a YAML file");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    raise(kind, SourceLocation{path, 0, 0, ""}, "is not a regular file");
  if (std::filesystem::exists(status) && std::filesystem::file_size(path, ec) > kMaxFileBytes)
    raise(kind, SourceLocation{path, 0, 0, ""},
          "is larger than " + std::to_string(kMaxFileBytes >> 20) + " MiB; not a model, experiment or study");
  std::ifstream in(path);
  if (!in) raise(kind, SourceLocation{path, 0, 0, ""}, "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return loadString(text.str(), path, kind);
}

YamlNode YamlNode::loadString(const std::string& text, const std::string& sourceName, ErrorKind kind) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull())
      raise(kind, SourceLocation{sourceName, 0, 0, ""}, "the document is empty");
    std::size_t visited = 0;
    rejectDuplicateKeys(root, "", sourceName, kind, visited);
    return YamlNode(root, sourceName, "", kind);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for it is "bad file".
    raise(kind, SourceLocation{sourceName, e.mark.line + 1, e.mark.column + 1, ""},
          "YAML nested too deeply (" + std::to_string(e.depth()) + " levels)");
  } catch (const YAML::Exception& e) {
    raise(kind, SourceLocation{sourceName, e.mark.line + 1, e.mark.column + 1, ""},
          "YAML syntax error: " + e.msg);
  }
}

SourceLocation YamlNode::location() const {
  YAML::Mark mark = node_.IsDefined() ? node_.Mark() : parentMark_;
  if (mark.line < 0) mark = parentMark_;
  return SourceLocation{file_, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0,
                        key_.empty() ? "(top level)" : key_};
}

void YamlNode::fail(const std::string& message) const { raise(kind_, location(), message); }

std::string YamlNode::describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
  if (node_.IsSequence()) return "a list";
  return "a mapping";
}

bool YamlNode::has(const std::string& name) const { return node_.IsMap() && node_[name].IsDefined(); }

YamlNode YamlNode::operator[](const std::string& name) const {
  if (!node_.IsMap()) fail("expected a mapping with key '" + name + "', got " + describe());
  YAML::Node child = node_[name];
  if (!child.IsDefined()) raise(kind_, location(), "missing required key '" + name + "'");
  return YamlNode(child, file_, joinKey(key_, name), kind_, node_.Mark());
}

std::optional<YamlNode> YamlNode::optional(const std::string& name) const {
  if (!has(name)) return std::nullopt;
  return (*this)[name];
}

size_t YamlNode::size() const {
  if (!node_.IsSequence()) fail("expected a list, got " + describe());
  return node_.size();
}

YamlNode YamlNode::at(size_t index) const {
  if (!node_.IsSequence()) fail("expected a list, got " + describe());
  return YamlNode(node_[index], file_, key_ + "[" + std::to_string(index) + "]", kind_, node_.Mark());
}

std::vector<std::string> YamlNode::keys() const {
  if (!node_.IsMap()) fail("expected a mapping, got " + describe());
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

void YamlNode::allowKeys(std::initializer_list<const char*> allowed) const {
  allowKeys(std::vector<const char*>(allowed), "");
}

void YamlNode::allowKeys(const std::vector<const char*>& allowed, const std::string& context) const {
  if (!node_.IsMap()) fail("expected a mapping, got " + describe());
  for (const auto& kv : node_) {
    const std::string name = kv.first.as<std::string>();
    bool ok = false;
    for (const char* a : allowed) ok = ok || name == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      const YAML::Mark mark = kv.first.Mark();
      raise(kind_, SourceLocation{file_, mark.line + 1, mark.column + 1, joinKey(key_, name)},
            "unknown key '" + name + "'" + (context.empty() ? "" : " " + context) + " (expected one of: " + list + ")");
    }
  }
}

std::string YamlNode::asString() const {
  if (!node_.IsScalar()) fail("expected a text value, got " + describe());
  return node_.Scalar();
}

bool YamlNode::asBool() const {
  if (node_.IsScalar()) {
    bool value = false;
    if (YAML::convert<bool>::decode(node_, value)) return value;
  }
  fail("expected true or false, got " + describe());
}

double YamlNode::scalarNumber(bool allowInfinite) const {
  if (!node_.IsScalar()) fail("expected a number, got " + describe());
  const std::string& s = node_.Scalar();
  double value = 0.0;
  if (!YAML::convert<double>::decode(node_, value)) fail("expected a number, got '" + s + "'");
  if (std::isnan(value) || (!allowInfinite && std::isinf(value)))
    fail("expected a finite number, got '" + s + "'");
  return value;
}

int YamlNode::asInt() const {
  const double v = scalarNumber();
  if (v != std::floor(v) || std::fabs(v) > 1e9) fail("expected an integer, got " + describe());
  return static_cast<int>(v);
}

double YamlNode::asDouble() const { return scalarNumber(); }

double YamlNode::asPositive() const {
  const double v = scalarNumber();
  if (!(v > 0.0)) fail("expected a positive number, got " + describe());
  return v;
}

double YamlNode::asNonNegative() const {
  const double v = scalarNumber();
  if (v < 0.0) fail("expected a number >= 0, got " + describe());
  return v;
}

Eigen::Vector3d YamlNode::asVec3() const { return asVector(3); }

Eigen::VectorXd YamlNode::asVector(int expectedSize, bool allowInfinite) const {
  if (node_.IsScalar() && expectedSize == 1) return Eigen::VectorXd::Constant(1, scalarNumber(allowInfinite));
  if (!node_.IsSequence())
    fail(expectedSize >= 0 ? "expected a list of " + std::to_string(expectedSize) + " numbers, got " + describe()
                           : "expected a list of numbers, got " + describe());
  if (expectedSize >= 0 && static_cast<int>(node_.size()) != expectedSize)
    fail("expected a list of " + std::to_string(expectedSize) + " numbers, got " + std::to_string(node_.size()));
  Eigen::VectorXd v(node_.size());
  for (size_t i = 0; i < node_.size(); ++i) v[static_cast<Eigen::Index>(i)] = at(i).scalarNumber(allowInfinite);
  return v;
}

Eigen::MatrixXd YamlNode::asMatrix(int expectedRows, int expectedCols) const {
  const size_t rows = size();
  if (expectedRows >= 0 && static_cast<int>(rows) != expectedRows)
    fail("expected " + std::to_string(expectedRows) + " rows, got " + std::to_string(rows));
  Eigen::MatrixXd out;
  for (size_t i = 0; i < rows; ++i) {
    const Eigen::VectorXd row = at(i).asVector(expectedCols);
    if (i == 0) out.resize(static_cast<Eigen::Index>(rows), row.size());
    if (row.size() != out.cols()) at(i).fail("expected " + std::to_string(out.cols()) + " numbers in every row");
    out.row(static_cast<Eigen::Index>(i)) = row.transpose();
  }
  return out;
}

}  // namespace trispace::io
