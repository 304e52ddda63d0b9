// The controller control.type names: the tri-space one or a computed-torque baseline.
#include "trispace/control/computed_torque.hpp"

namespace trispace {

const char* controllerTypeName(ControllerType type) {
  switch (type) {
    case ControllerType::TriSpace: return "tri_space";
    case ControllerType::ComputedTorqueJoint: return "computed_torque_joint";
    case ControllerType::ComputedTorqueOperational: return "computed_torque_operational";
  }
  return "unknown";
}

bool parseControllerType(const std::string& name, ControllerType& type) {
  for (ControllerType t : {ControllerType::TriSpace, ControllerType::ComputedTorqueJoint,
                           ControllerType::ComputedTorqueOperational})
    if (name == controllerTypeName(t)) {
      type = t;
      return true;
    }
  return false;
}

std::unique_ptr<Controller> makeController(const Model& model, const ControllerSettings& settings) {
  if (settings.type == ControllerType::TriSpace) return std::make_unique<ReactiveController>(model, settings);
  return std::make_unique<ComputedTorqueController>(model, settings);
}

}  // namespace trispace
