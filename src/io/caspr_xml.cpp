#include "caspr_xml.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace trispace::io {

namespace {

std::vector<std::string> tokens(const char* text) {
  std::vector<std::string> out;
  std::istringstream in(text ? text : "");
  std::string t;
  while (in >> t) out.push_back(t);
  return out;
}

// One whole token as a double; false when it is not a number. NaN and infinities are numbers here,
// the callers decide.
bool parseDouble(const std::string& token, double& value) {
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') ++first;
  if (first == last) return false;
  const auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
  return ec == std::errc() && ptr == last;
}

// What went wrong with a token, or "" when it is an acceptable number.
std::string checkNumber(const std::string& token, bool allowInfinite, double& value) {
  if (!parseDouble(token, value)) return "expected a number, got '" + token + "'";
  if (std::isnan(value) || (!allowInfinite && std::isinf(value))) return "expected a finite number, got '" + token + "'";
  return "";
}

std::string countMessage(int expected, size_t got, const char* text) {
  std::string shown = text ? text : "";
  if (shown.size() > 60) shown = shown.substr(0, 57) + "...";
  return "expected " + std::to_string(expected) + (expected == 1 ? " number" : " numbers") + ", got " +
         std::to_string(got) + (got == 0 ? "" : " ('" + shown + "')");
}

Eigen::VectorXd parseVector(const char* text, int expectedSize, bool allowInfinite, std::string& error) {
  const std::vector<std::string> t = tokens(text);
  if ((expectedSize >= 0 && static_cast<int>(t.size()) != expectedSize) || (expectedSize < 0 && t.empty())) {
    error = expectedSize >= 0 ? countMessage(expectedSize, t.size(), text) : "expected a list of numbers, got nothing";
    return {};
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(t.size()));
  for (size_t i = 0; i < t.size(); ++i) {
    error = checkNumber(t[i], allowInfinite, v[static_cast<Eigen::Index>(i)]);
    if (!error.empty()) {
      if (t.size() > 1) error = "entry " + std::to_string(i + 1) + ": " + error;
      return {};
    }
  }
  return v;
}

int parseInteger(const char* text, std::string& error) {
  const std::vector<std::string> t = tokens(text);
  if (t.size() != 1) {
    error = t.empty() ? "expected an integer, got nothing" : "expected one integer, got '" + std::string(text) + "'";
    return 0;
  }
  int value = 0;
  const char* first = t[0].data();
  const char* last = first + t[0].size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last) error = "expected an integer, got '" + t[0] + "'";
  return value;
}

}  // namespace

XmlElement::XmlElement(const tinyxml2::XMLElement* element, std::shared_ptr<const std::string> file, std::string path)
    : element_(element), file_(std::move(file)), path_(std::move(path)) {}

void XmlElement::fail(const std::string& message) const { throw ModelError(location(), message); }

void XmlElement::failAttribute(const char* attribute, const std::string& message) const {
  const tinyxml2::XMLAttribute* a = element_->FindAttribute(attribute);
  throw ModelError(SourceLocation{*file_, a ? a->GetLineNum() : line(), 0, path_ + "@" + attribute}, message);
}

std::vector<XmlElement> XmlElement::children() const {
  std::map<std::string, int> total, seen;
  for (auto* c = element_->FirstChildElement(); c; c = c->NextSiblingElement()) ++total[c->Name()];
  std::vector<XmlElement> out;
  for (auto* c = element_->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string n = c->Name();
    const int k = ++seen[n];
    std::string path = path_ + "/" + n;
    if (total[n] > 1) path.append("[").append(std::to_string(k)).append("]");
    out.emplace_back(c, file_, std::move(path));
  }
  return out;
}

std::optional<XmlElement> XmlElement::optionalChild(const char* name) const {
  const tinyxml2::XMLElement* c = element_->FirstChildElement(name);
  if (!c) return std::nullopt;
  if (const tinyxml2::XMLElement* again = c->NextSiblingElement(name))
    XmlElement(again, file_, path_ + "/" + name).fail(std::string("<") + name + "> given twice (first on line " +
                                                     std::to_string(c->GetLineNum()) + ")");
  return XmlElement(c, file_, path_ + "/" + name);
}

XmlElement XmlElement::child(const char* name) const {
  std::optional<XmlElement> c = optionalChild(name);
  if (!c) fail(std::string("missing element <") + name + ">");
  return *c;
}

void XmlElement::allowChildren(std::initializer_list<const char*> allowed) const {
  allowChildren(allowed, {}, "", nullptr);
}

