// URDF + sidecar -> Model (docs/urdf.md). liburdfdom reads the URDF; tinyxml2 reads it again for
// the line of each link and joint, which urdfdom does not keep, so that errors are located.
//
// Our link frames carry no fixed rotation: a URDF link's frame is kept as (the model link it
// moves with, its origin and rotation in that link's frame). A joint's axis is turned into the
// model link's frame (R_AXIS / P_AXIS unless it is a coordinate axis), a fixed joint merges its
// child into the parent's model link, and a chain of one-dof joints through massless links (as
// export-urdf writes a multi-dof joint) becomes the joint type whose motions it makes.
#include "trispace/io/urdf.hpp"

#include <filesystem>

namespace trispace {

std::string urdfSidecarPath(const std::string& urdfPath) {
  return std::filesystem::path(urdfPath).replace_extension(".cables.yaml").string();
}

}  // namespace trispace

#ifdef TRISPACE_HAVE_URDFDOM

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>

#include "caspr_xml.hpp"
#include "model_yaml.hpp"
#include "yaml_node.hpp"

namespace trispace {

namespace {

using io::LinkFrame;
using io::YamlNode;

constexpr double kNoLimit = 1e300;  // as urdf_write.cpp writes an unlimited coordinate

struct Primitive {
  bool revolute = true;
  Vec3 axis = Vec3::UnitX();  // in the moving frame of the model link
  std::string joint;          // the URDF joint
  int jointDof = 0;           // which of that joint's dofs (floating, planar: several)
  double lower = -INFINITY, upper = INFINITY, effort = 0.0;
};

// A model link being built: where it hangs, the motions of its joint, the URDF links it holds.
struct Building {
  int parent = 0;
  Vec3 location = Vec3::Zero();
  std::vector<Primitive> motions;
  std::string name;        // the URDF link whose frame it is (the last of a chain)
  bool open = false;       // the last URDF link of the chain is massless and may go on
  double mass = 0.0;
  Vec3 moment = Vec3::Zero();                // sum of m c
  std::vector<std::pair<double, std::pair<Vec3, Mat3>>> bodies;  // mass, (com, inertia) in the link frame
};

Mat3 rotation(const urdf::Rotation& r) { return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix(); }
Vec3 vector(const urdf::Vector3& v) { return Vec3(v.x, v.y, v.z); }

// Index of the coordinate axis v is, to round-off (an axis turned by rpy of pi/2 has 6e-17 in
// its other entries), else -1.
int coordinateAxis(const Vec3& v) {
  for (int a = 0; a < 3; ++a)
    if ((v - Vec3::Unit(a)).norm() <= 1e-12) return a;
  return -1;
}

// A missing input said plainly (the readers' "cannot open file" does not say why), and which
// input it is: for a sidecar found by its default name, the user learns the name looked for.
void requireFile(const std::string& path, const std::string& role) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status))
    throw ModelError(SourceLocation{path, 0, 0, ""},
                     (ec && ec != std::errc::no_such_file_or_directory ? ec.message() : "no such file or directory") +
                         " (" + role + ")");
  if (std::filesystem::is_directory(status)) throw ModelError(SourceLocation{path, 0, 0, ""}, "is a directory, expected " + role);
  // A device or a pipe may never end.
  if (!std::filesystem::is_regular_file(status))
    throw ModelError(SourceLocation{path, 0, 0, ""}, "is not a regular file, expected " + role);
}

YamlNode loadSidecar(const std::string& urdfPath, const std::string& sidecarPath) {
  requireFile(urdfPath, "the URDF");  // first: a missing URDF is the error to report
  requireFile(sidecarPath, "the URDF's cable sidecar, docs/urdf.md");
  return YamlNode::loadFile(sidecarPath, io::ErrorKind::Model);
}

