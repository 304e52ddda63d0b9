#include "trispace/model/data.hpp"

namespace trispace {

Data::Data(const Model& model)
    : q(VecX::Zero(model.n)),
      qdot(VecX::Zero(model.n)),
      R(model.numLinks(), Mat3::Identity()),
      o(model.numLinks(), Vec3::Zero()),
      V(model.numLinks(), Vec6::Zero()),
      Abias(model.numLinks(), Vec6::Zero()),
      Iworld(model.numLinks(), Mat6::Zero()),
      Icomp(model.numLinks(), Mat6::Zero()),
      S(Matrix6X::Zero(6, model.n)),
      l(VecX::Zero(model.m)),
      L(MatX::Zero(model.m, model.n)),
      x(VecX::Zero(model.r)),
      J(MatX::Zero(model.r, model.n)),
      Jdot_qdot(VecX::Zero(model.r)),
      Jtask(MatX::Zero(model.r, model.n)),
      Jtaskdot_qdot(VecX::Zero(model.r)),
      M(MatX::Zero(model.n, model.n)),
      C(VecX::Zero(model.n)),
      G(VecX::Zero(model.n)),
      A(MatX::Zero(model.n, model.p)),
      B(MatX::Zero(model.n, model.m + model.p)),
      Mllt(model.n),
      tau(VecX::Zero(model.n)),
      force(model.numLinks(), Vec6::Zero()),
      accel(model.numLinks(), Vec6::Zero()),
      rhs(VecX::Zero(model.n)) {
  cableFirstAttachment.reserve(model.m + 1);
  int count = 0;
  for (const auto& cable : model.cables) {
    cableFirstAttachment.push_back(count);
    count += static_cast<int>(cable.attachments.size());
  }
  cableFirstAttachment.push_back(count);
  attachmentWorld.assign(count, Vec3::Zero());
  for (int j = 0; j < model.p; ++j) A(model.activeDofs[j], j) = 1.0;
}

}  // namespace trispace
