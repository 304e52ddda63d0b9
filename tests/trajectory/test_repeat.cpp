#include <gtest/gtest.h>

#include <memory>

#include "trispace/base/errors.hpp"
#include "trispace/trajectory/paper.hpp"
#include "trispace/trajectory/shapes.hpp"

namespace trispace {
namespace {

TEST(RepeatedTrajectory, RunsTheInnerTrajectoryBackToBack) {
  auto star = std::make_shared<QuinticSpline>(bmarmStar());
  RepeatedTrajectory three(star, 3);
  EXPECT_DOUBLE_EQ(three.duration(), 3 * star->duration());
  Eigen::VectorXd a(3), ad(3), add(3), b(3), bd(3), bdd(3);
  for (double t = 0.0; t < 5.0; t += 0.0371) {
    star->evaluate(t, a, ad, add);
    for (int lap = 0; lap < 3; ++lap) {
      three.evaluate(t + lap * 5.0, b, bd, bdd);
      EXPECT_LT((a - b).norm(), 1e-12);
      EXPECT_LT((ad - bd).norm(), 1e-9);
      EXPECT_LT((add - bdd).norm(), 1e-9);
    }
  }
  // Holds the end after the last repetition.
  three.evaluate(100.0, b, bd, bdd);
  star->evaluate(5.0, a, ad, add);
  EXPECT_LT((a - b).norm(), 1e-12);
  EXPECT_EQ(bd.norm(), 0.0);
}

TEST(RepeatedTrajectory, RejectsOpenTrajectories) {
  SphericalHelixParams p;  // from pole to pole: does not return to its start
  EXPECT_THROW(RepeatedTrajectory(std::make_shared<SphericalHelix>(p), 2), ConfigError);
  EXPECT_THROW(RepeatedTrajectory(std::make_shared<QuinticSpline>(bmarmStar()), 0), ConfigError);
}

}  // namespace
}  // namespace trispace
