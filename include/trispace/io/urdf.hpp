#pragma once
// URDF robots with a YAML cable sidecar (docs/urdf.md). The URDF gives the links, joints,
// inertials and limits; the sidecar what URDF cannot say: cables (attachment points per URDF link,
// in that link's frame, via points, pulleys), active joints and their effort bounds, initial
// joint values, link ends and operational spaces. Errors name the file, the line and the element
// (URDF) or key (sidecar).

#include <functional>
#include <string>

#include "trispace/model/model.hpp"

namespace trispace {

struct UrdfOptions {
  // Told of each thing read past with a warning ("file:line: joint 'x': ..."); empty = written to
  // standard error as "trispace: warning: ...".
  std::function<void(const std::string&)> warn;
};

// Whether this build reads URDF (it needs liburdfdom; loadUrdfModel throws a ModelError saying so
// otherwise). Writing URDF needs nothing.
bool urdfReaderAvailable();

// A model from a URDF file and its sidecar.
Model loadUrdfModel(const std::string& urdfPath, const std::string& sidecarPath, const UrdfOptions& options = {});

// Where a URDF's sidecar is when none is named: beside it, robot.urdf -> robot.cables.yaml (as
// export-urdf writes it).
std::string urdfSidecarPath(const std::string& urdfPath);

// The model as URDF (for robot_state_publisher and RViz) and its sidecar: loadUrdfModel of the
// two gives the model back (the same l, L, M, C, G to round-off). Each multi-dof joint becomes a
// chain of one-dof URDF joints through massless links; `sidecarName` is the sidecar's file name,
// quoted in the URDF's header comment.
struct UrdfFiles {
  std::string urdf, sidecar;
};
UrdfFiles modelToUrdf(const Model& model, const std::string& sidecarName = "");

}  // namespace trispace