// liburdfdom reports through console_bridge, by default to standard error and apart from its
// verdict (it may even log an error and go on, dropping an <inertial> whose mass is not a
// number). Its messages are collected instead while it parses, so that a refusal is one located
// error of ours and a warning goes where UrdfOptions says. console_bridge's handler and level
// are global: one parse at a time, at the level that passes warnings and errors (a program that
// silenced console_bridge would otherwise have its refusals go unseen).
class UrdfdomMessages : public console_bridge::OutputHandler {
 public:
  UrdfdomMessages()
      : lock_(mutex()), previous_(console_bridge::getOutputHandler()), previousLevel_(console_bridge::getLogLevel()) {
    console_bridge::useOutputHandler(this);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
  }
  ~UrdfdomMessages() override {
    console_bridge::setLogLevel(previousLevel_);
    console_bridge::useOutputHandler(previous_);
  }
  UrdfdomMessages(const UrdfdomMessages&) = delete;
  UrdfdomMessages& operator=(const UrdfdomMessages&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    std::string line = text;
    std::replace(line.begin(), line.end(), '\n', ' ');
    (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR ? errors : warnings).push_back(line);
  }

  std::vector<std::string> errors, warnings;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  console_bridge::OutputHandler* previous_;
  console_bridge::LogLevel previousLevel_;
};

// The name in "... joint [elbow] ..." or "link 'upper' ..." (kind "joint" or "link", any case),
// as liburdfdom names an element.
std::optional<std::string> namedIn(const std::string& message, const std::string& kind) {
  std::string lower = message;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const auto& [open, close] : {std::pair{'[', ']'}, std::pair{'\'', '\''}}) {
    const size_t at = lower.find(kind + " " + open);
    if (at == std::string::npos) continue;
    const size_t begin = at + kind.size() + 2, end = message.find(close, begin);
    if (end != std::string::npos) return message.substr(begin, end - begin);
  }
  return std::nullopt;
}

class UrdfReader {
 public:
  UrdfReader(const std::string& urdfPath, const std::string& sidecarPath, const UrdfOptions& options)
      : path_(urdfPath), sidecar_(loadSidecar(urdfPath, sidecarPath)), warn_(options.warn) {
    if (!warn_) warn_ = [](const std::string& m) { std::cerr << "trispace: warning: " << m << "\n"; };
    const io::XmlDocument doc(urdfPath);  // malformed XML: a located error
    readLines(doc.root("robot", "is this a URDF file?"));
    std::vector<std::string> warnings;
    {
      UrdfdomMessages messages;
      urdf_ = urdf::parseURDFFile(urdfPath);
      if (!urdf_ || !messages.errors.empty()) failUrdfdom(messages.errors);
      warnings = messages.warnings;
    }
    // liburdfdom may say one thing twice (an undefined material: once per pass over the links).
    for (size_t k = 0; k < warnings.size(); ++k)
      if (std::find(warnings.begin(), warnings.begin() + k, warnings[k]) == warnings.begin() + k)
        warn_(subject(warnings[k]).str() + ": liburdfdom: " + warnings[k]);
  }

  Model read() {
    sidecar_.allowKeys({"name", "gravity", "joints", "links", "cables", "operational_spaces"});
    const urdf::LinkConstSharedPtr root = urdf_->getRoot();
    rootName_ = root->name;
    frames_[rootName_] = LinkFrame{};
    if (root->inertial && root->inertial->mass > 0.0)
      warn_(where(linkLines_, rootName_, "link '" + rootName_ + "'") +
            ": the root link is trispace's fixed base: its inertial is not used");
    placeJoints();
    Model model;
    model.name = sidecar_.has("name") ? sidecar_["name"].asString() : urdf_->getName();
    if (sidecar_.has("gravity")) model.gravity = sidecar_["gravity"].asVec3();
    for (size_t k = 0; k < building_.size(); ++k) model.links.push_back(makeLink(building_[k]));
    readEnds(model);
    readJointSettings(model);
    const io::FrameLookup lookup = [this](const std::string& name, std::string& whyNot) -> std::optional<LinkFrame> {
      const auto it = frames_.find(name);
      if (it != frames_.end()) return it->second;
      if (insideChain_.count(name)) whyNot = insideChainReason();
      return std::nullopt;
    };
    io::readCablesAndOperationalSpaces(sidecar_, model, lookup);
    try {
      model.finalize();
    } catch (const ModelError& e) {
      throw ModelError(SourceLocation{path_ + " with " + sidecar_.file(), 0, 0, ""}, e.what());
    }
    return model;
  }

