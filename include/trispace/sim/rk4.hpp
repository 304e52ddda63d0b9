#pragma once
// One classical Runge-Kutta (RK4) step of a mechanical system
//   q' = qdot,   qdot' = acceleration(c, q, qdot),
// where c in {0, 1/2, 1} is the stage's time as a fraction of the step (for inputs that move
// within it, as the virtual robot's winches do). Shared by the simulated plant (sim/plant.cpp)
// and the virtual robot's elastic-cable arm (online/hardware.cpp). Allocation-free after
// construction.

#include "trispace/model/model.hpp"

namespace trispace {

class Rk4Step {
 public:
  explicit Rk4Step(int n) : k1v_(n), k2v_(n), k3v_(n), k4v_(n), k2q_(n), k3q_(n), qs_(n), vs_(n) {}

  // acceleration(double c, const VecX& q, const VecX& qdot, VecX& qdd) must not allocate or throw.
  // Advances (q, qdot) by h in place; returns false if the state became non-finite.
  template <class Acceleration>
  bool operator()(VecX& q, VecX& qdot, double h, Acceleration&& acceleration) noexcept {
    acceleration(0.0, q, qdot, k1v_);
    qs_ = q + 0.5 * h * qdot;
    vs_ = qdot + 0.5 * h * k1v_;
    k2q_ = vs_;
    acceleration(0.5, qs_, vs_, k2v_);
    qs_ = q + 0.5 * h * k2q_;
    vs_ = qdot + 0.5 * h * k2v_;
    k3q_ = vs_;
    acceleration(0.5, qs_, vs_, k3v_);
    qs_ = q + h * k3q_;
    vs_ = qdot + h * k3v_;
    acceleration(1.0, qs_, vs_, k4v_);
    q += (h / 6.0) * (qdot + 2.0 * k2q_ + 2.0 * k3q_ + vs_);  // vs_: the fourth stage's velocity
    qdot += (h / 6.0) * (k1v_ + 2.0 * k2v_ + 2.0 * k3v_ + k4v_);
    return q.allFinite() && qdot.allFinite();
  }

 private:
  VecX k1v_, k2v_, k3v_, k4v_, k2q_, k3q_, qs_, vs_;  // k_iq: stage i's velocity
};

}  // namespace trispace
