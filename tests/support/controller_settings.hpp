#pragma once
// Controller settings the control tests share: the paper's gains for the 6-dof robots and the hard
// avoidance rows (manipulability and joint limits) that exercise the QP's inequality constraints.
#include "trispace/control/controller.hpp"

namespace trispace::test {

// Default settings, with the gains of the paper's 6-dof study when the robot has r = 6.
inline ControllerSettings paperGains(const Model& model) {
  ControllerSettings s;
  if (model.r == 6) {
    s.kp = (VecX(6) << 40, 40, 40, 5, 5, 5).finished();
    s.kd = (VecX(6) << 12.6, 12.6, 12.6, 4.5, 4.5, 4.5).finished();
  }
  return s;
}

// Loss-of-manipulability and joint-limit avoidance on, both as hard rows, k1 = 10.
inline void enableHardAvoidance(ControllerSettings& s) {
  s.manipulability.common.enabled = true;
  s.manipulability.common.hard = true;
  s.manipulability.common.k1 = 10;
  s.jointLimits.common.enabled = true;
  s.jointLimits.common.hard = true;
  s.jointLimits.common.k1 = 10;
}

}  // namespace trispace::test
