#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <vector>

#include "support/alloc_counter.hpp"
#include "trispace/trajectory/paper.hpp"
#include "trispace/trajectory/pose.hpp"
#include "trispace/trajectory/shapes.hpp"
#include "trispace/trajectory/spline.hpp"

namespace trispace {
namespace {

void* volatile sink = nullptr;  // keeps the compiler from eliding the probe allocations

// The counter itself must see allocations, or the tests below would pass vacuously.
TEST(AllocationCounter, SeesOperatorNewAndEigenAllocations) {
  std::size_t before = test::allocationCount();
  sink = ::operator new(64);
  ::operator delete(sink);
  EXPECT_GT(test::allocationCount(), before);
  before = test::allocationCount();
  {
    Eigen::VectorXd v = Eigen::VectorXd::Ones(100);
    sink = v.data();
  }
  EXPECT_GT(test::allocationCount(), before);
}

TEST(Trajectories, EvaluateAllocatesNothing) {
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(3, 3);
  e(2, 1) = 1.0;
  auto orientation = std::make_shared<QuinticSpline>(std::vector<double>{0.0, 1.0, 4.0}, e);
  std::vector<std::shared_ptr<const Trajectory>> all = {
      std::make_shared<QuinticSpline>(bmarmStar()),
      std::make_shared<Star>(StarParams{}),
      std::make_shared<Rectangle>(RectangleParams{}),
      std::make_shared<Toroidal>(ToroidalParams{}),
      std::make_shared<SphericalHelix>(SphericalHelixParams{}),
      std::make_shared<Rose>(RoseParams{}),
      std::make_shared<CylindricalSine>(CylindricalSineParams{}),
      std::make_shared<ConstantTrajectory>(Eigen::VectorXd::Ones(4), 2.0)};
  all.push_back(std::make_shared<PoseTrajectory>(all[5], Eigen::Vector3d(0.0, 0.0, -1.5708)));
  all.push_back(std::make_shared<PoseTrajectory>(all[1], orientation));

  for (const auto& traj : all) {
    Eigen::VectorXd x(traj->dim()), xd(traj->dim()), xdd(traj->dim());
    Eigen::MatrixXd log(traj->dim(), 3);  // columns of a matrix, as a runner's log would pass them
    const double T = traj->duration();
    const std::size_t before = test::allocationCount();
    for (int i = -10; i <= 1010; ++i) {
      traj->evaluate(T * i / 1000.0, x, xd, xdd);
      traj->evaluate(T * i / 1000.0, log.col(0), log.col(1), log.col(2));
    }
    traj->evaluate(std::numeric_limits<double>::quiet_NaN(), x, xd, xdd);
    const std::size_t after = test::allocationCount();
    EXPECT_EQ(after, before) << "dim " << traj->dim() << ", duration " << T;
  }
}

}  // namespace
}  // namespace trispace
