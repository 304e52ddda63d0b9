#include "trispace/trajectory/paper.hpp"

namespace trispace {

QuinticSpline bmarmStar() {
  constexpr double y = 0.5953;  // m, the star's plane
  Eigen::MatrixXd points(3, 7);
  points << 0.0, 0.075, -0.046, 0.0, 0.046, -0.075, 0.0,  //
      y, y, y, y, y, y, y,                                //
      0.0, 0.0, -0.088, 0.054, -0.088, 0.0, 0.0;
  return QuinticSpline::fromSegmentDurations({0.5, 1.0, 1.0, 1.0, 1.0, 0.5}, points);
}

}  // namespace trispace
