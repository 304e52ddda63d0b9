// CASPR trajectories files -> the operational quintic-spline waypoints, as plain data.
#include <algorithm>
#include <sstream>

#include "caspr_xml.hpp"
#include "trispace/io/caspr.hpp"

namespace trispace {

namespace {

using io::XmlDocument;
using io::XmlElement;

// Every trajectory kind the CASPR DTD names; only the quintic spline is read.
bool isCasprTrajectoryKind(const std::string& kind) {
  for (const char* k : {"linear_spline_trajectory", "cubic_spline_trajectory", "quintic_spline_trajectory",
                        "cubic_spline_average_velocity_trajectory", "parabolic_blend_trajectory", "file_trajectory"})
    if (kind == k) return true;
  return false;
}

Eigen::VectorXd readWaypointVector(const XmlElement& node, int dim, const char* what) {
  const Eigen::VectorXd v = node.vector(-1);
  if (dim >= 0 && v.size() != dim)
    node.fail("expected " + std::to_string(dim) + " numbers (" + what + "), got " + std::to_string(v.size()));
  return v;
}

CasprTrajectory readQuintic(const XmlElement& node, int expectedDim) {
  node.allowChildren({"points"});
  CasprTrajectory traj;
  traj.id = node.attribute("id");
  traj.timeStep = node.numberAttribute("time_step");
  if (!(traj.timeStep > 0.0)) node.failAttribute("time_step", "time_step must be positive");
  const std::string definition = node.attribute("time_definition");
  if (definition != "absolute" && definition != "relative")
    node.failAttribute("time_definition", "expected 'absolute' or 'relative', got '" + definition + "'");
  const bool relative = definition == "relative";

  const XmlElement pointsNode = node.child("points");
  pointsNode.allowChildren({"point"});
  const std::vector<XmlElement> points = pointsNode.children();
  if (points.size() < 2) pointsNode.fail("a trajectory needs at least two <point>s, got " + std::to_string(points.size()));

  int dim = expectedDim;
  const char* dimWhat = "the operational dimension";
  const Eigen::Index rows = static_cast<Eigen::Index>(points.size());
  for (Eigen::Index i = 0; i < rows; ++i) {
    const XmlElement& point = points[static_cast<size_t>(i)];
    point.allowChildren({"y", "y_dot", "y_ddot"});
    const Eigen::VectorXd y = readWaypointVector(point.child("y"), dim, dimWhat);
    if (i == 0) {
      if (dim < 0) {
        dim = static_cast<int>(y.size());
        dimWhat = "as many as <y> of the first point";
      }
      traj.y.resize(rows, dim);
      traj.ydot.setZero(rows, dim);
      traj.yddot.setZero(rows, dim);
    }
    traj.y.row(i) = y.transpose();
    // Omitted derivatives: the waypoint is passed at rest (zero velocity or acceleration).
    if (const auto yd = point.optionalChild("y_dot")) traj.ydot.row(i) = readWaypointVector(*yd, dim, dimWhat).transpose();
    if (const auto ydd = point.optionalChild("y_ddot"))
      traj.yddot.row(i) = readWaypointVector(*ydd, dim, dimWhat).transpose();

    if (i == 0) {
      if (point.hasAttribute("time") && point.numberAttribute("time") != 0.0)
        point.failAttribute("time", "the first point is the start of the trajectory: its time must be 0 or absent");
      traj.times.push_back(0.0);
      continue;
    }
    if (!point.hasAttribute("time"))
      point.fail(std::string("missing attribute 'time' (") +
                 (relative ? "the duration of the segment ending at this point" : "the time of this point from the start") +
                 ")");
    const double t = point.numberAttribute("time");
    const double previous = traj.times.back();
    if (relative) {
      if (!(t > 0.0)) point.failAttribute("time", "with time_definition=\"relative\" a time is a segment duration and must be positive");
      traj.times.push_back(previous + t);
    } else {
      if (!(t > previous)) {
        std::ostringstream s;
        s << "with time_definition=\"absolute\" times must increase (previous point: " << previous << ", this one: " << t << ")";
        point.failAttribute("time", s.str());
      }
      traj.times.push_back(t);
    }
  }
  return traj;
}

struct Entry {
  XmlElement node;
  std::string id;
};

// The operational trajectories of a file (every kind), with unique ids.
std::vector<Entry> operationalEntries(const XmlElement& root) {
  root.allowChildren({"joint_trajectories", "operational_trajectories"});
  std::vector<Entry> entries;
  const std::optional<XmlElement> ops = root.optionalChild("operational_trajectories");
  if (!ops) return entries;
  for (const XmlElement& node : ops->children()) {
    if (!isCasprTrajectoryKind(node.name()))
      node.fail("unknown trajectory kind <" + node.name() + "> (CASPR's are linear_spline, cubic_spline, quintic_spline, "
                "cubic_spline_average_velocity, parabolic_blend and file trajectories)");
    const std::string id = node.attribute("id");
    for (const Entry& e : entries)
      if (e.id == id)
        node.failAttribute("id", "duplicate trajectory id '" + id + "' (first on line " + std::to_string(e.node.line()) + ")");
    entries.push_back({node, id});
  }
  return entries;
}

}  // namespace

std::vector<CasprTrajectory> loadCasprOperationalTrajectories(const std::string& trajectoriesXml, int expectedDim) {
  const XmlDocument doc(trajectoriesXml);
  std::vector<CasprTrajectory> out;
  for (const Entry& e : operationalEntries(doc.root("trajectories")))
    if (e.node.name() == "quintic_spline_trajectory") out.push_back(readQuintic(e.node, expectedDim));
  return out;
}

CasprTrajectory loadCasprOperationalTrajectory(const std::string& trajectoriesXml, const std::string& id,
                                               int expectedDim) {
  const XmlDocument doc(trajectoriesXml);
  const XmlElement root = doc.root("trajectories");
  const std::vector<Entry> entries = operationalEntries(root);
  std::string quintic;
  for (const Entry& e : entries)
    if (e.node.name() == "quintic_spline_trajectory") quintic += (quintic.empty() ? "" : ", ") + e.id;
  if (quintic.empty()) quintic = "(none)";
  for (const Entry& e : entries) {
    if (e.id != id) continue;
    if (e.node.name() != "quintic_spline_trajectory")
      e.node.fail("trajectory '" + id + "' is a <" + e.node.name() +
                  ">; trispace reads operational <quintic_spline_trajectory> entries only: " + quintic);
    return readQuintic(e.node, expectedDim);
  }
  root.fail("no operational trajectory '" + id + "'; the operational quintic-spline trajectories are: " + quintic);
}

}  // namespace trispace
