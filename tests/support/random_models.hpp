#pragma once
// Random robot models and states for tests: every joint type, branching trees, cables that span
// several links, and operational spaces of every kind.
#include <Eigen/Geometry>
#include <random>
#include <string>

#include "trispace/io/model_io.hpp"
#include "trispace/model/model.hpp"

namespace trispace::test {

// The inertia of a random box of mass `mass`, rotated at random: positive definite, and physical
// (its principal moments satisfy A + B >= C, which MuJoCo checks).
inline Mat3 randomInertia(std::mt19937& rng, double mass) {
  std::uniform_real_distribution<double> size(0.05, 0.5), angle(-3.0, 3.0);
  const double x = size(rng), y = size(rng), z = size(rng);
  const Vec3 principal = mass / 12.0 * Vec3(y * y + z * z, x * x + z * z, x * x + y * y);
  const Mat3 rot = (Eigen::AngleAxisd(angle(rng), Vec3::UnitX()) * Eigen::AngleAxisd(angle(rng), Vec3::UnitY()) *
                    Eigen::AngleAxisd(angle(rng), Vec3::UnitZ()))
                       .toRotationMatrix();
  const Mat3 inertia = rot * principal.asDiagonal() * rot.transpose();
  return 0.5 * (inertia + inertia.transpose());
}

inline Vec3 randomVec3(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vec3(u(rng), u(rng), u(rng));
}

// A link with the given joint type (all joint types when cycling through them). withPulleys:
// cables whose second point is on a link leave the base over a pulley (random radius and entry).
inline Model randomModel(std::mt19937& rng, int numLinks, int firstJointType = -1, bool withCables = true,
                         bool withPulleys = false) {
  Model model;
  model.name = "random";
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int k = 0; k < numLinks; ++k) {
    Link link;
    link.name = "link" + std::to_string(k + 1);
    link.parent = k == 0 ? 0 : std::uniform_int_distribution<int>(0, k)(rng);
    const int type = (k == 0 && firstJointType >= 0) ? firstJointType : std::uniform_int_distribution<int>(0, kJointTypeCount - 1)(rng);
    link.joint.type = static_cast<JointType>(type);
    const int nd = jointDofs(link.joint.type);
    link.joint.location = randomVec3(rng, 0.4);
    if (jointHasAxis(link.joint.type)) link.joint.axis = randomVec3(rng, 1.0).normalized();
    link.joint.qInitial = VecX::Zero(nd);
    link.joint.qMin = VecX::Constant(nd, -3.0);
    link.joint.qMax = VecX::Constant(nd, 3.0);
    link.mass = 0.2 + 2.0 * u01(rng);
    link.com = randomVec3(rng, 0.3);
    link.inertia = randomInertia(rng, link.mass);
    link.end = randomVec3(rng, 0.5);
    if (u01(rng) < 0.3) {
      link.joint.actuated = true;
      link.joint.effortMin = VecX::Constant(nd, -10.0);
      link.joint.effortMax = VecX::Constant(nd, 10.0);
    }
    model.links.push_back(link);
  }
  if (withCables) {
    const int m = numLinks + 3;
    for (int c = 0; c < m; ++c) {
      Cable cable;
      cable.name = "c" + std::to_string(c);
      cable.fMin = 1.0;
      cable.fMax = 100.0;
      const int points = std::uniform_int_distribution<int>(2, 4)(rng);
      for (int s = 0; s < points; ++s) {
        // First point on the base, the others anywhere (so cables span several links).
        const int link = s == 0 ? 0 : std::uniform_int_distribution<int>(0, numLinks)(rng);
        cable.attachments.push_back({link, randomVec3(rng, 1.0) + (link == 0 ? Vec3(0, 0, 2.0) : Vec3::Zero())});
      }
      if (withPulleys && cable.attachments[1].link != 0) {
        cable.hasPulley = true;
        cable.pulley.radius = 0.02 + 0.2 * u01(rng);
        cable.pulley.entry = randomVec3(rng, 1.0).normalized();
      }
      model.cables.push_back(cable);
    }
  }
  const int last = numLinks;
  OperationalSpace pos;
  pos.name = "pos";
  pos.kind = OpSpaceKind::Position;
  pos.link = last;
  pos.offset = randomVec3(rng, 0.3);
  pos.axes = {true, u01(rng) < 0.5, true};
  model.opSpaces.push_back(pos);
  OperationalSpace pose;
  pose.name = "pose";
  pose.kind = OpSpaceKind::Pose;
  pose.link = std::uniform_int_distribution<int>(1, numLinks)(rng);
  pose.offset = randomVec3(rng, 0.3);
  model.opSpaces.push_back(pose);
  OperationalSpace ori;
  ori.name = "ori";
  ori.kind = OpSpaceKind::Orientation;
  ori.link = 1;
  model.opSpaces.push_back(ori);
  model.finalize();
  return model;
}

inline VecX randomVector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VecX v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

// A random state within the joint limits (or +-1 rad / m of q_initial where unlimited).
inline VecX randomState(std::mt19937& rng, const Model& model, double spread = 1.0) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  VecX q(model.n);
  for (int i = 0; i < model.n; ++i) {
    const double lo = std::isfinite(model.qMin[i]) ? model.qMin[i] : model.qInitial[i] - spread;
    const double hi = std::isfinite(model.qMax[i]) ? model.qMax[i] : model.qInitial[i] + spread;
    q[i] = lo + (hi - lo) * u(rng);
  }
  return q;
}

inline std::string shippedModelPath(const std::string& name) {
  return std::string(TRISPACE_SOURCE_DIR) + "/models/" + name + ".yaml";
}

inline const std::vector<std::string>& shippedModels() {
  static const std::vector<std::string> names = {"bmarm", "spiderarm", "fastkit_planar"};
  return names;
}

// The generated chains of models/generated/ (tools/generate_chain.py), all cheap enough for the model
// checks (n = 48 too: a fraction of a second). Paths for shippedModelPath.
inline const std::vector<std::string>& generatedModels() {
  static const std::vector<std::string> names = {"generated/chain_n4", "generated/chain_n8", "generated/chain_n12",
                                                 "generated/chain_n24", "generated/chain_n48"};
  return names;
}

}  // namespace trispace::test
