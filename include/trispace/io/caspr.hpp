#pragma once
// CASPR XML models: bodies, cables, operational spaces, and the operational quintic-spline
// trajectories. What maps to what, and what is not supported, is in docs/caspr.md. Every reader
// throws ModelError naming the file, the line and the element path, for example
// "robot_bodies.xml:12: bodies_system/links/link_rigid[2]/joint@type: unknown joint type ...".

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "trispace/model/model.hpp"

namespace trispace {

struct CasprOptions {
  // The cable set to use; empty = the file's default_cable_set.
  std::string cableSet;
  // The operational set to use; empty = the file's default_operational_set (a file whose
  // default is "" gives a model without operational spaces).
  std::string opSet;
  // CASPR gives actuated joints no effort bounds: every actuated dof gets [-bound, bound]
  // (N or N m). Our shipped models choose per-robot bounds instead (models/*.yaml).
  double defaultEffortBound = 100.0;
  // Model name; empty = the bodies file name without "_bodies.xml" (BMArm_bodies.xml -> BMArm).
  std::string name;
  // Told each element that is read past with a warning (one CASPR ignores too and that changes
  // nothing in the model, such as <force_error>): "file:line: path: ...". Empty = written to
  // standard error as "trispace: warning: ...".
  std::function<void(const std::string&)> warn;
};

// A model from its CASPR files; opspaceXml may be empty (no operational spaces).
Model loadCasprModel(const std::string& bodiesXml, const std::string& cablesXml, const std::string& opspaceXml,
                     const CasprOptions& options = {});

// A model from a directory holding <name>_bodies.xml, <name>_cables.xml and optionally
// <name>_operational_spaces.xml (or from the path of the bodies file itself). A missing or
// ambiguous file is a ModelError listing what was found.
Model loadCasprModel(const std::string& directory, const CasprOptions& options = {});

// The files loadCasprModel(directory) uses; opspace is empty when the directory has none.
struct CasprModelFiles {
  std::string bodies, cables, opspace;
};
CasprModelFiles findCasprModelFiles(const std::string& directory);

// One operational-space quintic-spline trajectory, as plain data (the caller builds the spline).
struct CasprTrajectory {
  std::string id;
  std::vector<double> times;  // absolute, first = 0, strictly increasing; one per waypoint
  Eigen::MatrixXd y, ydot, yddot;  // one row per waypoint; omitted y_dot / y_ddot are zero
  double timeStep = 0.0;           // the file's time_step (s)
};

// Every <quintic_spline_trajectory> under <operational_trajectories>, in file order. Other kinds
// (linear, cubic, parabolic blend, file) and the joint trajectories are not returned; ask for one
// by id with loadCasprOperationalTrajectory to get an error saying so. When expectedDim >= 0,
// every waypoint vector must have that many numbers (the model's operational dimension r).
std::vector<CasprTrajectory> loadCasprOperationalTrajectories(const std::string& trajectoriesXml,
                                                              int expectedDim = -1);

// The operational quintic-spline trajectory with this id; an unknown id or another kind of
// trajectory is a ModelError listing the ids that can be used.
CasprTrajectory loadCasprOperationalTrajectory(const std::string& trajectoriesXml, const std::string& id,
                                               int expectedDim = -1);

}  // namespace trispace
