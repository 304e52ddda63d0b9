// CASPR XML models -> Model. The mapping, the defaults and what is not supported are documented
// in docs/caspr.md; every choice made here is listed there.
#include "trispace/io/caspr.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "caspr_xml.hpp"
#include "trispace/model/spatial.hpp"

namespace trispace {

namespace {

using io::XmlDocument;
using io::XmlElement;

// A sanitised, unique identifier for a CASPR name; `fallback` when the name has no letters or
// digits. Link names must not be "base" (reserved for the fixed base).
std::string uniqueName(const std::string& casprName, const std::string& fallback, std::set<std::string>& used) {
  std::string name = io::sanitiseName(casprName);
  if (name.empty()) name = fallback;
  if (std::isdigit(static_cast<unsigned char>(name[0]))) name = fallback + "_" + name;
  if (name == "base") name = "base_link";
  std::string candidate = name;
  for (int k = 2; used.count(candidate); ++k) candidate = name + "_" + std::to_string(k);
  used.insert(candidate);
  return candidate;
}

// A number as a person writes it (0.8, not 0.800000).
std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string joinNames(const std::vector<std::string>& names) {
  if (names.empty()) return "(none)";
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// ---- bodies ---------------------------------------------------------------------------------

Mat3 readInertia(const XmlElement& node, double mass, const Vec3& com) {
  node.allowChildren({"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"});
  const std::string ref = node.attribute("ref");
  if (ref != "com" && ref != "joint")
    node.failAttribute("ref", "expected 'com' or 'joint', got '" + ref + "'");
  auto entry = [&](const char* name) {
    const std::optional<XmlElement> e = node.optionalChild(name);
    return e ? e->number() : 0.0;
  };
  const double xx = node.child("Ixx").number(), yy = node.child("Iyy").number(), zz = node.child("Izz").number();
  const double xy = entry("Ixy"), xz = entry("Ixz"), yz = entry("Iyz");
  Mat3 inertia;
  inertia << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  // Parallel-axis theorem: about the joint (link origin) -> about the centre of mass.
  if (ref == "joint") inertia -= mass * (com.squaredNorm() * Mat3::Identity() - com * com.transpose());
  if (!inertiaIsPositiveSemiDefinite(inertia)) {
    Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia, Eigen::EigenvaluesOnly);
    std::ostringstream s;
    s << "inertia" << (ref == "joint" ? " (moved from the joint to the centre of mass)" : "")
      << " must be positive semi-definite: no principal moment < 0 (eigenvalues "
      << eig.eigenvalues().transpose().format(Eigen::IOFormat(6, Eigen::DontAlignCols, ", ", ", "))
      << ")";
    node.fail(s.str());
  }
  return inertia;
}

// CASPR's quaternion joints have 4 (or 3 + 4) coordinates for 3 (or 6) degrees of freedom;
// trispace's coordinates are the degrees of freedom, so they become the Euler-angle joints of
// the same motion (docs/caspr.md): the initial quaternion (w, x, y, z) turned into XYZ Euler
// angles, and no limits on the angles (a quaternion's component bounds have no Euler meaning).
struct QuaternionJoint {
  const char* casprName;
  JointType type;
  int translations;  // coordinates before the quaternion
};
const QuaternionJoint* quaternionJoint(const std::string& name) {
  static const QuaternionJoint table[] = {{"S_QUATERNION", JointType::S_EULER_XYZ, 0},
                                          {"SPATIAL_QUATERNION", JointType::SPATIAL_EULER_XYZ, 3}};
  for (const auto& entry : table)
    if (name == entry.casprName) return &entry;
  return nullptr;
}

Joint readJoint(const XmlElement& node, double effortBound) {
  node.allowChildren({});
  Joint j;
  const std::string type = node.attribute("type");
  const QuaternionJoint* quaternion = quaternionJoint(type);
  if (quaternion) j.type = quaternion->type;
  else if (!parseJointType(type, j.type))
    node.failAttribute("type", "unknown joint type '" + type + "' (trispace reads: " + jointTypeNames() +
                                   ", S_QUATERNION, SPATIAL_QUATERNION)");
  const int nd = jointDofs(j.type);
  if (quaternion) {
    const int t = quaternion->translations;
    const VecX q = node.vectorAttribute("q_initial", t + 4);
    const Eigen::Quaterniond rotation(q[t], q[t + 1], q[t + 2], q[t + 3]);
    if (!(rotation.norm() > 0.0)) node.failAttribute("q_initial", "the initial quaternion is zero");
    const VecX qMin = node.vectorAttribute("q_min", t + 4, true), qMax = node.vectorAttribute("q_max", t + 4, true);
    const double inf = std::numeric_limits<double>::infinity();
    j.qInitial.resize(nd);
    j.qInitial << q.head(t), rotationToEulerXYZ(rotation.normalized().toRotationMatrix());
    j.qMin = VecX::Constant(nd, -inf);
    j.qMax = VecX::Constant(nd, inf);
    j.qMin.head(t) = qMin.head(t);
    j.qMax.head(t) = qMax.head(t);
  } else {
    j.qInitial = node.vectorAttribute("q_initial", nd);
    j.qMin = node.vectorAttribute("q_min", nd, true);
    j.qMax = node.vectorAttribute("q_max", nd, true);
  }
  for (int i = 0; i < nd; ++i) {
    if (j.qMin[i] > j.qMax[i]) {
      node.failAttribute("q_min", "q_min entry " + std::to_string(i + 1) + " (" + str(j.qMin[i]) + ") is above q_max (" +
                                      str(j.qMax[i]) + ")");
    }
  }
  // CASPR loads such a model; we refuse it here as the YAML reader does, so that convert never
  // writes a file inspect refuses (docs/model-format.md, *Joints*).
  if (const std::string outside = qInitialOutsideLimits(j); !outside.empty())
    node.failAttribute("q_initial", outside + " (CASPR loads it; trispace refuses a model that starts outside its own "
                                              "limits: correct q_initial or the limits in the file)");
  if (jointHasAxis(j.type)) {
    j.axis = node.vectorAttribute("axis", 3);
    if (!(j.axis.norm() > 0.0)) node.failAttribute("axis", "the axis must not be zero");
    j.axis.normalize();
  }
  j.actuated = node.boolAttribute("actuated", false);
  if (j.actuated) {
    j.effortMin = VecX::Constant(nd, -effortBound);
    j.effortMax = VecX::Constant(nd, effortBound);
  }
  return j;
}

Model readBodies(const std::string& path, const CasprOptions& options) {
  const XmlDocument doc(path);
  const XmlElement root = doc.root("bodies_system");
  root.allowChildren({"links"});
  const XmlElement links = root.child("links");
  links.allowChildren({"link_rigid"});
  const std::vector<XmlElement> nodes = links.children();
  if (nodes.empty()) links.fail("a model needs at least one <link_rigid>");
  const int count = static_cast<int>(nodes.size());

  Model model;
  std::set<std::string> names;
  for (int k = 0; k < count; ++k) {
    const XmlElement& node = nodes[k];
    node.allowChildren({"joint", "physical", "parent"});
    const int num = node.integerAttribute("num");
    if (num != k + 1)
      node.failAttribute("num", "this is link_rigid number " + std::to_string(k + 1) + " in the file but says num=\"" +
                                    std::to_string(num) + "\" (links are numbered 1, 2, ... in file order)");
    Link link;
    link.name = uniqueName(node.optionalAttribute("name").value_or(""), "link" + std::to_string(num), names);
    link.joint = readJoint(node.child("joint"), options.defaultEffortBound);

    const XmlElement physical = node.child("physical");
    physical.allowChildren({"mass", "com_location", "end_location", "inertia"});
    const XmlElement massNode = physical.child("mass");
    link.mass = massNode.number();
    if (!(link.mass > 0.0)) massNode.fail("expected a positive mass, got " + str(link.mass));
    link.com = physical.child("com_location").vec3();
    link.end = physical.child("end_location").vec3();
    link.inertia = readInertia(physical.child("inertia"), link.mass, link.com);

    const XmlElement parent = node.child("parent");
    parent.allowChildren({"num", "location"});
    const XmlElement parentNum = parent.child("num");
    link.parent = parentNum.integer();
    if (link.parent < 0 || link.parent > count)
      parentNum.fail("parent link " + std::to_string(link.parent) + " is out of range (0 = base, links are 1.." +
                     std::to_string(count) + ")");
    if (link.parent >= num)
      parentNum.fail("parent link " + std::to_string(link.parent) + " is not defined before link " +
                     std::to_string(num) + " (a parent must be the base, 0, or an earlier link)");
    link.joint.location = parent.child("location").vec3();
    model.links.push_back(link);
  }
  return model;
}

// ---- sets (cable sets, operational sets) ------------------------------------------------------

struct SetChoice {
  static constexpr size_t none = static_cast<size_t>(-1);
  std::vector<XmlElement> sets;
  std::vector<std::string> ids;
  size_t chosen = none;  // none: neither the caller nor the file names a set
};

// The <setTag id="..."> children of root (ids unique), and the one named by `requested`, else by
// the root's `defaultAttribute`; a name that is not there is an error listing the ids.
SetChoice chooseSet(const XmlElement& root, const char* setTag, const char* defaultAttribute,
                    const std::string& requested, const std::string& what) {
  root.allowChildren({setTag});
  SetChoice choice;
  choice.sets = root.children();
  for (const XmlElement& set : choice.sets) {
    const std::string id = set.attribute("id");
    if (std::find(choice.ids.begin(), choice.ids.end(), id) != choice.ids.end())
      set.failAttribute("id", "duplicate " + what + " id '" + id + "'");
    choice.ids.push_back(id);
  }
  const std::string name = requested.empty() ? root.optionalAttribute(defaultAttribute).value_or("") : requested;
  if (name.empty()) return choice;
  const auto it = std::find(choice.ids.begin(), choice.ids.end(), name);
  if (it == choice.ids.end()) {
    const std::string msg = "no " + what + " '" + name + "' in the file; it has: " + joinNames(choice.ids);
    if (requested.empty()) root.failAttribute(defaultAttribute, msg);
    root.fail(msg);
  }
  choice.chosen = static_cast<size_t>(it - choice.ids.begin());
  return choice;
}

// ---- cables ---------------------------------------------------------------------------------

// A cable set made only of <cable_ideal> with point <attachment>s and base pulleys: what
// trispace can read.
bool isReadableCableSet(const XmlElement& set) {
  for (const XmlElement& cable : set.children()) {
    if (cable.name() != "cable_ideal") return false;
    if (const auto attachments = cable.optionalChild("attachments"))
      for (const XmlElement& a : attachments->children())
        if (a.name() != "attachment" && a.name() != "base_rotating_pulley")
          return false;
  }
  return true;
}

std::string alternativesHint(const std::vector<XmlElement>& sets, const std::string& chosen) {
  std::vector<std::string> ok;
  for (const XmlElement& set : sets) {
    const std::string id = set.optionalAttribute("id").value_or("");
    if (id != chosen && isReadableCableSet(set)) ok.push_back(id);
  }
  if (ok.empty())
    return " No cable set in this file is made of ideal cables with point attachments and fixed base pulleys only.";
  return " Cable sets in this file that trispace can read: " + joinNames(ok) +
         " (choose one with --cable-set or CasprOptions::cableSet).";
}

Attachment readAttachment(const XmlElement& node, const Model& model, bool comReference) {
  node.allowChildren({"link", "location"});
  Attachment a;
  const XmlElement linkNode = node.child("link");
  a.link = linkNode.integer();
  if (a.link < 0 || a.link > model.numLinks())
    linkNode.fail("link " + std::to_string(a.link) + " is out of range (0 = base, links are 1.." +
                  std::to_string(model.numLinks()) + ")");
  a.location = node.child("location").vec3();
  // Referenced to the centre of mass: shift into the link (joint) frame. The base has no centre
  // of mass; its locations are in the base frame either way.
  if (comReference && a.link > 0) a.location += model.links[a.link - 1].com;
  return a;
}

// Read past with a warning: CASPR does not use it to build the model either, so no term of ours
// (l, L, the force bounds, the dynamics) depends on it.
const char* const kIgnoredWhy = "CASPR builds its model without it, and no term of trispace's model depends on it";

Cable readCable(const XmlElement& node, const Model& model, const std::string& name, const std::string& hint,
                const std::function<void(const std::string&)>& warn) {
  node.allowChildren({"properties", "attachments"});
  Cable cable;
  cable.name = name;
  const std::string ref = node.attribute("attachment_reference");
  if (ref != "joint" && ref != "com")
    node.failAttribute("attachment_reference", "expected 'joint' or 'com', got '" + ref + "'");

  const XmlElement properties = node.child("properties");
  properties.allowChildren({"force_min", "force_max"}, {"force_error"}, kIgnoredWhy, warn);
  const XmlElement fMinNode = properties.child("force_min");
  cable.fMin = fMinNode.number();
  cable.fMax = properties.child("force_max").number();
  if (cable.fMin < 0.0) fMinNode.fail("force_min must be >= 0 (a cable can only pull)");
  if (cable.fMin > cable.fMax)
    fMinNode.fail("force_min (" + str(cable.fMin) + ") is above force_max (" + str(cable.fMax) + ")");

  const XmlElement attachments = node.child("attachments");
  for (const XmlElement& a : attachments.children()) {
    // The screw variant's outlet is not a fixed point: it travels along the winch's axis
    // (winch_vector) by winch_groove_width per turn of the drum (winch_radius) as the cable winds,
    // from a starting position that CASPR takes from the hardware, not from the XML. Reading it as
    // a fixed outlet gives lengths off by centimetres; refuse it until the moving outlet is modelled.
    if (a.name() == "screw_base_rotating_pulley")
      a.fail("<screw_base_rotating_pulley> is not supported: its cable outlet moves along winch_vector by "
             "winch_groove_width per drum turn as the cable winds, from a starting position the XML does not give "
             "(CASPR takes it from the hardware); trispace models fixed outlets only (<attachment>, "
             "<base_rotating_pulley>), and reading it as one would put every length off by centimetres." + hint);
    if (a.name() == "base_rotating_pulley") {
      if (!cable.attachments.empty())
        a.fail("a <" + a.name() + "> must be the cable's first attachment: the cable leaves the base over it");
      a.allowChildren({"fixed_location", "pulley_radius", "cable_entry_vector"});
      cable.hasPulley = true;
      const XmlElement radius = a.child("pulley_radius");
      cable.pulley.radius = radius.number();
      if (!(cable.pulley.radius > 0.0)) radius.fail("the pulley radius must be positive, got " + str(cable.pulley.radius));
      // The direction the cable runs in as it arrives at the pulley from its winch (confirmed
      // against CASPR's lengths, docs/caspr.md).
      const XmlElement entry = a.child("cable_entry_vector");
      cable.pulley.entry = entry.vec3();
      if (!(cable.pulley.entry.norm() > 0.0)) entry.fail("the cable entry vector must not be zero");
      cable.pulley.entry.normalize();
      // The pulley is on the base: its location is in the base frame whatever the reference.
      cable.attachments.push_back(Attachment{0, a.child("fixed_location").vec3()});
      continue;
    }
    if (a.name() != "attachment")
      a.fail("<" + a.name() + "> is not supported: trispace models ideal cables between fixed points (<attachment>), " +
             "the first of them possibly a <base_rotating_pulley>." + hint);
    cable.attachments.push_back(readAttachment(a, model, ref == "com"));
  }
  if (cable.attachments.size() < 2)
    attachments.fail("a cable needs at least two <attachment>s, got " + std::to_string(cable.attachments.size()));
  return cable;
}

void readCables(const std::string& path, Model& model, const CasprOptions& options) {
  const XmlDocument doc(path);
  const XmlElement root = doc.root("cables");
  const SetChoice choice = chooseSet(root, "cable_set", "default_cable_set", options.cableSet, "cable set");
  if (choice.sets.empty()) root.fail("no <cable_set> in the file");
  size_t index = choice.chosen;
  if (index == SetChoice::none) {
    if (choice.sets.size() != 1)
      root.failAttribute("default_cable_set", "no default cable set; choose one of: " + joinNames(choice.ids) +
                                                  " (--cable-set or CasprOptions::cableSet)");
    index = 0;
  }
  const XmlElement& set = choice.sets[index];
  const std::string hint = alternativesHint(choice.sets, choice.ids[index]);

  std::set<std::string> names;
  int k = 0;
  for (const XmlElement& node : set.children()) {
    ++k;
    if (node.name() != "cable_ideal")
      node.fail("<" + node.name() + "> is not supported: trispace models ideal (inextensible, massless) cables only (<cable_ideal>)." + hint);
    const std::string name = uniqueName(node.optionalAttribute("name").value_or(""), "cable" + std::to_string(k), names);
    model.cables.push_back(readCable(node, model, name, hint, options.warn));
  }
}

// ---- operational spaces ---------------------------------------------------------------------

// active_axes -> which position axes are used and which Euler angles; letters must appear in the
// order x, y, z, a, b, g (so the rows of x are in the order the file means).
void readAxes(const XmlElement& node, std::array<bool, 3>& position, int& angles, bool allowPosition,
              bool allowAngles) {
  const std::string axes = node.attribute("active_axes");
  const std::string order = std::string(allowPosition ? "xyz" : "") + (allowAngles ? "abg" : "");
  size_t at = 0;
  position = {false, false, false};
  angles = 0;
  for (char c : axes) {
    const size_t found = order.find(c, at);
    if (found == std::string::npos)
      node.failAttribute("active_axes", "expected letters among '" + order + "' in that order, each at most once, got '" +
                                            axes + "'");
    at = found + 1;
    if (c >= 'x' && c <= 'z') position[c - 'x'] = true;
    else ++angles;
  }
  if (axes.empty()) node.failAttribute("active_axes", "no axes given");
  if (allowAngles && angles != 0 && angles != 3)
    node.failAttribute("active_axes", "trispace's orientation coordinates are always all three XYZ Euler angles "
                                      "(a, b, g); got '" + axes + "'");
}

OperationalSpace readOpSpace(const XmlElement& node, const Model& model, const std::string& name) {
  node.allowChildren({"link", "offset", "axes"});
  OperationalSpace op;
  op.name = name;
  const std::string kind = node.name();
  const XmlElement linkNode = node.child("link");
  op.link = linkNode.integer();
  if (op.link < 1 || op.link > model.numLinks())
    linkNode.fail("link " + std::to_string(op.link) + " is out of range (an operational space is on a link, 1.." +
                  std::to_string(model.numLinks()) + ")");
  if (const auto offset = node.optionalChild("offset")) op.offset = offset->vec3();
  const std::optional<XmlElement> axesNode = node.optionalChild("axes");
  int angles = 0;
  if (kind == "position") {
    op.kind = OpSpaceKind::Position;
    if (axesNode) readAxes(*axesNode, op.axes, angles, true, false);
  } else if (kind == "orientation_euler_xyz") {
    op.kind = OpSpaceKind::Orientation;
    if (axesNode) readAxes(*axesNode, op.axes, angles, false, true);
  } else {
    op.kind = OpSpaceKind::Pose;
    if (axesNode) {
      readAxes(*axesNode, op.axes, angles, true, true);
      // Only angles, or only position axes: exactly an orientation or a position space.
      if (!op.axes[0] && !op.axes[1] && !op.axes[2]) op.kind = OpSpaceKind::Orientation;
      if (angles == 0) op.kind = OpSpaceKind::Position;
    }
  }
  if (op.kind == OpSpaceKind::Orientation) op.axes = {true, true, true};
  return op;
}

void readOpSpaces(const std::string& path, Model& model, const CasprOptions& options) {
  const XmlDocument doc(path);
  const XmlElement root = doc.root("operational_spaces");
  const SetChoice choice =
      chooseSet(root, "operational_set", "default_operational_set", options.opSet, "operational set");
  if (choice.chosen == SetChoice::none) return;  // no default: a model without operational spaces
  const XmlElement& set = choice.sets[choice.chosen];
  std::set<std::string> names;
  int k = 0;
  for (const XmlElement& node : set.children()) {
    ++k;
    const std::string kind = node.name();
    if (kind != "position" && kind != "orientation_euler_xyz" && kind != "pose_euler_xyz")
      node.fail("operational space <" + kind + "> is not supported (trispace reads <position>, "
                "<orientation_euler_xyz> and <pose_euler_xyz>)");
    const std::string name = uniqueName(node.optionalAttribute("name").value_or(""), "op" + std::to_string(k), names);
    model.opSpaces.push_back(readOpSpace(node, model, name));
  }
  if (model.opSpaces.empty()) set.fail("operational set '" + choice.ids[choice.chosen] + "' is empty");
}

std::string modelNameFromBodies(const std::string& bodiesXml) {
  std::string stem = std::filesystem::path(bodiesXml).filename().string();
  for (const char* suffix : {"_bodies.xml", ".xml"}) {
    const std::string s = suffix;
    if (stem.size() > s.size() && stem.compare(stem.size() - s.size(), s.size(), s) == 0) {
      stem.resize(stem.size() - s.size());
      break;
    }
  }
  return stem;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

Model loadCasprModel(const std::string& bodiesXml, const std::string& cablesXml, const std::string& opspaceXml,
                     const CasprOptions& options) {
  if (!(options.defaultEffortBound > 0.0) || !std::isfinite(options.defaultEffortBound))
    throw ModelError(SourceLocation{bodiesXml, 0, 0, ""},
                     "the default effort bound for actuated joints must be a positive finite number");
  CasprOptions withWarn = options;
  if (!withWarn.warn) withWarn.warn = [](const std::string& message) { std::cerr << "trispace: warning: " << message << "\n"; };
  Model model = readBodies(bodiesXml, withWarn);
  model.name = options.name.empty() ? modelNameFromBodies(bodiesXml) : options.name;
  readCables(cablesXml, model, withWarn);
  if (!opspaceXml.empty()) readOpSpaces(opspaceXml, model, options);
  else if (!options.opSet.empty())
    throw ModelError(SourceLocation{bodiesXml, 0, 0, ""},
                     "operational set '" + options.opSet + "' was asked for but no operational spaces file was given");
  try {
    model.finalize();
  } catch (const ModelError& e) {
    // Every field was checked above with its line; this is the last net, and what it catches may
    // lie in either file (a zero-length cable segment, say): name both.
    throw ModelError(SourceLocation{bodiesXml + " with " + cablesXml, 0, 0, ""}, e.what());
  }
  return model;
}

CasprModelFiles findCasprModelFiles(const std::string& directory) {
  namespace fs = std::filesystem;
  fs::path dir = directory;
  std::string prefix;
  std::error_code ec;
  if (fs::is_regular_file(dir, ec) && endsWith(dir.filename().string(), "_bodies.xml")) {
    prefix = modelNameFromBodies(dir.string());
    dir = dir.parent_path();
    if (dir.empty()) dir = ".";
  } else if (!fs::exists(dir, ec)) {
    throw ModelError(SourceLocation{directory, 0, 0, ""}, "no such CASPR model directory");
  } else if (!fs::is_directory(dir, ec)) {
    throw ModelError(SourceLocation{directory, 0, 0, ""},
                     "expected a CASPR model directory (or its *_bodies.xml file), got a file");
  }
  std::vector<std::string> bodies, cables, opspaces;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::error_code entryError;  // a dangling link or an unreadable entry is skipped, not thrown
    if (!entry.is_regular_file(entryError)) continue;
    const std::string name = entry.path().filename().string();
    if (endsWith(name, "_bodies.xml")) bodies.push_back(name);
    else if (endsWith(name, "_cables.xml")) cables.push_back(name);
    else if (endsWith(name, "_operational_spaces.xml")) opspaces.push_back(name);
  }
  if (ec) throw ModelError(SourceLocation{directory, 0, 0, ""}, "cannot list the directory: " + ec.message());
  std::sort(bodies.begin(), bodies.end());
  std::sort(cables.begin(), cables.end());
  std::sort(opspaces.begin(), opspaces.end());
  const std::string where = dir.string();
  const std::string explicitFiles = "; name the files with trispace convert caspr --bodies ... --cables ...";
  if (prefix.empty()) {
    if (bodies.empty()) throw ModelError(SourceLocation{where, 0, 0, ""}, "no *_bodies.xml file in the directory");
    if (bodies.size() > 1)
      throw ModelError(SourceLocation{where, 0, 0, ""}, "several *_bodies.xml files (" + joinNames(bodies) + ")" + explicitFiles);
    prefix = modelNameFromBodies(bodies[0]);
  }
  // The file with the bodies file's prefix, else the only one of its kind.
  auto pick = [&](const std::vector<std::string>& found, const std::string& suffix, bool required) -> std::string {
    const std::string own = prefix + suffix;
    if (std::find(found.begin(), found.end(), own) != found.end()) return (dir / own).string();
    if (found.size() == 1) return (dir / found[0]).string();
    if (found.empty()) {
      if (!required) return "";
      throw ModelError(SourceLocation{where, 0, 0, ""}, "no *" + suffix + " file in the directory");
    }
    throw ModelError(SourceLocation{where, 0, 0, ""},
                     "several *" + suffix + " files (" + joinNames(found) + ") and none is " + own + explicitFiles);
  };
  CasprModelFiles files;
  files.bodies = (dir / (prefix + "_bodies.xml")).string();
  files.cables = pick(cables, "_cables.xml", true);
  files.opspace = pick(opspaces, "_operational_spaces.xml", false);
  return files;
}

Model loadCasprModel(const std::string& directory, const CasprOptions& options) {
  const CasprModelFiles files = findCasprModelFiles(directory);
  return loadCasprModel(files.bodies, files.cables, files.opspace, options);
}

}  // namespace trispace
