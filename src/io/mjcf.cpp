#include "trispace/io/mjcf.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

namespace trispace {

namespace {

// Shortest text that reads back as the same double, so the export loses nothing.
std::string num(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}

// Sizes for viewing only need a few digits.
std::string viewNum(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v, std::chars_format::general, 3);
  return std::string(buffer, result.ptr);
}

std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string xmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// Hands out names made of [A-Za-z0-9_.-], unique across the document.
class NameTable {
 public:
  NameTable() { used_.insert("world"); }  // MuJoCo's name for the worldbody
  std::string take(const std::string& wanted, const std::string& fallback) {
    std::string base;
    for (char c : wanted) base += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-') ? c : '_';
    if (base.empty()) base = fallback;
    std::string name = base;
    for (int suffix = 2; !used_.insert(name).second; ++suffix) name = base + "_" + std::to_string(suffix);
    return name;
  }

 private:
  std::set<std::string> used_;
};

// Children of each link (index 0 = base), in link-list order: the XML nesting.
std::vector<std::vector<int>> childrenOf(const Model& model) {
  std::vector<std::vector<int>> children(model.links.size() + 1);
  for (int k = 0; k < model.numLinks(); ++k) children[model.links[k].parent].push_back(k + 1);
  return children;
}

// Links (1-based) in MuJoCo's body order: depth first, children in XML order.
std::vector<int> depthFirstLinks(const Model& model) {
  const auto children = childrenOf(model);
  std::vector<int> order;
  std::function<void(int)> visit = [&](int link) {
    for (int child : children[link]) {
      order.push_back(child);
      visit(child);
    }
  };
  visit(0);
  return order;
}

void checkOptions(const MjcfOptions& options) {
  static const std::set<std::string> integrators = {"Euler", "RK4", "implicit"};
  if (!integrators.count(options.integrator))
    throw ConfigError("MJCF export: integrator '" + options.integrator + "' is not one of Euler, RK4, implicit");
  if (!(options.timestep > 0.0) || !std::isfinite(options.timestep))
    throw ConfigError("MJCF export: timestep must be positive and finite, got " + num(options.timestep));
  if (!(options.geomRadius >= 0.0) || !std::isfinite(options.geomRadius))
    throw ConfigError("MJCF export: geom radius must be >= 0 and finite, got " + num(options.geomRadius));
}

// A size for viewing: 5 % of the longest link segment (joint location or end), or 1 % of the
// farthest cable point when the links have no length.
double viewRadius(const Model& model, const MjcfOptions& options) {
  if (options.geomRadius > 0.0) return options.geomRadius;
  double segment = 0.0, extent = 0.0;
  for (const Link& link : model.links) segment = std::max({segment, link.joint.location.norm(), link.end.norm()});
  if (segment > 0.0) return 0.05 * segment;
  for (const Cable& cable : model.cables)
    for (const Attachment& a : cable.attachments) extent = std::max(extent, a.location.norm());
  return extent > 0.0 ? 0.01 * extent : 0.01;
}

// "lo hi" with limited="true" when MuJoCo can use it as a range; otherwise not limited.
std::string rangeAttributes(const char* prefix, double lo, double hi, bool limit) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi)) return std::string(" ") + prefix + "limited=\"false\"";
  return std::string(" ") + prefix + "limited=\"" + (limit ? "true" : "false") + "\" " + prefix + "range=\"" + num(lo) +
         " " + num(hi) + "\"";
}

// The inertia as principal moments and the rotation to their axes, I = R diag(moments) R^T.
// We diagonalise it rather than write fullinertia: MuJoCo 2.2.2's own diagonalisation of
// fullinertia is off by 2e-8 relative on BMArm's upper arm, enough to fail a 1e-9 check of M.
struct PrincipalInertia {
  Vec3 moments;
  Eigen::Quaterniond quat;
};

PrincipalInertia principalInertia(const Mat3& inertia) {
  PrincipalInertia out;
  if (inertia(0, 1) == 0.0 && inertia(0, 2) == 0.0 && inertia(1, 2) == 0.0) {  // exact, and common
    out.moments = inertia.diagonal();
    out.quat = Eigen::Quaterniond::Identity();
    return out;
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia);
  Mat3 axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);  // a rotation, not a reflection
  out.moments = eig.eigenvalues();
  out.quat = Eigen::Quaterniond(axes).normalized();
  return out;
}

}  // namespace

