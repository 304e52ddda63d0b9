#pragma once
// The cables and operational spaces of a model document, shared by the YAML model reader and the
// URDF sidecar (docs/urdf.md), whose link names are the URDF's and whose points are in the URDF
// links' frames. Private to the library.

#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "trispace/model/model.hpp"
#include "yaml_node.hpp"

namespace trispace::io {

// Where a named frame lies on the model: on link `link` (0 = the base), its origin at `origin`
// and its axes rotated by `rotation` in that link's frame. A model's own links are their frames.
struct LinkFrame {
  int link = 0;
  Vec3 origin = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
};
// The frame a link name means, or nothing when it has none: `whyNot` then says why, to follow
// "attachment on link 'x', " (it comes in as "which does not exist").
using FrameLookup = std::function<std::optional<LinkFrame>(const std::string& name, std::string& whyNot)>;

// Reads root's `cables` and `operational_spaces` (docs/model-format.md) into `model`, their link
// names resolved by `frames` and their points moved into the model links' frames.
void readCablesAndOperationalSpaces(const YamlNode& root, Model& model, const FrameLookup& frames);
// Those two sections as modelToYaml writes them (empty sections are left out).
std::string cablesAndOperationalSpacesYaml(const Model& model);
// [a, b, c] with .inf / -.inf, at the stream's precision.
void writeYamlVector(std::ostream& out, const Eigen::Ref<const VecX>& v);

}  // namespace trispace::io
