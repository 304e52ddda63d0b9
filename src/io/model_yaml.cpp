#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

#include "trispace/io/model_io.hpp"
#include "model_yaml.hpp"
#include "yaml_node.hpp"

namespace trispace {

namespace {

using io::ErrorKind;
using io::YamlNode;

// A direction given by the user: not zero, and made unit unless it is already (to round-off, so
// that a written model reads back bit for bit).
Vec3 readDirection(const YamlNode& node) {
  Vec3 v = node.asVec3();
  if (!(v.norm() > 0.0)) node.fail("a direction must not be zero");
  if (std::fabs(v.norm() - 1.0) > 1e-12) v.normalize();
  return v;
}

Mat3 readInertia(const YamlNode& node) {
  Mat3 inertia;
  if (node.isMap()) {
    node.allowKeys({"xx", "yy", "zz", "xy", "xz", "yz"});
    const double xy = node.has("xy") ? node["xy"].asDouble() : 0.0;
    const double xz = node.has("xz") ? node["xz"].asDouble() : 0.0;
    const double yz = node.has("yz") ? node["yz"].asDouble() : 0.0;
    // Read before the comma initializer: an error thrown inside it would unwind through Eigen's
    // "too few coefficients" assertion (found by fuzzing, tests/fuzz/corpus/fuzz_model_yaml).
    const double xx = node["xx"].asDouble(), yy = node["yy"].asDouble(), zz = node["zz"].asDouble();
    inertia << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  } else {
    inertia = node.asMatrix(3, 3);
    if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + inertia.cwiseAbs().maxCoeff()))
      node.fail("inertia must be symmetric");
  }
  if (!inertiaIsPositiveSemiDefinite(inertia)) {
    Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia, Eigen::EigenvaluesOnly);
    std::ostringstream s;
    s << "inertia must be symmetric positive semi-definite, no negative principal moment (eigenvalues "
      << eig.eigenvalues().transpose() << ")";
    node.fail(s.str());
  }
  return inertia;
}

Joint readJoint(const YamlNode& node) {
  node.allowKeys({"type", "location", "axis", "q_initial", "q_min", "q_max", "actuated", "effort_min", "effort_max"});
  Joint j;
  const YamlNode typeNode = node["type"];
  if (!parseJointType(typeNode.asString(), j.type))
    typeNode.fail("unknown joint type '" + typeNode.asString() + "' (expected one of: " + jointTypeNames() + ")");
  const int nd = jointDofs(j.type);
  if (jointHasAxis(j.type)) {
    j.axis = readDirection(node["axis"]);
  } else if (node.has("axis")) {
    node["axis"].fail(std::string("only an R_AXIS or P_AXIS joint has an axis (this one is ") + jointTypeName(j.type) + ")");
  }
  j.location = node.has("location") ? node["location"].asVec3() : Vec3::Zero();
  j.qInitial = node.has("q_initial") ? node["q_initial"].asVector(nd) : VecX::Zero(nd);
  const double inf = std::numeric_limits<double>::infinity();
  // Limits may be infinite (.inf / -.inf): a joint without limits.
  j.qMin = node.has("q_min") ? node["q_min"].asVector(nd, true) : VecX::Constant(nd, -inf);
  j.qMax = node.has("q_max") ? node["q_max"].asVector(nd, true) : VecX::Constant(nd, inf);
  for (int i = 0; i < nd; ++i) {
    if (j.qMin[i] > j.qMax[i])
      node["q_min"].fail("q_min[" + std::to_string(i) + "] = " + std::to_string(j.qMin[i]) + " is above q_max[" +
                         std::to_string(i) + "] = " + std::to_string(j.qMax[i]));
  }
  // A model that starts outside its own limits is a typo (a sign, a degree for a radian).
  if (const std::string outside = qInitialOutsideLimits(j); !outside.empty())
    (node.has("q_initial") ? node["q_initial"] : node).fail(outside);
  j.actuated = node.has("actuated") && node["actuated"].asBool();
  if (j.actuated) {
    j.effortMin = node["effort_min"].asVector(nd);
    j.effortMax = node["effort_max"].asVector(nd);
    for (int i = 0; i < nd; ++i)
      if (j.effortMin[i] > j.effortMax[i]) node["effort_min"].fail("effort_min is above effort_max");
  } else if (node.has("effort_min") || node.has("effort_max")) {
    node.fail("effort bounds are given but the joint is not 'actuated: true'");
  }
  return j;
}

