#pragma once
// A tinyxml2 element that knows its file and its path in the document
// ("bodies_system/links/link_rigid[2]/joint"), so the CASPR readers can say exactly what is wrong
// and where. Numbers are read as strictly as the YAML reader does: finite, whole tokens, the
// expected count. Private to the library.

#include <tinyxml2.h>

#include <Eigen/Core>
#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "trispace/base/errors.hpp"

namespace trispace::io {

class XmlElement {
 public:
  XmlElement(const tinyxml2::XMLElement* element, std::shared_ptr<const std::string> file, std::string path);

  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  std::string name() const { return element_->Name(); }
  int line() const { return element_->GetLineNum(); }
  SourceLocation location() const { return SourceLocation{*file_, line(), 0, path_}; }

  [[noreturn]] void fail(const std::string& message) const;
  // An error about one attribute: its own line, path "element@attribute".
  [[noreturn]] void failAttribute(const char* attribute, const std::string& message) const;

  // Element children, each with an indexed path (name[k], 1-based among same-name siblings).
  std::vector<XmlElement> children() const;
  // The one child with this name: missing or repeated -> error.
  XmlElement child(const char* name) const;
  std::optional<XmlElement> optionalChild(const char* name) const;
  // Rejects children not in `allowed` (a typo, or something we do not model).
  void allowChildren(std::initializer_list<const char*> allowed) const;
  // The same, where the children named in `ignored` are read past: `warn` is told of each one,
  // "file:line: path: <name> ignored: " + why.
  void allowChildren(std::initializer_list<const char*> allowed, std::initializer_list<const char*> ignored,
                     const std::string& why, const std::function<void(const std::string&)>& warn) const;

  bool hasAttribute(const char* name) const { return element_->Attribute(name) != nullptr; }
  std::string attribute(const char* name) const;  // required
  std::optional<std::string> optionalAttribute(const char* name) const;
  bool boolAttribute(const char* name, bool fallback) const;  // "true" / "false"
  double numberAttribute(const char* name) const;
  int integerAttribute(const char* name) const;
  // A whitespace-separated list of numbers; +-inf only when allowInfinite.
  Eigen::VectorXd vectorAttribute(const char* name, int expectedSize, bool allowInfinite = false) const;

  // The element's text as numbers.
  double number() const;
  int integer() const;
  Eigen::VectorXd vector(int expectedSize) const;  // expectedSize < 0 accepts any count
  Eigen::Vector3d vec3() const { return vector(3); }

 private:
  const tinyxml2::XMLElement* element_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
};

// A parsed XML file; a missing file or malformed XML is a ModelError with the line tinyxml2 gives.
class XmlDocument {
 public:
  explicit XmlDocument(const std::string& path);
  // The root element; it must be called `expectedName` (else the error ends with `hint`).
  XmlElement root(const char* expectedName, const char* hint = "is this the right kind of CASPR file?") const;
  const std::string& file() const { return *file_; }

 private:
  std::shared_ptr<const std::string> file_;
  std::unique_ptr<tinyxml2::XMLDocument> doc_;
};

// "Upper Arm" -> "upper_arm": lower case letters, digits and single underscores.
std::string sanitiseName(const std::string& name);

}  // namespace trispace::io
