// Model -> URDF + sidecar (docs/urdf.md). Our link frames carry no fixed rotation, so every
// joint origin has rpy 0; a joint of k dofs becomes k one-dof URDF joints, in the order its
// motions are applied, through massless links "<link>__1" ... "<link>__<k-1>".
#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "model_yaml.hpp"
#include "trispace/io/urdf.hpp"

namespace trispace {

namespace {

// URDF has no infinite joint limit: an unlimited coordinate is written as +-1e300, which the
// reader takes back as no limit (a continuous joint when a revolute one has neither).
constexpr double kNoLimit = 1e300;

// The shortest text that reads back as the same double (0.18, not 0.17999999999999999).
std::string num(double v) {
  char buf[40];
  const std::to_chars_result end = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end.ptr);
}

// Text in an XML attribute.
std::string xml(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string vec(const Vec3& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }

double limit(double v) { return std::isinf(v) ? (v > 0 ? kNoLimit : -kNoLimit) : v; }

// The one-dof URDF joint driving coordinate `coordinate` of link `link`.
std::string jointName(const Link& link, int coordinate) {
  return jointDofs(link.joint.type) == 1 ? link.name + "_joint" : link.name + "_q" + std::to_string(coordinate + 1);
}

// A thin cylinder from the joint to the link's end, so that RViz shows the robot.
void writeVisual(std::ostream& out, const Vec3& end) {
  if (!(end.norm() > 0.0)) return;
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), end);
  const Vec3 ypr = q.toRotationMatrix().eulerAngles(2, 1, 0);  // URDF rpy: R = Rz(y) Ry(p) Rx(r)
  out << "    <visual>\n      <origin xyz=\"" << vec(end / 2) << "\" rpy=\"" << num(ypr[2]) << " " << num(ypr[1]) << " "
      << num(ypr[0]) << "\"/>\n      <geometry><cylinder radius=\"0.01\" length=\"" << num(end.norm())
      << "\"/></geometry>\n    </visual>\n";
}

}  // namespace

UrdfFiles modelToUrdf(const Model& model, const std::string& sidecarName) {
  std::ostringstream urdf, joints, ends;
  std::set<std::string> names = {"base"};
  auto unique = [&](const std::string& name) {
    if (!names.insert(name).second)
      throw ModelError("export-urdf: the URDF name '" + name + "' would be used twice (a link named like a joint or "
                       "an intermediate link of another): rename the link");
    return name;
  };
  urdf << "<?xml version=\"1.0\"?>\n<!-- Written by trispace export-urdf from the model '" << xml(model.name) << "'"
       << (sidecarName.empty() ? "" : "; its cables, active joints and initial state are in " + sidecarName)
       << " (docs/urdf.md). -->\n<robot name=\"" << xml(model.name) << "\">\n  <link name=\"base\"/>\n";
  for (int k = 0; k < model.numLinks(); ++k) {
    const Link& link = model.links[k];
    const Joint& j = link.joint;
    const int first = model.linkFirstDof[k], count = model.linkNumDofs[k];
    for (int s = 0; s < count; ++s) {
      const int i = model.dofSequence[first + s], coordinate = i - first;
      const DofPrimitive& prim = model.dofPrimitive[i];
      const std::string parent = s == 0 ? model.linkName(link.parent) : link.name + "__" + std::to_string(s);
      const std::string child = s == count - 1 ? link.name : link.name + "__" + std::to_string(s + 1);
      if (s < count - 1) urdf << "  <link name=\"" << xml(unique(child)) << "\"/>\n";
      const double lo = j.qMin[coordinate], hi = j.qMax[coordinate];
      const bool continuous = prim.revolute && std::isinf(lo) && std::isinf(hi);
      const std::string name = unique(jointName(link, coordinate));
      const double effort = j.actuated ? std::max(std::fabs(j.effortMin[coordinate]), std::fabs(j.effortMax[coordinate])) : 0.0;
      urdf << "  <joint name=\"" << xml(name) << "\" type=\""
           << (continuous ? "continuous" : prim.revolute ? "revolute" : "prismatic") << "\">\n    <parent link=\"" << xml(parent)
           << "\"/>\n    <child link=\"" << xml(child) << "\"/>\n    <origin xyz=\"" << vec(s == 0 ? j.location : Vec3::Zero())
           << "\" rpy=\"0 0 0\"/>\n    <axis xyz=\"" << vec(prim.axis >= 0 ? Vec3(Vec3::Unit(prim.axis)) : prim.direction)
           << "\"/>\n    <limit" << (continuous ? "" : " lower=\"" + num(limit(lo)) + "\" upper=\"" + num(limit(hi)) + "\"")
           << " effort=\"" << num(effort) << "\" velocity=\"0\"/>\n  </joint>\n";
      joints << "  " << YAML::Node(name) << ": {q_initial: " << num(j.qInitial[coordinate]);
      if (j.actuated)
        joints << ", actuated: true, effort_min: " << num(j.effortMin[coordinate])
               << ", effort_max: " << num(j.effortMax[coordinate]);
      joints << "}\n";
    }
    const Mat3& I = link.inertia;
    urdf << "  <link name=\"" << xml(unique(link.name)) << "\">\n    <inertial>\n      <origin xyz=\"" << vec(link.com)
         << "\" rpy=\"0 0 0\"/>\n      <mass value=\"" << num(link.mass) << "\"/>\n      <inertia ixx=\"" << num(I(0, 0))
         << "\" ixy=\"" << num(I(0, 1)) << "\" ixz=\"" << num(I(0, 2)) << "\" iyy=\"" << num(I(1, 1)) << "\" iyz=\""
         << num(I(1, 2)) << "\" izz=\"" << num(I(2, 2)) << "\"/>\n    </inertial>\n";
    writeVisual(urdf, link.end);
    urdf << "  </link>\n";
    if (link.end.norm() > 0.0) ends << "  " << YAML::Node(link.name) << ": {end: [" << num(link.end[0]) << ", " << num(link.end[1])
                                    << ", " << num(link.end[2]) << "]}\n";
  }
  urdf << "</robot>\n";

  std::ostringstream sidecar;
  sidecar << "# trispace URDF sidecar (docs/urdf.md): what the URDF cannot say about its robot\nname: "
          << YAML::Node(model.name) << "\ngravity: [" << num(model.gravity[0]) << ", " << num(model.gravity[1]) << ", "
          << num(model.gravity[2]) << "]\njoints:\n" << joints.str();
  if (!ends.str().empty()) sidecar << "links:\n" << ends.str();
  sidecar << io::cablesAndOperationalSpacesYaml(model);
  return UrdfFiles{urdf.str(), sidecar.str()};
}

}  // namespace trispace