using io::FrameLookup;
using io::LinkFrame;

// The attachment, and the rotation of the frame its location was given in (for a pulley's entry).
Attachment readAttachment(const YamlNode& node, const FrameLookup& frames, Mat3& rotation) {
  node.allowKeys({"link", "location"});
  const YamlNode linkNode = node["link"];
  std::string whyNot = "which does not exist";
  const std::optional<LinkFrame> frame = frames(linkNode.asString(), whyNot);
  if (!frame) linkNode.fail("attachment on link '" + linkNode.asString() + "', " + whyNot);
  rotation = frame->rotation;
  return Attachment{frame->link, frame->origin + frame->rotation * node["location"].asVec3()};
}

OperationalSpace readOpSpace(const YamlNode& node, const FrameLookup& frames) {
  node.allowKeys({"name", "type", "link", "offset", "axes"});
  OperationalSpace op;
  op.name = node["name"].asString();
  const std::string type = node["type"].asString();
  if (type == "position") op.kind = OpSpaceKind::Position;
  else if (type == "orientation") op.kind = OpSpaceKind::Orientation;
  else if (type == "pose") op.kind = OpSpaceKind::Pose;
  else node["type"].fail("unknown operational space type '" + type + "' (expected position, orientation or pose)");
  const YamlNode linkNode = node["link"];
  std::string whyNot = "which does not exist";
  const std::optional<LinkFrame> frame = frames(linkNode.asString(), whyNot);
  if (!frame || frame->link <= 0) linkNode.fail("operational space on link '" + linkNode.asString() + "', " + whyNot);
  op.link = frame->link;
  op.offset = frame->origin + frame->rotation * (node.has("offset") ? node["offset"].asVec3() : Vec3::Zero());
  // Orientation coordinates are the model link's Euler angles: a frame turned against it would
  // measure other angles (and position axes other rows).
  if (!frame->rotation.isIdentity(0.0) && (op.kind != OpSpaceKind::Position || node.has("axes")))
    linkNode.fail("link '" + linkNode.asString() + "' is turned against the model link it is fixed to: only a "
                  "position space with all three axes can be on it");
  if (node.has("axes")) {
    const YamlNode axesNode = node["axes"];
    // An orientation space always has its three Euler angles: axes would be ignored.
    if (op.kind == OpSpaceKind::Orientation) axesNode.fail("an orientation space has no axes (they select position rows)");
    const std::string axes = axesNode.asString();
    op.axes = {false, false, false};
    for (char c : axes) {
      if (c < 'x' || c > 'z') axesNode.fail("axes must be letters among x, y, z, got '" + axes + "'");
      if (op.axes[c - 'x']) axesNode.fail("axis '" + std::string(1, c) + "' given twice");
      op.axes[c - 'x'] = true;
    }
    if (axes.empty()) axesNode.fail("no axes given");
  }
  return op;
}

void checkUnique(std::set<std::string>& seen, const YamlNode& nameNode, const char* what) {
  if (!seen.insert(nameNode.asString()).second)
    nameNode.fail(std::string("duplicate ") + what + " name '" + nameNode.asString() + "'");
}

