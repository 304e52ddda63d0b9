#pragma once
// The robot description: a kinematic tree of rigid links, ideal cables, active joints and
// operational spaces. A Model is built once (by a loader or by hand, then finalize()) and never
// changes; every buffer a computation needs lives in a Data (data.hpp).

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "trispace/base/errors.hpp"

namespace trispace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

// Joint types, as in the reference (CASPR) models. Each is a sequence of elementary one-degree-
// of-freedom motions applied one after the other in the moving frame (see dofPrimitives):
//   R_X/R_Y/R_Z        rotation about the local axis
//   R_AXIS             rotation about the joint's own `axis` (a unit vector, parent frame)
//   P_AXIS             translation along the joint's own `axis` (a unit vector, parent frame)
//   P_X/P_Y/P_Z        translation along the local axis
//   P_XY/P_XZ/P_YZ     q = (first, second): translation in a plane
//   PLANAR_XY          q = (x, y, theta_z);  PLANAR_XZ (x, z, theta_y);  PLANAR_YZ (y, z, theta_x)
//   S_EULER_XYZ        q = (a, b, c), R = Rx(a) Ry(b) Rz(c)
//   S_FIXED_XYZ        q = (a, b, c), R = Rz(c) Ry(b) Rx(a) (rotations about the fixed axes x, y, z)
//   T_XYZ              q = (x, y, z)
//   SPATIAL_EULER_XYZ  q = (x, y, z, a, b, c): translation, then Rx(a) Ry(b) Rz(c)
//   UNIVERSAL_XY, U_XY q = (a, b), R = Rx(a) Ry(b);  U_XZ R = Rx(a) Rz(b);  U_YZ R = Ry(a) Rz(b)
enum class JointType {
  R_X, R_Y, R_Z, P_X, P_Y, P_Z,
  PLANAR_XY, PLANAR_XZ, PLANAR_YZ,
  S_EULER_XYZ, T_XYZ, SPATIAL_EULER_XYZ, UNIVERSAL_XY,
  U_XY, U_XZ, U_YZ, P_XY, P_XZ, P_YZ, S_FIXED_XYZ, R_AXIS, P_AXIS,
};
// Number of joint types (they are numbered 0 .. kJointTypeCount - 1).
constexpr int kJointTypeCount = static_cast<int>(JointType::P_AXIS) + 1;

// One elementary motion of a joint: a rotation about, or a translation along, a local axis.
struct DofPrimitive {
  bool revolute = true;
  int axis = 0;          // 0 = x, 1 = y, 2 = z; -1: the joint's own axis (R_AXIS, P_AXIS), in `direction`
  int coordinate = 0;    // which of the joint's coordinates drives it (S_FIXED_XYZ applies c first)
  Vec3 direction = Vec3::UnitX();  // the unit axis in the frame it is applied in (every kind)
};

// Number of degrees of freedom of a joint type.
int jointDofs(JointType type);
// The elementary motions of a joint type, in the order they are applied (R_AXIS, P_AXIS: axis -1
// and a direction of x until the model gives the joint's axis).
std::vector<DofPrimitive> dofPrimitives(JointType type);
// Whether the type needs Joint::axis (R_AXIS, P_AXIS).
bool jointHasAxis(JointType type);
// "R_X", ..., and back; parseJointType returns false on an unknown name.
const char* jointTypeName(JointType type);
bool parseJointType(const std::string& name, JointType& type);
// Every joint type name, for error messages ("expected one of ...").
std::string jointTypeNames();

// A symmetric 3 x 3 inertia with no negative principal moment (zero moments allowed, up to
// round-off).
bool inertiaIsPositiveSemiDefinite(const Mat3& inertia);

struct Joint {
  JointType type = JointType::R_Z;
  Vec3 location = Vec3::Zero();  // joint origin in the parent link's frame
  Vec3 axis = Vec3::UnitZ();     // R_AXIS, P_AXIS only: the rotation / sliding axis (unit length), parent frame
  VecX qInitial, qMin, qMax;     // one entry per degree of freedom
  bool actuated = false;         // an active joint of an HCDR
  VecX effortMin, effortMax;     // per dof, when actuated (N or N m)
};

