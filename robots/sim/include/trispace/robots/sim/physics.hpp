#pragma once
// The pieces that make the simulated robot behave like hardware (RobotPlant, sim_robot.hpp; the
// experiment's `robot:` section, docs/experiment-format.md): the robot's true model against the
// controller's, elastic cables driven by winches with routing friction, and delay lines for
// latency. Allocation-free after construction.

#include <algorithm>
#include <cmath>
#include <vector>

#include "trispace/model/data.hpp"
#include "trispace/online/robot.hpp"
#include "trispace/robots/sim/settings.hpp"
#include "trispace/sim/plant.hpp"

namespace trispace {

// The robot's true model: the controller's with the plant's inertial perturbation (plant:) and
// the robot's mismatch (robot.mismatch): masses and inertias scaled per link, centres of mass
// offset, attachment points offset by U(-a, a) per coordinate (drawn from mismatch.seed).
Model robotTruthModel(const Model& model, const PlantSettings& plant, const RobotMismatch& mismatch);

// Routing friction on a cable moving at v (m/s, positive when it lengthens), N: it opposes the
// motion, Fc tanh(v / eps) + b v, and is zero at rest.
inline double routingFriction(const RobotFriction& f, double v) {
  return f.coulomb * std::tanh(v / f.velocityEpsilon) + f.viscous * v;
}

// The load a drum feels from a cable of tension T (arm side) paid out at wdot: T itself, or with
// the routing friction between drum and attachment (friction.side drum) T - F(wdot), never below
// zero (a slack cable loads nothing).
inline double drumLoad(const RobotFriction& f, double T, double wdot) {
  if (f.side == FrictionSide::Arm || T <= 0.0) return T;
  return std::max(0.0, T - routingFriction(f, wdot));
}

// The winches as drives (robot.winch.drive, settings.hpp has the equations): per winch the drum
// angle theta, its rate and the velocity loop's integral. The drive loop's reference is the
// driver's interpolated length command, linear over each substep.
class WinchDrives {
 public:
  WinchDrives(const RobotDrive& drive, int cables);
  // At rest holding the unstretched lengths w (theta = 0 there), the integrals empty.
  void reset(const VecX& w) noexcept;
  // The paid-out lengths w = w0 - r theta and their rates for drum angles theta moving at omega.
  void lengths(const VecX& theta, const VecX& omega, VecX& w, VecX& wdot) const noexcept;
  // The drive loop's torque at the drum (limited) for the reference length wRef moving at
  // wRefRate; dz is the integral's rate (held while the limit acts in the error's direction).
  double torque(int i, double theta, double omega, double z, double wRef, double wRefRate, double& dz) const noexcept;
  // thetadd for torque tau against tension T.
  double acceleration(double tau, double T, double omega) const noexcept;
  const RobotDrive& settings() const { return d_; }
  VecX theta, omega, z;  // the state, per winch
  VecX tau;              // the motor torques at the drum at the state (after each step)
  VecX w0;               // lengths at theta = 0

 private:
  RobotDrive d_;
};

// The arm on elastic cables (robot.cables.stiffness > 0). Cable i has unstretched length w_i
// (set by its winch) and geometric length l_i(q) on the true model; its tension is
// T_i = max(0, k (l_i - w_i) + c (ldot_i - wdot_i)) (only when taut); with friction.side arm the
// routing friction of its motion ldot_i = L_i qdot adds to it at the arm, f_i = max(0, T_i + F(ldot_i))
// (side drum: f_i = T_i, the drum feels drumLoad); the arm moves by the true model's dynamics
// M qdd + C + G = -L^T f.
class ElasticCableArm {
 public:
  ElasticCableArm(const Model& truth, const RobotSettings& settings);
  // Needs updateDynamics at (q, qdot) in `data`; writes the cable tensions T and arm forces f.
  void forces(const Data& data, const VecX& qdot, const VecX& w, const VecX& wdot, VecX& T, VecX& f) const noexcept;
  // One RK4 step of length h with the winches moving at wdot from w (w advances with them).
  bool step(Data& data, VecX& q, VecX& qdot, const VecX& w, const VecX& wdot, double h) noexcept;
  // One RK4 step of length h of the arm and the drives together (the cables couple them): the
  // drives' reference lengths move from wRef at wRefRate. Writes the drives' torques at the end.
  bool step(Data& data, VecX& q, VecX& qdot, WinchDrives& drives, const VecX& wRef, const VecX& wRefRate,
            double h) noexcept;
  // The lowest RK4 rate (steps per second) that keeps the arm stable and accurate at q: h times
  // the fastest rate of the cables' stiffness and damping (friction's slope included) stays below
  // 1; with drives, also the drums' own rates (their loop, friction and the cable's stiffness on the drum).
  double stableRate(Data& data, const VecX& q) const;

