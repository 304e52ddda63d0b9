#pragma once
// The one table of the parametric shapes of shapes.hpp: per shape its experiment-file type and
// class name, and per field of its params struct the key, the member it sets, the unit and the
// meaning (the default is the params struct's own). The experiment reader (its allowed keys, its
// "expected ..." texts), the Python bindings and the docs (checked against it by
// tests/trajectory/test_shape_table.cpp) all read this table, so adding a shape is its class
// and params struct in shapes.hpp and one entry in shapeSpecs() below.

#include <memory>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "trispace/trajectory/shapes.hpp"

namespace trispace {

// One field of a shape's params struct: a real or an integer member. No field is required: one
// not given keeps the params struct's default.
template <typename Params>
struct ShapeField {
  const char* key;  // in experiment files, and the Python keyword argument
  double Params::*real = nullptr;
  int Params::*integer = nullptr;
  const char* unit;     // "m", "rad", "s", or "" for a count
  const char* meaning;  // a few words, for the Python docstrings
  double defaultValue;  // the params struct's
  ShapeField(const char* k, double Params::*m, const char* u, const char* what)
      : key(k), real(m), unit(u), meaning(what), defaultValue(Params{}.*m) {}
  ShapeField(const char* k, int Params::*m, const char* u, const char* what)
      : key(k), integer(m), unit(u), meaning(what), defaultValue(Params{}.*m) {}
};

template <typename ShapeT, typename ParamsT>
struct ShapeSpec {
  using Shape = ShapeT;
  using Params = ParamsT;
  const char* type;       // the experiment file's `type:`
  const char* className;  // the class, in C++ and in Python
  const char* summary;    // what it draws, for the Python docstring
  std::vector<ShapeField<Params>> fields;  // every member of Params but the frame, in its order
};

// The keys of a shape's frame (ShapeFrame), which every shape takes besides its fields; centre
// is required in an experiment file.
inline constexpr const char* kShapeFrameKeys[] = {"centre", "normal", "u_hint", "u", "v", "orientation"};

// The table.
inline const auto& shapeSpecs() {
  static const auto table = std::make_tuple(
      ShapeSpec<Star, StarParams>{
          "star",
          "Star",
          "a regular five-pointed star drawn through its outer vertices in pentagram order, at rest at each vertex",
          {{"radius", &StarParams::radius, "m", "centre to an outer vertex"},
           {"first_vertex_angle", &StarParams::firstVertexAngle, "rad", "angle of vertex 0 from u towards v"},
           {"duration", &StarParams::duration, "s", "all laps"},
           {"laps", &StarParams::laps, "", "times round the star"}}},
      ShapeSpec<Rectangle, RectangleParams>{
          "rectangle",
          "Rectangle",
          "width along u, height along v, counter-clockwise about w, at rest at each corner",
          {{"width", &RectangleParams::width, "m", "along u"},
           {"height", &RectangleParams::height, "m", "along v"},
           {"duration", &RectangleParams::duration, "s", "all laps"},
           {"laps", &RectangleParams::laps, "", "times round the rectangle"}}},
      ShapeSpec<Toroidal, ToroidalParams>{
          "toroidal",
          "Toroidal",
          "a helix wound on a torus of axis w",
          {{"major_radius", &ToroidalParams::majorRadius, "m", "torus axis to tube centre"},
           {"minor_radius", &ToroidalParams::minorRadius, "m", "tube radius, below major_radius"},
           {"turns", &ToroidalParams::turns, "", "windings round the tube per lap"},
           {"laps", &ToroidalParams::laps, "", "laps round the torus axis"},
           {"duration", &ToroidalParams::duration, "s", "all laps"}}},
      ShapeSpec<SphericalHelix, SphericalHelixParams>{
          "spherical_helix",
          "SphericalHelix",
          "a helix on a sphere about the polar axis w",
          {{"radius", &SphericalHelixParams::radius, "m", "of the sphere"},
           {"turns", &SphericalHelixParams::turns, "", "azimuthal turns from start to end (any real)"},
           {"polar_start", &SphericalHelixParams::polarStart, "rad", "in [0, pi], from +w"},
           {"polar_end", &SphericalHelixParams::polarEnd, "rad", "in [0, pi], not polar_start"},
           {"duration", &SphericalHelixParams::duration, "s", "start to end"}}},
      ShapeSpec<Rose, RoseParams>{
          "rose",
          "Rose",
          "a rhodonea r = A cos(k phi) in the (u, v) plane, starting at its centre",
          {{"amplitude", &RoseParams::amplitude, "m", "A, the petal length"},
           {"k", &RoseParams::k, "", "angular frequency >= 1: k petals for odd k, 2k for even k"},
           {"laps", &RoseParams::laps, "", "times round the whole rose"},
           {"duration", &RoseParams::duration, "s", "all laps"}}},
      ShapeSpec<CylindricalSine, CylindricalSineParams>{
          "cylindrical_sine",
          "CylindricalSine",
          "a sine wave wound round a cylinder of axis w",
          {{"radius", &CylindricalSineParams::radius, "m", "of the cylinder"},
           {"amplitude", &CylindricalSineParams::amplitude, "m", "of the sine, along w"},
           {"waves", &CylindricalSineParams::waves, "", "sine periods per turn"},
           {"laps", &CylindricalSineParams::laps, "", "turns round the axis"},
           {"duration", &CylindricalSineParams::duration, "s", "all laps"}}});
  return table;
}

// f(spec) for every shape of the table, in its order.
template <typename F>
void forEachShape(F&& f) {
  std::apply([&](const auto&... spec) { (f(spec), ...); }, shapeSpecs());
}

// Where a shape's field values come from: an experiment file's mapping, Python keyword arguments.
class ShapeValues {
 public:
  virtual ~ShapeValues() = default;
  virtual bool has(const char* key) const = 0;
  // Asked only for keys it has.
  virtual double real(const char* key) const = 0;
  virtual int integer(const char* key) const = 0;
};

// A shape's params: the frame, the fields values has, and the params struct's defaults for the
// others.
template <typename Spec>
typename Spec::Params shapeParams(const Spec& spec, const ShapeFrame& frame, const ShapeValues& values) {
  typename Spec::Params p;
  p.frame = frame;
  for (const auto& f : spec.fields) {
    if (!values.has(f.key)) continue;
    if (f.real) p.*f.real = values.real(f.key);
    else p.*f.integer = values.integer(f.key);
  }
  return p;
}

// The table without its types, for messages and the docs.
struct ShapeFieldInfo {
  std::string key;
  bool integer = false;
  double defaultValue = 0.0;
  std::string unit, meaning;
};
struct ShapeTypeInfo {
  std::string type, className, summary;
  std::vector<ShapeFieldInfo> fields;
};
const std::vector<ShapeTypeInfo>& shapeTypes();
const ShapeTypeInfo* findShapeType(std::string_view type);  // nullptr: not a shape

// The shape of that type (throws ConfigError for values it cannot use); nullptr when the type is
// not a shape.
std::shared_ptr<const Trajectory> makeShape(std::string_view type, const ShapeFrame& frame, const ShapeValues& values);

// A default as the docs write it: "pi/2", "pi", "0.1", "8".
std::string formatShapeDefault(double value);

}  // namespace trispace