 private:
  std::string where(const std::map<std::string, int>& lines, const std::string& name, const std::string& what) const {
    const auto it = lines.find(name);
    return SourceLocation{path_, it == lines.end() ? 0 : it->second, 0, what}.str();
  }
  static std::string insideChainReason() {
    return "a massless link inside a chain of joints, which moves with part of the joint only and so has no frame of "
           "trispace's (docs/urdf.md): use the link at the chain's end, or give this one a mass";
  }
  [[noreturn]] void fail(int line, const std::string& what, const std::string& message) const {
    throw ModelError(SourceLocation{path_, line, 0, what}, message);
  }
  [[noreturn]] void failJoint(const std::string& joint, const std::string& message) const {
    const auto it = jointLines_.find(joint);
    fail(it == jointLines_.end() ? 0 : it->second, "joint '" + joint + "'", message);
  }
  [[noreturn]] void failLink(const std::string& link, const std::string& message) const {
    const auto it = linkLines_.find(link);
    fail(it == linkLines_.end() ? 0 : it->second, "link '" + link + "'", message);
  }
  // The line of each link and joint (liburdfdom keeps none), the joints in file order, and the
  // tree checked.
  void readLines(const io::XmlElement& robot) {
    std::vector<io::XmlElement> joints;
    std::vector<std::string> links;
    for (const io::XmlElement& e : robot.children()) {
      if (e.name() != "joint" && e.name() != "link") continue;
      const std::optional<std::string> name = e.optionalAttribute("name");
      if (!name) fail(e.line(), "<" + e.name() + ">", "a " + e.name() + " needs a name");
      std::map<std::string, int>& lines = e.name() == "joint" ? jointLines_ : linkLines_;
      if (const auto [first, added] = lines.emplace(*name, e.line()); !added)
        fail(e.line(), e.name() + " '" + *name + "'", "defined twice (first on line " + std::to_string(first->second) + ")");
      if (e.name() == "joint") {
        jointOrder_.push_back(*name);
        joints.push_back(e);
      } else {
        links.push_back(*name);
      }
    }
    checkTree(joints, links);
  }

  // The tree's faults, checked here where the lines are known: liburdfdom says only that the
  // tree cannot be built, or that it has two roots (or none).
  void checkTree(const std::vector<io::XmlElement>& joints, const std::vector<std::string>& links) const {
    std::map<std::string, std::string> parentJoint;  // link -> the joint it is the child of
    std::map<std::string, std::string> parentLink;   // joint -> its parent link
    for (size_t k = 0; k < joints.size(); ++k) {
      const std::string& joint = jointOrder_[k];
      std::string ends[2];
      for (int i = 0; i < 2; ++i) {
        const char* end = i == 0 ? "parent" : "child";
        const std::optional<io::XmlElement> e = joints[k].optionalChild(end);
        const std::optional<std::string> link = e ? e->optionalAttribute("link") : std::nullopt;
        if (!link) continue;  // liburdfdom says it is missing
        if (!linkLines_.count(*link))
          fail(e->line(), "joint '" + joint + "'", std::string("its ") + end + " link '" + *link + "' is not a <link> of this file");
        ends[i] = *link;
      }
      parentLink[joint] = ends[0];
      if (ends[1].empty()) continue;
      if (ends[0] == ends[1]) failJoint(joint, "its parent and child are the same link '" + ends[0] + "'");
      if (const auto [other, added] = parentJoint.emplace(ends[1], joint); !added)
        failJoint(joint, "link '" + ends[1] + "' is already the child of joint '" + other->second + "' (line " +
                             std::to_string(jointLines_.at(other->second)) + "): a link has one parent joint");
    }
    std::optional<std::string> root;
    for (const std::string& link : links) {
      if (parentJoint.count(link)) continue;
      if (root)
        failLink(link, "neither it nor link '" + *root + "' (line " + std::to_string(linkLines_.at(*root)) +
                           ") is any joint's child: a URDF has one root link, and every other link is some joint's child");
      root = link;
    }
    // With one parent joint each, a link whose parents do not end at a root hangs from a loop.
    for (const std::string& link : links) {
      std::set<std::string> seen;
      for (std::string at = link; parentJoint.count(at); at = parentLink.at(parentJoint.at(at)))
        if (!seen.insert(at).second)
          failJoint(parentJoint.at(at), "its links form a loop (through link '" + at + "'): a URDF's links form a tree");
    }
  }

