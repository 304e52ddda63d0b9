#pragma once
// CASPR XML models (bodies, cables, operational spaces, trajectories). See docs/caspr.md.

#include <string>

#include "trispace/model/model.hpp"

namespace trispace {

// A directory holding <name>_bodies.xml, <name>_cables.xml and optionally
// <name>_operational_spaces.xml.
Model loadCasprModel(const std::string& directory);

}  // namespace trispace