// The first coordinate of q_initial outside [q_min, q_max], as the readers report it
// ("q_initial[0] = 0.600000 lies outside [q_min, q_max] = [-0.350000, 0.350000]"); empty when
// q_initial lies within its limits. Both model readers refuse such a joint (docs/model-format.md).
std::string qInitialOutsideLimits(const Joint& joint);

struct Link {
  std::string name;
  int parent = 0;  // 0 = base, otherwise the 1-based number of an earlier link
  Joint joint;
  double mass = 0.0;
  Vec3 com = Vec3::Zero();          // centre of mass, link frame
  Mat3 inertia = Mat3::Identity();  // about the centre of mass, link frame; positive semi-definite
  Vec3 end = Vec3::Zero();          // end location, link frame: the link segment is joint -> end
};

// One attachment point of a cable: on the base (link 0) or on a link (1-based), in that frame.
struct Attachment {
  int link = 0;
  Vec3 location = Vec3::Zero();
};

// A pulley on the base that a cable leaves over (CASPR's base_rotating_pulley). The cable runs
// from its winch along `entry` into the pulley at the cable's first attachment point (on the
// base); the pulley swivels about that line, so its plane always holds the cable's second point,
// wraps the cable over an arc of `radius` and lets it go on the tangent towards that point.
struct Pulley {
  double radius = 0.0;         // > 0, m
  Vec3 entry = Vec3::UnitZ();  // unit: the direction the cable runs in as it reaches the pulley
};

// An ideal cable: straight segments between consecutive attachment points, the first of them
// over a base pulley when the cable has one.
struct Cable {
  std::string name;
  std::vector<Attachment> attachments;  // at least two
  double fMin = 0.0, fMax = 0.0;        // 0 <= fMin <= fMax
  bool hasPulley = false;               // attachments[0] is on the base: the pulley's entry point
  Pulley pulley;
};

enum class OpSpaceKind { Position, Orientation, Pose };

// An operational space on a link: the position of a point (any subset of x, y, z), the
// orientation of the link frame as XYZ Euler angles (R = Rx Ry Rz), or both (pose).
struct OperationalSpace {
  std::string name;
  OpSpaceKind kind = OpSpaceKind::Position;
  int link = 1;                                   // 1-based
  Vec3 offset = Vec3::Zero();                     // point on the link, link frame
  std::array<bool, 3> axes = {true, true, true};  // position axes used (x, y, z)
  int dim() const;                                // rows this space adds to x
};

class Model {
 public:
  std::string name;
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);
  std::vector<Link> links;  // links[k] is link number k + 1; parents come before children
  std::vector<Cable> cables;
  std::vector<OperationalSpace> opSpaces;

  // Checks every invariant (throws ModelError naming the offending item) and derives the
  // index tables below. Call once after filling the public members; the Model is then fixed.
  void finalize();

  // Sizes: n joints (degrees of freedom), m cables, p active dofs, r operational dimension.
  int n = 0, m = 0, p = 0, r = 0;
  int numLinks() const { return static_cast<int>(links.size()); }

  // Derived tables (valid after finalize()).
  VecX qInitial, qMin, qMax;   // n
  VecX fMin, fMax;             // m
  VecX tauMin, tauMax;         // p
  VecX aMin, aMax;             // m + p: a = [f; tau]
  std::vector<int> linkFirstDof;                // per link: index of its first dof in q
  std::vector<int> linkNumDofs;                 // per link
  std::vector<int> dofLink;                     // per dof: 0-based link index
  std::vector<DofPrimitive> dofPrimitive;       // per dof
  // Per link, the dofs in the order their motions are applied: entries linkFirstDof[k] ..
  // + linkNumDofs[k] - 1 of dofSequence (the identity but for S_FIXED_XYZ); dofRank inverts it.
  std::vector<int> dofSequence, dofRank;
  std::vector<int> activeDofs;                  // p entries: dof index of each active effort
  std::vector<int> passiveDofs;                 // n - p entries: the dofs only the cables drive
  std::vector<std::vector<int>> linkSupport;    // per link: all dofs that move it, ascending
  std::vector<int> opRowStart;                  // per operational space: first row in x

  // 1-based link number for a name, 0 for "base"; -1 when unknown.
  int linkNumber(const std::string& linkName) const;
  // The name of a 1-based link number ("base" for 0).
  std::string linkName(int number) const;

 private:
  bool finalized_ = false;
};

}  // namespace trispace