MjcfLayout mjcfLayout(const Model& model) {
  MjcfLayout layout;
  NameTable names;
  for (const Link& link : model.links) layout.bodies.push_back(names.take(link.name, "link"));
  for (int i = 0; i < model.n; ++i)
    layout.joints.push_back(names.take(layout.bodies[model.dofLink[i]] + "_q" + std::to_string(i + 1), "q"));
  for (const Cable& cable : model.cables) layout.tendons.push_back(names.take(cable.name, "cable"));
  for (int c = 0; c < model.m; ++c) {
    std::vector<std::string> sites;
    for (size_t s = 0; s < model.cables[c].attachments.size(); ++s)
      sites.push_back(names.take(layout.tendons[c] + "_p" + std::to_string(s), "p"));
    layout.attachmentSites.push_back(sites);
  }
  for (size_t s = 0; s < model.opSpaces.size(); ++s)
    layout.opSites.push_back(
        names.take("op_" + (model.opSpaces[s].name.empty() ? std::to_string(s) : model.opSpaces[s].name), "op"));
  for (int c = 0; c < model.m; ++c) layout.actuators.push_back(names.take(layout.tendons[c] + "_tension", "f"));
  for (int i : model.activeDofs) layout.actuators.push_back(names.take(layout.joints[i] + "_motor", "tau"));

  layout.mujocoDof.assign(model.n, -1);
  int next = 0;
  for (int link : depthFirstLinks(model)) {
    const int first = model.linkFirstDof[link - 1];
    // MuJoCo applies a body's joints in the order written: our application order.
    for (int s = first; s < first + model.linkNumDofs[link - 1]; ++s) layout.mujocoDof[model.dofSequence[s]] = next++;
  }
  return layout;
}

