#include "trispace/model/model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <set>

namespace trispace {

namespace {

struct JointTypeInfo {
  JointType type;
  const char* name;
  std::vector<DofPrimitive> dofs;  // in the order they are applied
};

DofPrimitive rot(int axis, int coordinate) { return {true, axis, coordinate, Vec3::Unit(axis)}; }
DofPrimitive slide(int axis, int coordinate) { return {false, axis, coordinate, Vec3::Unit(axis)}; }

const std::vector<JointTypeInfo>& jointTable() {
  static const std::vector<JointTypeInfo> table = {
      {JointType::R_X, "R_X", {rot(0, 0)}},
      {JointType::R_Y, "R_Y", {rot(1, 0)}},
      {JointType::R_Z, "R_Z", {rot(2, 0)}},
      {JointType::P_X, "P_X", {slide(0, 0)}},
      {JointType::P_Y, "P_Y", {slide(1, 0)}},
      {JointType::P_Z, "P_Z", {slide(2, 0)}},
      {JointType::PLANAR_XY, "PLANAR_XY", {slide(0, 0), slide(1, 1), rot(2, 2)}},
      {JointType::PLANAR_XZ, "PLANAR_XZ", {slide(0, 0), slide(2, 1), rot(1, 2)}},
      {JointType::PLANAR_YZ, "PLANAR_YZ", {slide(1, 0), slide(2, 1), rot(0, 2)}},
      {JointType::S_EULER_XYZ, "S_EULER_XYZ", {rot(0, 0), rot(1, 1), rot(2, 2)}},
      {JointType::T_XYZ, "T_XYZ", {slide(0, 0), slide(1, 1), slide(2, 2)}},
      {JointType::SPATIAL_EULER_XYZ,
       "SPATIAL_EULER_XYZ",
       {slide(0, 0), slide(1, 1), slide(2, 2), rot(0, 3), rot(1, 4), rot(2, 5)}},
      {JointType::UNIVERSAL_XY, "UNIVERSAL_XY", {rot(0, 0), rot(1, 1)}},
      {JointType::U_XY, "U_XY", {rot(0, 0), rot(1, 1)}},
      {JointType::U_XZ, "U_XZ", {rot(0, 0), rot(2, 1)}},
      {JointType::U_YZ, "U_YZ", {rot(1, 0), rot(2, 1)}},
      {JointType::P_XY, "P_XY", {slide(0, 0), slide(1, 1)}},
      {JointType::P_XZ, "P_XZ", {slide(0, 0), slide(2, 1)}},
      {JointType::P_YZ, "P_YZ", {slide(1, 0), slide(2, 1)}},
      // R = Rz(c) Ry(b) Rx(a): in the moving frame, c is applied first and a last.
      {JointType::S_FIXED_XYZ, "S_FIXED_XYZ", {rot(2, 2), rot(1, 1), rot(0, 0)}},
      {JointType::R_AXIS, "R_AXIS", {{true, -1, 0, Vec3::UnitX()}}},
      {JointType::P_AXIS, "P_AXIS", {{false, -1, 0, Vec3::UnitX()}}},
  };
  return table;
}

const JointTypeInfo& info(JointType type) {
  for (const auto& entry : jointTable())
    if (entry.type == type) return entry;
  throw ModelError("unknown joint type");
}

bool allFinite(const Eigen::Ref<const MatX>& a) { return a.allFinite(); }

std::string itemName(const char* kind, size_t index, const std::string& name) {
  return std::string(kind) + "[" + std::to_string(index) + "]" + (name.empty() ? "" : " '" + name + "'");
}

}  // namespace

bool inertiaIsPositiveSemiDefinite(const Mat3& inertia) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia, Eigen::EigenvaluesOnly);
  // Round-off of a zero moment (from the parallel-axis theorem, say) is not a negative moment.
  return eig.eigenvalues().minCoeff() >= -1e-12 * std::max(1e-300, eig.eigenvalues().cwiseAbs().maxCoeff());
}

int jointDofs(JointType type) { return static_cast<int>(info(type).dofs.size()); }
std::vector<DofPrimitive> dofPrimitives(JointType type) { return info(type).dofs; }
bool jointHasAxis(JointType type) { return type == JointType::R_AXIS || type == JointType::P_AXIS; }

std::string qInitialOutsideLimits(const Joint& joint) {
  for (Eigen::Index i = 0; i < joint.qInitial.size(); ++i)
    if (joint.qInitial[i] < joint.qMin[i] || joint.qInitial[i] > joint.qMax[i])
      return "q_initial[" + std::to_string(i) + "] = " + std::to_string(joint.qInitial[i]) +
             " lies outside [q_min, q_max] = [" + std::to_string(joint.qMin[i]) + ", " + std::to_string(joint.qMax[i]) + "]";
  return "";
}
const char* jointTypeName(JointType type) { return info(type).name; }

