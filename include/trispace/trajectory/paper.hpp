#pragma once
// References of the paper's experiments that are fixed data rather than parameters.

#include "trispace/trajectory/spline.hpp"

namespace trispace {

// The BMArm star of the paper's Fig. 4 (Table I rows 1-3): the reference model's `star_m`
// operational quintic spline, the tip position in the x-z plane at y = 0.5953 m. From the centre
// (0, 0.5953, 0) it visits the five star vertices (0.075, 0), (-0.046, -0.088), (0, 0.054),
// (0.046, -0.088), (-0.075, 0) (x, z in m) in pentagram order and returns to the centre; segment
// durations 0.5, 1, 1, 1, 1, 0.5 s (5 s in all); rest at every waypoint.
QuinticSpline bmarmStar();

}  // namespace trispace