std::string modelToMjcf(const Model& model, const MjcfOptions& options) {
  checkOptions(options);
  // A swivelling pulley is no MuJoCo tendon path (its wrapping geoms do not turn to follow).
  for (const Cable& cable : model.cables)
    if (cable.hasPulley)
      throw ModelError("MJCF export: cable '" + cable.name + "' leaves the base over a pulley, which MJCF cannot express; "
                       "use a model whose cables run between fixed points");
  const MjcfLayout layout = mjcfLayout(model);
  const auto children = childrenOf(model);
  const double radius = viewRadius(model, options);
  static const char* axisText[3] = {"1 0 0", "0 1 0", "0 0 1"};

  std::ostringstream out;
  out << "<mujoco model=\"" << xmlEscape(model.name) << "\">\n";
  out << "  <!-- Written by trispace export-mjcf (docs/mjcf.md). MuJoCo's qpos/qvel hold our q in depth-first\n"
         "       body order; the joint named <link>_q<i> is our q_i. ctrl = a = [cable tensions; active efforts]. -->\n";
  // Nothing may change the inertias we give: no inertia from geoms, no balancing, no bounds.
  out << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"false\" boundmass=\"0\""
         " boundinertia=\"0\" settotalmass=\"-1\" fusestatic=\"false\"/>\n";
  out << "  <option gravity=\"" << vec(model.gravity) << "\" timestep=\"" << num(options.timestep)
      << "\" integrator=\"" << options.integrator << "\" jacobian=\"dense\"/>\n";
  out << "  <default>\n"
         "    <joint pos=\"0 0 0\" ref=\"0\" damping=\"0\" stiffness=\"0\" armature=\"0\" frictionloss=\"0\"/>\n"
         "    <geom contype=\"0\" conaffinity=\"0\" rgba=\"0.6 0.6 0.7 1\"/>\n"
         "    <site rgba=\"0.9 0.6 0.1 1\"/>\n"
         "    <tendon width=\""
      << viewNum(0.3 * radius) << "\" rgba=\"0.2 0.5 0.9 1\"/>\n  </default>\n";

  // Sites of each link (0 = base): cable attachments, then operational points.
  std::vector<std::vector<std::string>> sites(model.links.size() + 1);
  for (int c = 0; c < model.m; ++c) {
    const auto& points = model.cables[c].attachments;
    for (size_t s = 0; s < points.size(); ++s)
      sites[points[s].link].push_back("<site name=\"" + layout.attachmentSites[c][s] + "\" pos=\"" +
                                      vec(points[s].location) + "\" size=\"" + viewNum(0.8 * radius) + "\"/>");
  }
  for (size_t s = 0; s < model.opSpaces.size(); ++s) {
    const OperationalSpace& op = model.opSpaces[s];
    sites[op.link].push_back("<site name=\"" + layout.opSites[s] + "\" pos=\"" + vec(op.offset) + "\" size=\"" +
                             viewNum(1.5 * radius) + "\" rgba=\"0.9 0.1 0.1 1\"/>");
  }

  std::function<void(int, int)> writeBody = [&](int number, int depth) {
    const std::string pad(2 * depth, ' ');
    const Link& link = model.links[number - 1];
    const PrincipalInertia principal = principalInertia(link.inertia);
    out << pad << "<body name=\"" << layout.bodies[number - 1] << "\" pos=\"" << vec(link.joint.location) << "\">\n";
    out << pad << "  <inertial pos=\"" << vec(link.com) << "\" mass=\"" << num(link.mass) << "\" quat=\""
        << num(principal.quat.w()) << " " << num(principal.quat.x()) << " " << num(principal.quat.y()) << " "
        << num(principal.quat.z()) << "\" diaginertia=\"" << vec(principal.moments) << "\"/>\n";
    const int first = model.linkFirstDof[number - 1];
    for (int s = first; s < first + model.linkNumDofs[number - 1]; ++s) {
      const int i = model.dofSequence[s];
      const DofPrimitive& prim = model.dofPrimitive[i];
      out << pad << "  <joint name=\"" << layout.joints[i] << "\" type=\"" << (prim.revolute ? "hinge" : "slide")
          << "\" axis=\"" << (prim.axis >= 0 ? axisText[prim.axis] : vec(prim.direction)) << "\""
          << rangeAttributes("", model.qMin[i], model.qMax[i], options.enforceJointLimits) << "/>\n";
    }
    if (options.viewGeoms) {
      if (link.end.norm() > radius)
        out << pad << "  <geom type=\"capsule\" fromto=\"0 0 0 " << vec(link.end) << "\" size=\"" << viewNum(radius)
            << "\"/>\n";
      else
        out << pad << "  <geom type=\"sphere\" size=\"" << viewNum(2.0 * radius) << "\"/>\n";
    }
    for (const auto& site : sites[number]) out << pad << "  " << site << "\n";
    for (int child : children[number]) writeBody(child, depth + 1);
    out << pad << "</body>\n";
  };

  out << "  <worldbody>\n";
  out << "    <light pos=\"0 0 10\" dir=\"0 0 -1\" directional=\"true\"/>\n";
  for (const auto& site : sites[0]) out << "    " << site << "\n";
  for (int child : children[0]) writeBody(child, 2);
  out << "  </worldbody>\n";

  if (model.m > 0) {
    out << "  <tendon>\n";
    for (int c = 0; c < model.m; ++c) {
      out << "    <spatial name=\"" << layout.tendons[c] << "\">\n";
      for (const auto& site : layout.attachmentSites[c]) out << "      <site site=\"" << site << "\"/>\n";
      out << "    </spatial>\n";
    }
    out << "  </tendon>\n";
  }

  if (model.m + model.p > 0) {
    out << "  <actuator>\n";
    // Cables: the tendon force is gear * ctrl = -f, so qfrc_actuator = ten_J^T (-f) = -L^T f.
    for (int c = 0; c < model.m; ++c)
      out << "    <motor name=\"" << layout.actuators[c] << "\" tendon=\"" << layout.tendons[c] << "\" gear=\"-1\""
          << rangeAttributes("ctrl", model.fMin[c], model.fMax[c], true) << "/>\n";
    for (int j = 0; j < model.p; ++j)
      out << "    <motor name=\"" << layout.actuators[model.m + j] << "\" joint=\""
          << layout.joints[model.activeDofs[j]] << "\" gear=\"1\""
          << rangeAttributes("ctrl", model.tauMin[j], model.tauMax[j], true) << "/>\n";
    out << "  </actuator>\n";
  }
  out << "</mujoco>\n";
  return out.str();
}

void saveModelMjcf(const Model& model, const std::string& path, const MjcfOptions& options) {
  const std::string text = modelToMjcf(model, options);
  std::ofstream file(path);
  if (!file) throw ConfigError("cannot open '" + path + "' for writing");
  file << text;
  if (!file) throw ConfigError("cannot write '" + path + "'");
}

}  // namespace trispace
