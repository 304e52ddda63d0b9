#pragma once
// Export of a Model as MuJoCo MJCF (XML), for viewing a robot in MuJoCo and for checking our
// dynamics against an independent engine. docs/mjcf.md says what maps to what.
//
// Links become nested bodies (pos = joint location, inertial = mass, CoM, full inertia), each
// joint a sequence of hinge/slide joints in that body (one per dof, in dofPrimitives order: MuJoCo
// moves each later joint's axis with the earlier ones, as we do), cable attachment points and
// operational points sites, cables spatial tendons through their sites, and the actuation vector
// a = [f; tau] actuators in that order: a motor on each cable's tendon with gear -1 (a tension f
// pulls with -L^T f) and a motor on each active dof. So MuJoCo's ctrl is our a.

#include <string>
#include <vector>

#include "trispace/model/model.hpp"

namespace trispace {

struct MjcfOptions {
  std::string integrator = "RK4";   // MuJoCo <option integrator>: "Euler", "RK4" or "implicit"
  double timestep = 0.001;          // s, MuJoCo <option timestep>
  bool enforceJointLimits = false;  // false: joints limited="false" (range written for reference only)
  bool viewGeoms = true;            // capsules joint -> end for viewing (no collision, no mass)
  double geomRadius = 0.0;          // capsule radius (m); 0 = 5 % of the longest link
};

// The name every exported element gets, indexed as in our Model, and where our dofs land in
// MuJoCo's qpos/qvel. Names are sanitised to [A-Za-z0-9_] and unique across the whole file.
struct MjcfLayout {
  std::vector<std::string> bodies;                        // per link
  std::vector<std::string> joints;                        // per dof, our q order: "<link>_q<i>", i 1-based in q
  std::vector<std::vector<std::string>> attachmentSites;  // per cable, per attachment: "<cable>_p<s>"
  std::vector<std::string> tendons;                       // per cable
  std::vector<std::string> opSites;                       // per operational space: "op_<name>"
  std::vector<std::string> actuators;                     // per entry of a = [f; tau]
  // MuJoCo numbers bodies (so joints and dofs) depth first in XML order, ours by link list
  // order; they differ when a later link hangs on an earlier branch. mujocoDof[i] is the qpos
  // (= qvel) index of our dof i.
  std::vector<int> mujocoDof;
};

MjcfLayout mjcfLayout(const Model& model);

// The MJCF document. Throws ConfigError on invalid options.
std::string modelToMjcf(const Model& model, const MjcfOptions& options = {});
// The same, written to a file (throws ConfigError when it cannot be written).
void saveModelMjcf(const Model& model, const std::string& path, const MjcfOptions& options = {});

}  // namespace trispace
