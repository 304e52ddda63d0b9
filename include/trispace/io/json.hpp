#pragma once
// Eigen <-> JSON: vectors as lists, matrices as lists of rows (what other tools script against).
// Non-finite numbers become null, since JSON has no NaN or infinity.

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>

namespace trispace {

inline nlohmann::json toJson(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

template <typename Derived>
nlohmann::json toJson(const Eigen::MatrixBase<Derived>& m) {
  nlohmann::json out = nlohmann::json::array();
  if (m.cols() == 1) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) out.push_back(toJson(static_cast<double>(m(i, 0))));
    return out;
  }
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(toJson(static_cast<double>(m(i, j))));
    out.push_back(row);
  }
  return out;
}

}  // namespace trispace
