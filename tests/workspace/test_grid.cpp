// Grid specs: the points they make, and clear errors for bad ones.
#include <gtest/gtest.h>

#include "trispace/io/model_io.hpp"
#include "trispace/workspace/grid.hpp"

namespace trispace {
namespace {

const Model& bmarm() {
  static const Model m = loadModel(paths::sourceDir() + "/models/bmarm.yaml");
  return m;
}

TEST(Grid, PointsVaryTheLastAxisFastest) {
  const Grid g = parseGrid(bmarm(), "q1=-1:1:3, q4=0:0.5:2, q2=0.25", bmarm().qInitial);
  ASSERT_EQ(g.size(), 6u);
  VecX q(4);
  g.point(0, q);
  EXPECT_EQ(q, Eigen::Vector4d(-1, 0.25, bmarm().qInitial[2], 0));
  g.point(1, q);
  EXPECT_EQ(q, Eigen::Vector4d(-1, 0.25, bmarm().qInitial[2], 0.5));
  g.point(5, q);
  EXPECT_EQ(q, Eigen::Vector4d(1, 0.25, bmarm().qInitial[2], 0.5));
}

TEST(Grid, RestSamplesEveryOtherDofOverItsLimits) {
  const Grid g = parseGrid(bmarm(), "q2=0:0:1,rest=5", bmarm().qInitial);
  EXPECT_EQ(g.size(), 125u);
  VecX q(4);
  g.point(124, q);
  EXPECT_EQ(q, Eigen::Vector4d(1, 0, 1, 1));
}

void expectError(const std::string& spec, const std::string& fragment) {
  try {
    parseGrid(bmarm(), spec, bmarm().qInitial);
    ADD_FAILURE() << "no error for '" << spec << "'";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Grid, BadSpecsSayWhatIsWrong) {
  expectError("", "empty");
  expectError("q9=0:1:3", "'q9' is not a joint coordinate of BMArm (it has q1..q4)");
  expectError("q1=0:1", "expected min:max:count");
  expectError("q1=0:x:3", "'x' is not a number");
  expectError("q1=0:1:2.5", "must be a whole number >= 1");
  expectError("q1=0:1:0", "must be a whole number >= 1");
  expectError("q1=1:0:3", "min 1 is above max 0");
  expectError("q1=-2:0:3", "leaves the joint limits [-1, 1] of q1");
  expectError("q1=0:1:3,q1=0", "q1 is named twice");
  expectError("q1", "expected NAME=min:max:count");
  expectError("x=0:1:3", "only a single-body robot");
  expectError("elbow=0:1:3", "unknown axis 'elbow'");
  expectError("q1=0:1:3,,q2=0", "empty axis");
  expectError("rest=100000", "more than the limit");
}

TEST(Grid, PoseCoordinatesOfASingleBody) {
  Model m;
  m.name = "body";
  Link l;
  l.name = "platform";
  l.joint.type = JointType::SPATIAL_EULER_XYZ;
  l.joint.qInitial = VecX::Zero(6);
  l.joint.qMin = VecX::Constant(6, -2);
  l.joint.qMax = VecX::Constant(6, 2);
  l.mass = 1;
  m.links.push_back(l);
  Cable c;
  c.name = "c";
  c.attachments = {{0, Vec3(0, 0, 1)}, {1, Vec3::Zero()}};
  c.fMax = 1;
  m.cables.push_back(c);
  m.finalize();
  const Grid g = parseGrid(m, "x=-1:1:3,z=0:1:2,b=0.5", m.qInitial);
  EXPECT_EQ(g.size(), 6u);
  VecX q(6);
  g.point(5, q);
  EXPECT_EQ(q[0], 1.0);
  EXPECT_EQ(q[2], 1.0);
  EXPECT_EQ(q[4], 0.5);
}

}  // namespace
}  // namespace trispace