Model readModel(const YamlNode& root) {
  root.allowKeys({"name", "gravity", "links", "cables", "operational_spaces"});
  Model model;
  model.name = root.has("name") ? root["name"].asString() : std::filesystem::path(root.file()).stem().string();
  if (root.has("gravity")) model.gravity = root["gravity"].asVec3();

  const YamlNode links = root["links"];
  if (links.size() == 0) links.fail("a model needs at least one link");
  std::set<std::string> names;
  for (size_t k = 0; k < links.size(); ++k) {
    const YamlNode node = links.at(k);
    node.allowKeys({"name", "parent", "joint", "mass", "com", "inertia", "end"});
    Link link;
    const YamlNode nameNode = node["name"];
    link.name = nameNode.asString();
    if (link.name == "base") nameNode.fail("'base' is reserved for the fixed base");
    checkUnique(names, nameNode, "link");
    const YamlNode parentNode = node["parent"];
    link.parent = model.linkNumber(parentNode.asString());
    if (link.parent < 0)
      parentNode.fail("parent '" + parentNode.asString() + "' is not 'base' or a link defined above this one");
    link.joint = readJoint(node["joint"]);
    link.mass = node["mass"].asPositive();
    link.com = node.has("com") ? node["com"].asVec3() : Vec3::Zero();
    link.inertia = readInertia(node["inertia"]);
    link.end = node.has("end") ? node["end"].asVec3() : Vec3::Zero();
    model.links.push_back(link);
  }

  const FrameLookup frames = [&model](const std::string& name, std::string&) -> std::optional<LinkFrame> {
    const int link = model.linkNumber(name);
    if (link < 0) return std::nullopt;
    return LinkFrame{link, Vec3::Zero(), Mat3::Identity()};
  };
  io::readCablesAndOperationalSpaces(root, model, frames);
  try {
    model.finalize();
  } catch (const ModelError& e) {
    root.fail(e.what());
  }
  return model;
}

}  // namespace

namespace io {

void readCablesAndOperationalSpaces(const YamlNode& root, Model& model, const FrameLookup& frames) {
  std::set<std::string> cableNames;
  if (root.has("cables")) {
    const YamlNode cables = root["cables"];
    for (size_t c = 0; c < cables.size(); ++c) {
      const YamlNode node = cables.at(c);
      node.allowKeys({"name", "f_min", "f_max", "pulley", "attachments"});
      Cable cable;
      const YamlNode nameNode = node["name"];
      cable.name = nameNode.asString();
      checkUnique(cableNames, nameNode, "cable");
      cable.fMin = node["f_min"].asDouble();
      cable.fMax = node["f_max"].asDouble();
      if (cable.fMin < 0.0) node["f_min"].fail("f_min must be >= 0 (a cable can only pull)");
      if (cable.fMin > cable.fMax) node["f_min"].fail("f_min is above f_max");
      const YamlNode attachments = node["attachments"];
      if (attachments.size() < 2) attachments.fail("a cable needs at least two attachments");
      Mat3 firstRotation = Mat3::Identity(), rotation;
      for (size_t s = 0; s < attachments.size(); ++s) {
        cable.attachments.push_back(readAttachment(attachments.at(s), frames, rotation));
        if (s == 0) firstRotation = rotation;
      }
      if (node.has("pulley")) {
        const YamlNode pulley = node["pulley"];
        pulley.allowKeys({"radius", "entry"});
        cable.hasPulley = true;
        cable.pulley.radius = pulley["radius"].asPositive();
        cable.pulley.entry = firstRotation * readDirection(pulley["entry"]);
        if (cable.attachments[0].link != 0)
          attachments.at(0)["link"].fail("a cable with a pulley starts at the pulley, on the base: this attachment must be on 'base'");
      }
      model.cables.push_back(cable);
    }
  }

  std::set<std::string> opNames;
  if (root.has("operational_spaces")) {
    const YamlNode ops = root["operational_spaces"];
    for (size_t s = 0; s < ops.size(); ++s) {
      const YamlNode node = ops.at(s);
      checkUnique(opNames, node["name"], "operational space");
      model.opSpaces.push_back(readOpSpace(node, frames));
    }
  }
}

void writeYamlVector(std::ostream& out, const Eigen::Ref<const VecX>& v) {
  out << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i > 0) out << ", ";
    if (std::isinf(v[i])) out << (v[i] > 0 ? ".inf" : "-.inf");
    else out << v[i];
  }
  out << "]";
}