 private:
  const Model& truth_;
  RobotSettings settings_;
  mutable VecX T_, f_, a_;
  Rk4Step rk4_;
  VecX ws_;
  // The drives' step: y = [q; qdot; theta; omega; z] and RK4's stages.
  VecX y_, y0_, k_[4], ys_, qs_, vs_, qdd_, wd_, wdotd_;
  void driven(Data& data, const WinchDrives& drives, const VecX& y, const VecX& wRef, const VecX& wRefRate, double t,
              VecX& dy) noexcept;
  // The arm's acceleration at (q, v) with the winches at w, moving at wdot.
  void acceleration(Data& data, const VecX& q, const VecX& v, const VecX& w, const VecX& wdot, VecX& qdd) noexcept;
};

// The load cells' integrating converter (robot.sensors.load_cells.average): two cascaded moving
// averages of `length` physics steps over the tension's per-step means, a sinc^2 filter. Its
// reading is the tension under a triangular window of two averaging lengths, centred one length
// back: the same window (a hat of half-width Ts) under which the second difference of q sampled
// every Ts is the mean of qdd, so identification pairs the two exactly (docs/calibration.md,
// "Where the bias came from"). An instantaneous sample would alias the arm's command-rate ripple.
class LoadCellFilter {
 public:
  LoadCellFilter(int cables, int length);
  void reset(const VecX& value) noexcept;  // as if the tension had been `value` for ever
  void push(const VecX& stepMean) noexcept;  // one physics step's mean tension
  const VecX& output() const { return out_; }

 private:
  MatX first_, second_;  // ring buffers, cables x length
  VecX sum1_, sum2_, mean1_, out_;
  int head_ = 0;
};

// A fixed-capacity delay line: items pushed at time t are released at t + delay. release(now)
// gives the newest item due by now (older due items are passed over, as a robot acts on the
// newest command it has). When full, the oldest item is dropped.
template <class T>
class DelayLine {
 public:
  DelayLine(double delay, int capacity, const T& prototype)
      : delay_(delay), items_(static_cast<size_t>(std::max(capacity, 1)), prototype),
        times_(items_.size(), 0.0) {}
  void clear() noexcept { head_ = count_ = 0; }
  void push(Seconds t, const T& item) noexcept {
    if (count_ == items_.size()) {
      head_ = (head_ + 1) % items_.size();
      --count_;
    }
    const size_t slot = (head_ + count_) % items_.size();
    items_[slot] = item;
    times_[slot] = t;
    ++count_;
  }
  // The newest item due by now (nullptr if none); it and the older ones leave the line. The
  // pointer is valid until the next push.
  const T* release(Seconds now) noexcept {
    const T* out = nullptr;
    while (count_ > 0 && times_[head_] + delay_ <= now + 1e-9) {
      out = &items_[head_];
      head_ = (head_ + 1) % items_.size();
      --count_;
    }
    return out;
  }
  double delay() const { return delay_; }

 private:
  double delay_;
  std::vector<T> items_;
  std::vector<Seconds> times_;
  size_t head_ = 0, count_ = 0;
};

}  // namespace trispace