bool parseJointType(const std::string& name, JointType& type) {
  for (const auto& entry : jointTable()) {
    if (name == entry.name) {
      type = entry.type;
      return true;
    }
  }
  return false;
}

std::string jointTypeNames() {
  std::string s;
  for (const auto& entry : jointTable()) s += (s.empty() ? "" : ", ") + std::string(entry.name);
  return s;
}

int OperationalSpace::dim() const {
  const int pos = static_cast<int>(axes[0]) + static_cast<int>(axes[1]) + static_cast<int>(axes[2]);
  switch (kind) {
    case OpSpaceKind::Position: return pos;
    case OpSpaceKind::Orientation: return 3;
    case OpSpaceKind::Pose: return pos + 3;
  }
  return 0;
}

int Model::linkNumber(const std::string& linkName) const {
  if (linkName == "base") return 0;
  for (size_t k = 0; k < links.size(); ++k)
    if (links[k].name == linkName) return static_cast<int>(k) + 1;
  return -1;
}

std::string Model::linkName(int number) const {
  if (number == 0) return "base";
  if (number < 1 || number > numLinks()) return "<link " + std::to_string(number) + ">";
  return links[number - 1].name;
}

void Model::finalize() {
  if (finalized_) throw ModelError("model '" + name + "': finalize() called twice");
  if (links.empty()) throw ModelError("model '" + name + "': it has no links");
  if (!gravity.allFinite()) throw ModelError("model '" + name + "': gravity is not finite");

  std::set<std::string> names;
  n = 0;
  p = 0;
  for (size_t k = 0; k < links.size(); ++k) {
    const Link& link = links[k];
    const std::string item = itemName("links", k, link.name);
    if (link.name.empty()) throw ModelError(item + ": a link needs a name");
    if (link.name == "base") throw ModelError(item + ": 'base' is reserved for the fixed base");
    if (!names.insert(link.name).second) throw ModelError(item + ": duplicate link name");
    if (link.parent < 0 || link.parent > static_cast<int>(k))
      throw ModelError(item + ": parent must be the base or an earlier link");
    if (!(link.mass > 0.0) || !std::isfinite(link.mass))
      throw ModelError(item + ": mass must be positive and finite");
    if (!link.com.allFinite() || !link.end.allFinite() || !link.joint.location.allFinite())
      throw ModelError(item + ": com, end and joint location must be finite");
    if (!link.inertia.allFinite() || (link.inertia - link.inertia.transpose()).norm() > 1e-12 * (1.0 + link.inertia.norm()))
      throw ModelError(item + ": inertia must be a finite symmetric matrix");
    // Zero principal moments are allowed (a point mass, a thin rod) when the joints never turn the
    // link about them; dynamics' checkMassMatrix says so at load time when they do.
    if (!inertiaIsPositiveSemiDefinite(link.inertia))
      throw ModelError(item + ": inertia must be positive semi-definite (no negative principal moment)");

    const Joint& j = link.joint;
    const int nd = jointDofs(j.type);
    if (j.qInitial.size() != nd || j.qMin.size() != nd || j.qMax.size() != nd)
      throw ModelError(item + ": joint " + jointTypeName(j.type) + " needs " + std::to_string(nd) +
                       " values in q_initial, q_min and q_max");
    if (jointHasAxis(j.type) && (!j.axis.allFinite() || std::fabs(j.axis.norm() - 1.0) > 1e-9))
      throw ModelError(item + ": the axis of an " + jointTypeName(j.type) + " joint must be a unit vector");
    if (!allFinite(j.qInitial) || j.qMin.hasNaN() || j.qMax.hasNaN())
      throw ModelError(item + ": q_initial must be finite and the limits must be numbers");
    if ((j.qMin.array() > j.qMax.array()).any()) throw ModelError(item + ": q_min > q_max");
    if (j.actuated) {
      if (j.effortMin.size() != nd || j.effortMax.size() != nd)
        throw ModelError(item + ": an actuated joint needs " + std::to_string(nd) + " values in effort_min and effort_max");
      if (!allFinite(j.effortMin) || !allFinite(j.effortMax))
        throw ModelError(item + ": effort bounds must be finite");
      if ((j.effortMin.array() > j.effortMax.array()).any()) throw ModelError(item + ": effort_min > effort_max");
      p += nd;
    }
    n += nd;
  }

  m = static_cast<int>(cables.size());
  std::set<std::string> cableNames;
  for (size_t c = 0; c < cables.size(); ++c) {
    const Cable& cable = cables[c];
    const std::string item = itemName("cables", c, cable.name);
    if (cable.name.empty()) throw ModelError(item + ": a cable needs a name");
    if (!cableNames.insert(cable.name).second) throw ModelError(item + ": duplicate cable name");
    if (cable.attachments.size() < 2) throw ModelError(item + ": a cable needs at least two attachments");
    for (const auto& a : cable.attachments) {
      if (a.link < 0 || a.link > numLinks()) throw ModelError(item + ": attachment on a link that does not exist");
      if (!a.location.allFinite()) throw ModelError(item + ": attachment location must be finite");
    }
    // Two consecutive points fixed to one body make a segment of constant zero length: no
    // direction, so no cable Jacobian (the unit vector would be 0/0).
    for (size_t k = 0; k + 1 < cable.attachments.size(); ++k) {
      const Attachment& a = cable.attachments[k];
      const Attachment& b = cable.attachments[k + 1];
      if (a.link == b.link && (a.location - b.location).norm() < 1e-12)
        throw ModelError(item + ": attachments " + std::to_string(k + 1) + " and " + std::to_string(k + 2) +
                         " are the same point of one body (a segment of zero length)");
    }
    if (cable.hasPulley) {
      if (cable.attachments[0].link != 0) throw ModelError(item + ": a pulley is on the base: its first attachment must be on the base");
      if (!(cable.pulley.radius > 0.0) || !std::isfinite(cable.pulley.radius))
        throw ModelError(item + ": the pulley radius must be positive and finite");
      if (!cable.pulley.entry.allFinite() || std::fabs(cable.pulley.entry.norm() - 1.0) > 1e-9)
        throw ModelError(item + ": the pulley's entry direction must be a unit vector");
    }
    if (!std::isfinite(cable.fMin) || !std::isfinite(cable.fMax)) throw ModelError(item + ": force bounds must be finite");
    if (cable.fMin < 0.0) throw ModelError(item + ": f_min must be >= 0");
    if (cable.fMin > cable.fMax) throw ModelError(item + ": f_min > f_max");
  }

  r = 0;
  std::set<std::string> opNames;
  opRowStart.clear();
  for (size_t s = 0; s < opSpaces.size(); ++s) {
    const OperationalSpace& op = opSpaces[s];
    const std::string item = itemName("operational_spaces", s, op.name);
    if (!opNames.insert(op.name).second) throw ModelError(item + ": duplicate operational space name");
    if (op.link < 1 || op.link > numLinks()) throw ModelError(item + ": link does not exist");
    if (!op.offset.allFinite()) throw ModelError(item + ": offset must be finite");
    if (op.dim() == 0) throw ModelError(item + ": no axes selected");
    opRowStart.push_back(r);
    r += op.dim();
  }

  // Index tables.
  linkFirstDof.assign(links.size(), 0);
  linkNumDofs.assign(links.size(), 0);
  dofLink.clear();
  dofPrimitive.assign(n, DofPrimitive{});
  dofSequence.clear();
  dofRank.assign(n, 0);
  activeDofs.clear();
  qInitial.resize(n);
  qMin.resize(n);
  qMax.resize(n);
  tauMin.resize(p);
  tauMax.resize(p);
  int dof = 0;
  int active = 0;
  for (size_t k = 0; k < links.size(); ++k) {
    const Joint& j = links[k].joint;
    const auto prims = dofPrimitives(j.type);
    const int nd = static_cast<int>(prims.size());
    linkFirstDof[k] = dof;
    linkNumDofs[k] = nd;
    qInitial.segment(dof, nd) = j.qInitial;
    qMin.segment(dof, nd) = j.qMin;
    qMax.segment(dof, nd) = j.qMax;
    for (int s = 0; s < nd; ++s) {
      DofPrimitive prim = prims[s];
      if (prim.axis < 0) prim.direction = j.axis;
      dofPrimitive[dof + prim.coordinate] = prim;
      dofRank[dof + prim.coordinate] = dof + s;
      dofSequence.push_back(dof + prim.coordinate);
    }
    for (int i = 0; i < nd; ++i) {
      dofLink.push_back(static_cast<int>(k));
      if (j.actuated) {
        activeDofs.push_back(dof + i);
        tauMin[active] = j.effortMin[i];
        tauMax[active] = j.effortMax[i];
        ++active;
      }
    }
    dof += nd;
  }

  passiveDofs.clear();
  for (int i = 0; i < n; ++i)
    if (std::find(activeDofs.begin(), activeDofs.end(), i) == activeDofs.end()) passiveDofs.push_back(i);

  linkSupport.assign(links.size(), {});
  for (size_t k = 0; k < links.size(); ++k) {
    std::vector<int> support;
    for (int link = static_cast<int>(k) + 1; link != 0; link = links[link - 1].parent) {
      for (int i = linkNumDofs[link - 1] - 1; i >= 0; --i) support.push_back(linkFirstDof[link - 1] + i);
    }
    std::sort(support.begin(), support.end());
    linkSupport[k] = support;
  }

  fMin.resize(m);
  fMax.resize(m);
  for (int c = 0; c < m; ++c) {
    fMin[c] = cables[c].fMin;
    fMax[c] = cables[c].fMax;
  }
  aMin.resize(m + p);
  aMax.resize(m + p);
  aMin << fMin, tauMin;
  aMax << fMax, tauMax;
  finalized_ = true;
}

}  // namespace trispace