  // The joint or link a liburdfdom message names, with its line (the file alone when none).
  SourceLocation subject(const std::string& message) const {
    for (const auto& [kind, lines] : {std::pair{"joint", &jointLines_}, std::pair{"link", &linkLines_}})
      if (const std::optional<std::string> name = namedIn(message, kind); name && lines->count(*name))
        return SourceLocation{path_, lines->at(*name), 0, std::string(kind) + " '" + *name + "'"};
    return SourceLocation{path_, 0, 0, ""};
  }
  // liburdfdom's refusal in its own words, at the line of the first joint or link it names.
  [[noreturn]] void failUrdfdom(const std::vector<std::string>& errors) const {
    std::string text;
    for (const std::string& e : errors) text += (text.empty() ? "" : "; ") + e;
    const std::string message = "liburdfdom cannot read this URDF" + (text.empty() ? std::string() : ": " + text);
    for (const std::string& e : errors)
      if (const SourceLocation at = subject(e); at.line > 0) throw ModelError(at, message);
    fail(0, "", message);
  }

  // The joints in file order, each once its parent link is placed.
  void placeJoints() {
    std::vector<std::string> pending = jointOrder_;
    while (!pending.empty()) {
      std::vector<std::string> later;
      for (const std::string& name : pending) {
        const urdf::JointConstSharedPtr joint = urdf_->getJoint(name);
        if (!joint) continue;
        if (frames_.count(joint->parent_link_name)) place(*joint);
        else later.push_back(name);
      }
      if (later.size() == pending.size()) failJoint(later.front(), "its parent link is not connected to the root");
      pending = later;
    }
  }