std::string cablesAndOperationalSpacesYaml(const Model& model) {
  std::ostringstream out;
  out << std::setprecision(17);
  if (!model.cables.empty()) {
    out << "cables:\n";
    for (const Cable& cable : model.cables) {
      out << "  - name: " << YAML::Node(cable.name) << "\n    f_min: " << cable.fMin << "\n    f_max: " << cable.fMax << "\n";
      if (cable.hasPulley) {
        out << "    pulley: {radius: " << cable.pulley.radius << ", entry: ";
        writeYamlVector(out, cable.pulley.entry);
        out << "}\n";
      }
      out << "    attachments:\n";
      for (const Attachment& a : cable.attachments) {
        out << "      - {link: " << YAML::Node(model.linkName(a.link)) << ", location: ";
        writeYamlVector(out, a.location);
        out << "}\n";
      }
    }
  }
  if (!model.opSpaces.empty()) {
    out << "operational_spaces:\n";
    for (const OperationalSpace& op : model.opSpaces) {
      const char* type = op.kind == OpSpaceKind::Position ? "position" : op.kind == OpSpaceKind::Orientation ? "orientation" : "pose";
      out << "  - name: " << YAML::Node(op.name) << "\n    type: " << type << "\n    link: " << YAML::Node(model.linkName(op.link))
          << "\n    offset: ";
      writeYamlVector(out, op.offset);
      out << "\n";
      if (op.kind != OpSpaceKind::Orientation) {
        std::string axes;
        for (int a = 0; a < 3; ++a)
          if (op.axes[a]) axes += static_cast<char>('x' + a);
        out << "    axes: " << axes << "\n";
      }
    }
  }
  return out.str();
}

}  // namespace io

Model parseModelYaml(const std::string& text, const std::string& sourceName) {
  return readModel(YamlNode::loadString(text, sourceName, ErrorKind::Model));
}

Model loadModelYaml(const std::string& path) { return readModel(YamlNode::loadFile(path, ErrorKind::Model)); }

std::string modelToYaml(const Model& model) {
  std::ostringstream out;
  out << std::setprecision(17);
  out << "# trispace model (format: docs/model-format.md)\n";
  out << "name: " << YAML::Node(model.name) << "\n";
  out << "gravity: ";
  io::writeYamlVector(out, model.gravity);
  out << "\nlinks:\n";
  for (const Link& link : model.links) {
    const Joint& j = link.joint;
    out << "  - name: " << YAML::Node(link.name) << "\n";
    out << "    parent: " << YAML::Node(model.linkName(link.parent)) << "\n";
    out << "    joint:\n      type: " << jointTypeName(j.type) << "\n      location: ";
    io::writeYamlVector(out, j.location);
    if (jointHasAxis(j.type)) {
      out << "\n      axis: ";
      io::writeYamlVector(out, j.axis);
    }
    out << "\n      q_initial: ";
    io::writeYamlVector(out, j.qInitial);
    out << "\n      q_min: ";
    io::writeYamlVector(out, j.qMin);
    out << "\n      q_max: ";
    io::writeYamlVector(out, j.qMax);
    out << "\n";
    if (j.actuated) {
      out << "      actuated: true\n      effort_min: ";
      io::writeYamlVector(out, j.effortMin);
      out << "\n      effort_max: ";
      io::writeYamlVector(out, j.effortMax);
      out << "\n";
    }
    out << "    mass: " << link.mass << "\n    com: ";
    io::writeYamlVector(out, link.com);
    const Mat3& I = link.inertia;
    out << "\n    inertia: {xx: " << I(0, 0) << ", yy: " << I(1, 1) << ", zz: " << I(2, 2) << ", xy: " << I(0, 1)
        << ", xz: " << I(0, 2) << ", yz: " << I(1, 2) << "}\n    end: ";
    io::writeYamlVector(out, link.end);
    out << "\n";
  }
  out << io::cablesAndOperationalSpacesYaml(model);
  return out.str();
}

void saveModelYaml(const Model& model, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw ModelError(SourceLocation{path, 0, 0, ""}, "cannot write file");
  out << modelToYaml(model);
}

}  // namespace trispace
