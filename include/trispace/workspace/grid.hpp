#pragma once
// Grids of joint configurations for workspace analysis. A spec names axes, comma-separated:
//   q2=-1:1:11     dof 2 (1-based) from -1 to 1 in 11 samples (min:max:count; count 1 takes min)
//   q3=0.4         dof 3 fixed at 0.4
//   rest=5         every dof not named, over its joint limits, in 5 samples
//   x=-1:1:9       (single-body robots whose joint is the pose: T_XYZ, SPATIAL_EULER_XYZ, PLANAR_*)
//                  x, y, z, a, b, c name the body's own pose coordinates (the operational grid)
// Dofs not named stay at the base configuration (q_initial, or the experiment's initial state).
// Points are numbered with the last named axis varying fastest.

#include <cstdint>
#include <string>
#include <vector>

#include "trispace/model/model.hpp"

namespace trispace {

struct GridAxis {
  int dof = 0;  // 0-based
  std::string name;
  double min = 0, max = 0;
  int count = 1;
  double value(int i) const { return count == 1 ? min : min + (max - min) * i / (count - 1); }
};

struct Grid {
  VecX base;                   // the configuration of the dofs no axis moves
  std::vector<GridAxis> axes;  // in the order named
  std::uint64_t size() const;
  // The configuration of point `index` (0 <= index < size()); q is sized n. Allocation-free.
  void point(std::uint64_t index, Eigen::Ref<VecX> q) const noexcept;
};

// Largest grid accepted (points), so that a typo does not start a run of years.
constexpr std::uint64_t kMaxGridPoints = 10'000'000'000ull;

// Parses a spec (syntax above) for a model; base is the configuration of the unnamed dofs.
// Throws ConfigError naming the part of the spec at fault and what was expected.
Grid parseGrid(const Model& model, const std::string& spec, const VecX& base);

}  // namespace trispace
