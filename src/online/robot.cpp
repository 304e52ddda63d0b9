#include "trispace/online/robot.hpp"

namespace trispace {

Feedback::Feedback(const Model& model)
    : lengths(VecX::Zero(model.m)),
      tensions(VecX::Constant(model.m, std::numeric_limits<double>::quiet_NaN())),
      active(VecX::Zero(model.p)),
      joints(VecX::Constant(model.n, std::numeric_limits<double>::quiet_NaN())),
      mocap(VecX::Constant(model.r, std::numeric_limits<double>::quiet_NaN())) {}

Command::Command(const Model& model)
    : lengths(VecX::Zero(model.m)),
      rates(VecX::Zero(model.m)),
      forces(VecX::Zero(model.m)),
      activePositions(VecX::Zero(model.p)),
      activeRates(VecX::Zero(model.p)),
      activeEfforts(VecX::Zero(model.p)),
      qEstimate(model.qInitial),
      xDesired(VecX::Zero(model.r)) {}

const char* sendStatusName(SendStatus status) {
  switch (status) {
    case SendStatus::Sent: return "sent";
    case SendStatus::Disconnected: return "disconnected";
    case SendStatus::NoReceiver: return "nobody takes the commands";
  }
  return "unknown";
}

std::vector<std::string> wireCableNames(const Model& model) {
  std::vector<std::string> names;
  for (const Cable& c : model.cables) names.push_back(c.name);
  return names;
}

std::vector<std::string> wireDofNames(const Model& model) {
  std::vector<std::string> names;
  for (int dof = 0; dof < model.n; ++dof) {
    const int link = model.dofLink[dof];
    const std::string& name = model.links[link].name;
    names.push_back(model.linkNumDofs[link] == 1 ? name
                                                 : name + "_" + std::to_string(dof - model.linkFirstDof[link] + 1));
  }
  return names;
}

std::vector<std::string> wireActiveJointNames(const Model& model) {
  const std::vector<std::string> dofs = wireDofNames(model);
  std::vector<std::string> names;
  for (int j = 0; j < model.p; ++j) names.push_back(dofs[static_cast<size_t>(model.activeDofs[j])]);
  return names;
}

std::string wireFramePrefix(const std::string& ns) {
  if (ns.empty() || ns == "/") return "";
  return ns.substr(ns.front() == '/' ? 1 : 0) + "/";
}

}  // namespace trispace
