#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "trajectory/support.hpp"
#include "trispace/trajectory/paper.hpp"

namespace trispace {
namespace {

using test::sample;

// star_m of the reference model, as the paper's BMArm runs use it (times are cumulative).
const double kTimes[] = {0.0, 0.5, 1.5, 2.5, 3.5, 4.5, 5.0};
const double kXZ[][2] = {{0.0, 0.0}, {0.075, 0.0}, {-0.046, -0.088}, {0.0, 0.054},
                         {0.046, -0.088}, {-0.075, 0.0}, {0.0, 0.0}};

TEST(BmarmStar, PassesTheStarMWaypointsAtRest) {
  const QuinticSpline star = bmarmStar();
  EXPECT_EQ(star.dim(), 3);
  EXPECT_DOUBLE_EQ(star.duration(), 5.0);
  ASSERT_EQ(star.waypointCount(), 7);
  for (int j = 0; j < 7; ++j) {
    EXPECT_NEAR(star.times()[j], kTimes[j], 1e-15);
    const auto s = sample(star, kTimes[j]);
    EXPECT_LT((s.x - Eigen::Vector3d(kXZ[j][0], 0.5953, kXZ[j][1])).norm(), 1e-15) << "waypoint " << j;
    EXPECT_LT(s.xd.norm(), 1e-15);
    EXPECT_LT(s.xdd.norm(), 1e-12);
  }
}

TEST(BmarmStar, StaysInTheXzPlaneAtY05953WithFiniteDifferenceDerivatives) {
  const QuinticSpline star = bmarmStar();
  for (int i = 0; i <= 1000; ++i) {
    const auto s = sample(star, 5.0 * i / 1000);
    EXPECT_EQ(s.x(1), 0.5953);
    EXPECT_EQ(s.xd(1), 0.0);
  }
  std::mt19937 rng(41);
  test::expectDerivativesMatchFiniteDifferences(star, test::randomTimesAwayFrom(rng, 5.0, 300, star.times()), "bmarmStar");
}

// Independent check of the constants against the reference model file, when it is present.
TEST(BmarmStar, MatchesTheReferenceModelFile) {
  const std::filesystem::path file =
      std::filesystem::path(TRISPACE_SOURCE_DIR) / "../shared/reference-models/caspr/BMArm/BMArm_trajectories.xml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "reference model not found at " << file << "; skipping";
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  const auto begin = xml.find("id=\"star_m\"");
  ASSERT_NE(begin, std::string::npos) << "no star_m trajectory in " << file;
  const std::string block = xml.substr(begin, xml.find("</quintic_spline_trajectory>", begin) - begin);
  ASSERT_NE(block.find("time_definition=\"relative\""), std::string::npos);
  const std::regex point(R"re(<point(?:\s+time="([^"]*)")?\s*>\s*<y>([^<]*)</y>\s*<y_dot>([^<]*)</y_dot>\s*<y_ddot>([^<]*)</y_ddot>)re");
  const QuinticSpline star = bmarmStar();
  int j = 0;
  double t = 0.0;
  for (auto it = std::sregex_iterator(block.begin(), block.end(), point); it != std::sregex_iterator(); ++it, ++j) {
    ASSERT_LT(j, star.waypointCount());
    if ((*it)[1].matched) t += std::stod((*it)[1].str());
    EXPECT_NEAR(star.times()[j], t, 1e-12) << "point " << j;
    std::istringstream y((*it)[2].str()), yd((*it)[3].str()), ydd((*it)[4].str());
    for (int i = 0; i < 3; ++i) {
      double value = 0.0, rate = 0.0, acc = 0.0;
      y >> value;
      yd >> rate;
      ydd >> acc;
      EXPECT_EQ(star.positions()(i, j), value) << "point " << j << " axis " << i;
      EXPECT_EQ(star.velocities()(i, j), rate);
      EXPECT_EQ(star.accelerations()(i, j), acc);
    }
  }
  EXPECT_EQ(j, star.waypointCount());
}

}  // namespace
}  // namespace trispace
