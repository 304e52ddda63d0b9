#include "trispace/trajectory/shape_table.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace trispace {

const std::vector<ShapeTypeInfo>& shapeTypes() {
  static const std::vector<ShapeTypeInfo> types = [] {
    std::vector<ShapeTypeInfo> out;
    forEachShape([&](const auto& spec) {
      ShapeTypeInfo t{spec.type, spec.className, spec.summary, {}};
      for (const auto& f : spec.fields)
        t.fields.push_back({f.key, f.integer != nullptr, f.defaultValue, f.unit, f.meaning});
      out.push_back(std::move(t));
    });
    return out;
  }();
  return types;
}

const ShapeTypeInfo* findShapeType(std::string_view type) {
  for (const auto& t : shapeTypes())
    if (t.type == type) return &t;
  return nullptr;
}

std::shared_ptr<const Trajectory> makeShape(std::string_view type, const ShapeFrame& frame, const ShapeValues& values) {
  std::shared_ptr<const Trajectory> shape;
  forEachShape([&](const auto& spec) {
    using Shape = typename std::decay_t<decltype(spec)>::Shape;
    if (!shape && type == spec.type) shape = std::make_shared<Shape>(shapeParams(spec, frame, values));
  });
  return shape;
}

std::string formatShapeDefault(double value) {
  constexpr double pi = std::numbers::pi;
  if (value == pi) return "pi";
  if (value == pi / 2) return "pi/2";
  std::ostringstream s;
  s << value;
  return s.str();
}

}  // namespace trispace