  void addBody(Building& b, const urdf::Link& link, const LinkFrame& frame) {
    if (!link.inertial) return;
    const urdf::Inertial& in = *link.inertial;
    // liburdfdom takes any number; a negative or non-finite one would otherwise be dropped here
    // and reported as a missing mass.
    if (!std::isfinite(in.mass) || in.mass < 0.0)
      failLink(link.name, "the <inertial>'s mass must be a finite number >= 0, got " + std::to_string(in.mass));
    if (in.mass == 0.0) return;
    Mat3 inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!inertia.allFinite() || !inertiaIsPositiveSemiDefinite(inertia))
      failLink(link.name, "the <inertia> (ixx ... izz) must be finite and positive semi-definite: no negative principal moment");
    const Mat3 r = frame.rotation * rotation(in.origin.rotation);
    const Vec3 com = frame.origin + frame.rotation * vector(in.origin.position);
    b.mass += in.mass;
    b.moment += in.mass * com;
    b.bodies.push_back({in.mass, {com, r * inertia * r.transpose()}});
  }

  void place(const urdf::Joint& joint) {
    const LinkFrame parent = frames_.at(joint.parent_link_name);
    const urdf::LinkConstSharedPtr child = urdf_->getLink(joint.child_link_name);
    if (joint.mimic) failJoint(joint.name, "a mimic joint is not supported: it couples two coordinates, and trispace's are independent");
    if (child->name == "base") failLink(child->name, "'base' is reserved for trispace's fixed base: rename the link");
    if (joint.dynamics && (joint.dynamics->damping != 0.0 || joint.dynamics->friction != 0.0))
      warn_(where(jointLines_, joint.name, "joint '" + joint.name + "'") +
            ": damping and friction are ignored: trispace's model has none");
    const Vec3 location = parent.origin + parent.rotation * vector(joint.parent_to_joint_origin_transform.position);
    const Mat3 turn = parent.rotation * rotation(joint.parent_to_joint_origin_transform.rotation);
    if (joint.type == urdf::Joint::FIXED) {
      frames_[child->name] = LinkFrame{parent.link, location, turn};
      if (parent.link > 0) addBody(building_[parent.link - 1], *child, frames_[child->name]);
      return;
    }
    std::vector<Primitive> motions;
    const Vec3 axis = turn * vector(joint.axis);
    auto limits = [&](Primitive p) {
      if (joint.limits && joint.type != urdf::Joint::CONTINUOUS) {
        p.lower = joint.limits->lower <= -kNoLimit ? -INFINITY : joint.limits->lower;
        p.upper = joint.limits->upper >= kNoLimit ? INFINITY : joint.limits->upper;
        if (!(p.lower <= p.upper))
          failJoint(joint.name, "<limit> lower = " + std::to_string(joint.limits->lower) + " is above upper = " +
                                    std::to_string(joint.limits->upper));
      }
      if (joint.limits) p.effort = joint.limits->effort;
      return p;
    };
    switch (joint.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC:
        if (!(axis.norm() > 0.0)) failJoint(joint.name, "the axis must not be zero");
        motions.push_back(limits(Primitive{joint.type != urdf::Joint::PRISMATIC, axis.normalized(), joint.name, 0}));
        break;
      case urdf::Joint::FLOATING:
      case urdf::Joint::PLANAR: {
        // URDF gives these no coordinates: ours are those of SPATIAL_EULER_XYZ and PLANAR_*, in
        // the joint's frame, which must then be the model link's (no rpy on the way).
        if (!turn.isApprox(Mat3::Identity(), 1e-12))
          failJoint(joint.name, "a floating or planar joint must not be turned against its parent's frame (rpy 0 on it "
                                "and on the fixed joints above it): its coordinates are the parent's axes");
        if (joint.type == urdf::Joint::FLOATING) {
          for (int a = 0; a < 3; ++a) motions.push_back(Primitive{false, Vec3::Unit(a), joint.name, a});
          for (int a = 0; a < 3; ++a) motions.push_back(Primitive{true, Vec3::Unit(a), joint.name, 3 + a});
        } else {
          const int normal = coordinateAxis(vector(joint.axis).normalized());
          if (normal < 0) failJoint(joint.name, "a planar joint's axis (the plane's normal) must be x, y or z");
          const int u = normal == 0 ? 1 : 0, v = normal == 2 ? 1 : 2;
          motions = {Primitive{false, Vec3::Unit(u), joint.name, 0}, Primitive{false, Vec3::Unit(v), joint.name, 1},
                     Primitive{true, Vec3::Unit(normal), joint.name, 2}};
        }
        break;
      }
      default:
        failJoint(joint.name, "unknown joint type");
    }
    // A massless link on a moving joint with this one joint after it, at its origin: the same
    // model link goes on (a multi-dof joint written as a chain).
    const bool goesOn = parent.link > 0 && building_[parent.link - 1].open &&
                        building_[parent.link - 1].name == joint.parent_link_name &&
                        vector(joint.parent_to_joint_origin_transform.position).norm() == 0.0;
    // Its rpy may turn the frame: the axes are taken in our link's moving frame all the same.
    if (!goesOn) {
      Building b;
      b.parent = parent.link;
      b.location = location;
      building_.push_back(b);
    }
    const int index = goesOn ? parent.link : static_cast<int>(building_.size());
    Building& b = building_[index - 1];
    for (const Primitive& p : motions) b.motions.push_back(p);
    b.name = child->name;
    frames_[child->name] = LinkFrame{index, Vec3::Zero(), turn};
    // The massless link inside a chain moves with part of the joint only: no frame of ours.
    if (goesOn) {
      frames_.erase(joint.parent_link_name);
      insideChain_.insert(joint.parent_link_name);
    }
    addBody(b, *child, frames_[child->name]);
    b.open = b.mass == 0.0 && child->child_joints.size() == 1;
  }

  // The joint type whose motions these are, and each motion's coordinate.
  Joint jointFor(const Building& b) {
    Joint j;
    const std::vector<Primitive>& m = b.motions;
    j.location = b.location;
    if (m.size() == 1 && coordinateAxis(m[0].axis) < 0) {
      j.type = m[0].revolute ? JointType::R_AXIS : JointType::P_AXIS;
      j.axis = m[0].axis;
    } else {
      bool found = false;
      for (int t = 0; t < kJointTypeCount && !found; ++t) {
        const std::vector<DofPrimitive> prims = dofPrimitives(static_cast<JointType>(t));
        if (prims.size() != m.size()) continue;
        bool same = true;
        for (size_t s = 0; s < m.size(); ++s)
          same = same && prims[s].axis >= 0 && prims[s].revolute == m[s].revolute && coordinateAxis(m[s].axis) == prims[s].axis;
        if (same) {
          j.type = static_cast<JointType>(t);
          found = true;
        }
      }
      if (!found)
        failJoint(m.front().joint, "the joints from here to link '" + b.name + "' (through massless links) make no trispace "
                                   "joint type: give the links between them mass, or make the chain one of the types of "
                                   "docs/model-format.md");
    }
    const int nd = jointDofs(j.type);
    const std::vector<DofPrimitive> prims = dofPrimitives(j.type);
    j.qInitial = VecX::Zero(nd);
    j.qMin.resize(nd);
    j.qMax.resize(nd);
    j.effortMin = VecX::Zero(nd);
    j.effortMax = VecX::Zero(nd);
    for (size_t s = 0; s < m.size(); ++s) {
      const int c = prims[s].coordinate;
      j.qMin[c] = m[s].lower;
      j.qMax[c] = m[s].upper;
      j.effortMin[c] = -m[s].effort;
      j.effortMax[c] = m[s].effort;
      coordinates_[m[s].joint].push_back({static_cast<int>(&b - building_.data()), c});
    }
    return j;
  }

  Link makeLink(const Building& b) {
    Link link;
    link.name = b.name;
    link.parent = b.parent;
    link.joint = jointFor(b);
    if (!(b.mass > 0.0)) failLink(b.name, "a moving link needs a mass (an <inertial> with mass > 0), on it or on a link fixed to it");
    link.mass = b.mass;
    link.com = b.bodies.size() == 1 ? b.bodies[0].second.first : Vec3(b.moment / b.mass);
    link.inertia.setZero();
    for (const auto& [mass, body] : b.bodies) {
      const Vec3 d = body.first - link.com;  // parallel axes: each body's inertia about the link's com
      link.inertia += body.second + mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
    }
    return link;
  }

  void readEnds(Model& model) {
    if (!sidecar_.has("links")) return;
    const YamlNode links = sidecar_["links"];
    for (const std::string& name : links.keys()) {
      const YamlNode node = links[name];
      node.allowKeys({"end"});
      const auto it = frames_.find(name);
      if (insideChain_.count(name)) node.fail("link '" + name + "' is " + insideChainReason());
      if (it == frames_.end() || it->second.link == 0) node.fail("no moving URDF link '" + name + "'");
      Link& link = model.links[it->second.link - 1];
      link.end = it->second.origin + it->second.rotation * node["end"].asVec3();
    }
  }

  // The sidecar's joints: q_initial, actuated, effort bounds, by URDF joint name.
  void readJointSettings(Model& model) {
    std::map<std::string, YamlNode> given;
    if (sidecar_.has("joints")) {
      const YamlNode joints = sidecar_["joints"];
      for (const std::string& name : joints.keys()) {
        if (!coordinates_.count(name)) joints[name].fail("no moving URDF joint '" + name + "'");
        given.emplace(name, joints[name]);
      }
    }
    for (const auto& [name, coords] : coordinates_) {
      const auto it = given.find(name);
      const int nd = static_cast<int>(coords.size());
      VecX q = VecX::Zero(nd);
      bool actuated = false;
      std::optional<VecX> effortMin, effortMax;
      if (it != given.end()) {
        const YamlNode& node = it->second;
        node.allowKeys({"q_initial", "actuated", "effort_min", "effort_max"});
        if (node.has("q_initial")) q = node["q_initial"].asVector(nd);
        actuated = node.has("actuated") && node["actuated"].asBool();
        if (node.has("effort_min")) effortMin = node["effort_min"].asVector(nd);
        if (node.has("effort_max")) effortMax = node["effort_max"].asVector(nd);
        if (!actuated && (effortMin || effortMax)) node.fail("effort bounds are given but the joint is not 'actuated: true'");
      }
      for (int d = 0; d < nd; ++d) {
        Joint& j = model.links[coords[d].first].joint;
        const int c = coords[d].second;
        j.qInitial[c] = q[d];
        if (actuated) {
          j.actuated = true;
          if (effortMin) j.effortMin[c] = (*effortMin)[d];
          if (effortMax) j.effortMax[c] = (*effortMax)[d];
          if (!(j.effortMax[c] > j.effortMin[c]))
            it->second.fail("an actuated joint needs effort bounds: give effort_min and effort_max, or the URDF limit's effort");
        }
      }
    }
    for (Link& link : model.links) {
      if (!link.joint.actuated) link.joint.effortMin = link.joint.effortMax = VecX();
      if (const std::string outside = qInitialOutsideLimits(link.joint); !outside.empty()) {
        const std::string& joint = building_[&link - model.links.data()].motions.front().joint;
        const auto it = given.find(joint);
        if (it != given.end() && it->second.has("q_initial")) it->second["q_initial"].fail(outside);
        failJoint(joint, outside + " (q_initial is 0 unless the sidecar's joints give it)");
      }
    }
  }

  std::string path_;
  YamlNode sidecar_;
  std::function<void(const std::string&)> warn_;
  urdf::ModelInterfaceSharedPtr urdf_;
  std::map<std::string, int> jointLines_, linkLines_;
  std::vector<std::string> jointOrder_;
  std::string rootName_;
  std::map<std::string, LinkFrame> frames_;
  std::set<std::string> insideChain_;  // URDF links inside a chain read as one joint: no frame of ours
  std::vector<Building> building_;
  std::map<std::string, std::vector<std::pair<int, int>>> coordinates_;  // URDF joint -> (link index, coordinate)
};

}  // namespace

bool urdfReaderAvailable() { return true; }

Model loadUrdfModel(const std::string& urdfPath, const std::string& sidecarPath, const UrdfOptions& options) {
  return UrdfReader(urdfPath, sidecarPath, options).read();
}

}  // namespace trispace

#else

namespace trispace {

bool urdfReaderAvailable() { return false; }

Model loadUrdfModel(const std::string& urdfPath, const std::string&, const UrdfOptions&) {
  throw ModelError(SourceLocation{urdfPath, 0, 0, ""},
                   "this trispace was built without liburdfdom (Debian: liburdfdom-dev), so it cannot read URDF");
}

}  // namespace trispace

#endif