void XmlElement::allowChildren(std::initializer_list<const char*> allowed, std::initializer_list<const char*> ignored,
                               const std::string& why, const std::function<void(const std::string&)>& warn) const {
  auto among = [](const char* name, std::initializer_list<const char*> names) {
    for (const char* n : names)
      if (std::strcmp(name, n) == 0) return true;
    return false;
  };
  // The children's indexed paths are built only for an error or a warning: building them for
  // every check was most of the time spent reading a bodies file.
  for (auto* c = element_->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (among(c->Name(), allowed)) continue;
    if (among(c->Name(), ignored)) {
      for (const XmlElement& child : children())
        if (child.element_ == c) warn(child.location().str() + ": <" + child.name() + "> ignored: " + why);
      continue;
    }
    std::string list;
    for (const char* a : allowed) list.append(list.empty() ? "<" : ", <").append(a).append(">");
    const std::string expected = list.empty() ? "it has no child elements" : "trispace reads " + list;
    for (const XmlElement& child : children())
      if (child.element_ == c) child.fail("unknown element <" + child.name() + "> in <" + name() + "> (" + expected + ")");
  }
}

std::string XmlElement::attribute(const char* name) const {
  const char* v = element_->Attribute(name);
  if (!v) fail(std::string("missing attribute '") + name + "'");
  return v;
}

std::optional<std::string> XmlElement::optionalAttribute(const char* name) const {
  const char* v = element_->Attribute(name);
  if (!v) return std::nullopt;
  return std::string(v);
}

bool XmlElement::boolAttribute(const char* name, bool fallback) const {
  const char* v = element_->Attribute(name);
  if (!v) return fallback;
  const std::string s = v;
  if (s == "true") return true;
  if (s == "false") return false;
  failAttribute(name, "expected true or false, got '" + s + "'");
}

double XmlElement::numberAttribute(const char* name) const {
  const std::vector<std::string> t = tokens(attribute(name).c_str());
  if (t.size() != 1) failAttribute(name, countMessage(1, t.size(), element_->Attribute(name)));
  double value = 0.0;
  const std::string error = checkNumber(t[0], false, value);
  if (!error.empty()) failAttribute(name, error);
  return value;
}

Eigen::VectorXd XmlElement::vectorAttribute(const char* name, int expectedSize, bool allowInfinite) const {
  const std::string text = attribute(name);
  std::string error;
  Eigen::VectorXd v = parseVector(text.c_str(), expectedSize, allowInfinite, error);
  if (!error.empty()) failAttribute(name, error);
  return v;
}

double XmlElement::number() const { return vector(1)[0]; }

int XmlElement::integerAttribute(const char* name) const {
  const std::string text = attribute(name);
  std::string error;
  const int value = parseInteger(text.c_str(), error);
  if (!error.empty()) failAttribute(name, error);
  return value;
}

int XmlElement::integer() const {
  std::string error;
  const int value = parseInteger(element_->GetText(), error);
  if (!error.empty()) fail(error);
  return value;
}

Eigen::VectorXd XmlElement::vector(int expectedSize) const {
  std::string error;
  Eigen::VectorXd v = parseVector(element_->GetText(), expectedSize, false, error);
  if (!error.empty()) fail(error);
  return v;
}

XmlDocument::XmlDocument(const std::string& path)
    : file_(std::make_shared<const std::string>(path)), doc_(std::make_unique<tinyxml2::XMLDocument>()) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(SourceLocation{path, 0, 0, ""}, "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  if (doc_->Parse(s.data(), s.size()) != tinyxml2::XML_SUCCESS) {
    // tinyxml2 says "Error=NAME ErrorID=.. Line number=N: XMLElement name=links"; keep the
    // name and the element.
    std::string message = std::string("malformed XML (") + doc_->ErrorName() + ")";
    const std::string detail = doc_->ErrorStr() ? doc_->ErrorStr() : "";
    const std::string elementTag = "XMLElement name=";
    if (const size_t at = detail.find(elementTag); at != std::string::npos)
      message += " in element <" + detail.substr(at + elementTag.size()) + ">";
    throw ModelError(SourceLocation{path, doc_->ErrorLineNum(), 0, ""}, message);
  }
}

XmlElement XmlDocument::root(const char* expectedName, const char* hint) const {
  const tinyxml2::XMLElement* r = doc_->RootElement();
  if (!r) throw ModelError(SourceLocation{*file_, 0, 0, ""}, std::string("no root element (expected <") + expectedName + ">)");
  XmlElement root(r, file_, r->Name());
  if (root.name() != expectedName)
    root.fail("the root element is <" + root.name() + ">, expected <" + expectedName +
              "> (" + hint + ")");
  return root;
}

std::string sanitiseName(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    if (std::isalnum(c)) out += static_cast<char>(std::tolower(c));
    else if (!out.empty() && out.back() != '_') out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

}  // namespace trispace::io
