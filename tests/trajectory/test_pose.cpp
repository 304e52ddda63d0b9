#include "trispace/trajectory/pose.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "trajectory/support.hpp"
#include "trispace/trajectory/shapes.hpp"
#include "trispace/trajectory/spline.hpp"

namespace trispace {
namespace {

using test::sample;

std::shared_ptr<const QuinticSpline> eulerSpline() {
  Eigen::MatrixXd e(3, 4), rates = Eigen::MatrixXd::Zero(3, 4);
  e << 0.0, 0.3, -0.2, 0.1,  //
      0.0, 0.5, 0.4, -0.3,   //
      -1.5708, -1.0, 0.0, 1.5708;
  rates.col(1) << 0.2, -0.1, 0.3;
  return std::make_shared<QuinticSpline>(std::vector<double>{0.0, 2.0, 5.0, 9.0}, e, rates);
}

TEST(PoseTrajectory, ConstantOrientationStacksPositionAndAngles) {
  auto position = std::make_shared<Rose>(RoseParams{});
  const Eigen::Vector3d euler(0.0, 0.0, -1.5708);
  const PoseTrajectory pose(position, euler);
  EXPECT_EQ(pose.dim(), 6);
  EXPECT_EQ(pose.duration(), position->duration());
  for (const double t : {-1.0, 0.0, 3.7, 11.0, 20.0, 25.0}) {
    const auto s = sample(pose, t), p = sample(*position, t);
    EXPECT_EQ(Eigen::VectorXd(s.x.head<3>()), p.x);
    EXPECT_EQ(Eigen::VectorXd(s.xd.head<3>()), p.xd);
    EXPECT_EQ(Eigen::VectorXd(s.xdd.head<3>()), p.xdd);
    EXPECT_EQ(Eigen::Vector3d(s.x.tail<3>()), euler);
    EXPECT_TRUE(s.xd.tail<3>().isZero(0.0) && s.xdd.tail<3>().isZero(0.0));
  }
}

TEST(PoseTrajectory, SplineOrientationDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(31);
  ToroidalParams torus;
  torus.frame = test::randomFrame(rng);
  torus.duration = 7.0;  // shorter than the orientation spline: the pose lasts 9 s
  const PoseTrajectory pose(std::make_shared<Toroidal>(torus), eulerSpline());
  EXPECT_EQ(pose.duration(), 9.0);
  test::expectDerivativesMatchFiniteDifferences(
      pose, test::randomTimesAwayFrom(rng, pose.duration(), 300, {0.0, 2.0, 5.0, 7.0, 9.0}), "pose");
  // After 7 s the position holds while the orientation still moves.
  const auto s = sample(pose, 8.0);
  EXPECT_TRUE(s.xd.head<3>().isZero(0.0));
  EXPECT_GT(s.xd.tail<3>().norm(), 0.0);
  EXPECT_EQ(Eigen::VectorXd(s.x.tail<3>()), sample(*eulerSpline(), 8.0).x);
}

TEST(PoseTrajectory, RejectsMissingOrWrongSizedParts) {
  using test::expectConfigError;
  auto star = std::make_shared<Star>(StarParams{});
  const Eigen::MatrixXd p = Eigen::MatrixXd::Zero(6, 2);
  auto sixD = std::make_shared<QuinticSpline>(std::vector<double>{0.0, 1.0}, p);
  expectConfigError([&] { PoseTrajectory(nullptr, Eigen::Vector3d::Zero()); }, {"PoseTrajectory", "position", "null"});
  expectConfigError([&] { PoseTrajectory(sixD, Eigen::Vector3d::Zero()); }, {"position", "dim 3, got 6"});
  expectConfigError([&] { PoseTrajectory(star, std::shared_ptr<const Trajectory>()); }, {"orientation", "null"});
  expectConfigError([&] { PoseTrajectory(star, sixD); }, {"orientation (XYZ Euler angles)", "dim 3, got 6"});
  expectConfigError([&] { ConstantTrajectory(Eigen::VectorXd(), 1.0); }, {"ConstantTrajectory", "empty"});
  expectConfigError([&] { ConstantTrajectory(Eigen::VectorXd::Zero(3), -1.0); }, {"ConstantTrajectory", "duration", "-1"});
}

}  // namespace
}  // namespace trispace
