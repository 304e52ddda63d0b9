#pragma once
// Tension distributions: the actuation a = [f; tau] that produces an asked generalized force,
//
//   W a = w,   a_min <= a <= a_max,
//
// chosen among the infinitely many of a redundantly actuated robot. W is the actuation map: B =
// [-L^T A] (n x (m + p)) with w = M qdd + C + G for a computed-torque law, or any other map of m + p
// columns a caller forms. Every method works on the whole actuation, cables and joint motors
// together, with the model's bounds. The methods (docs/baselines.md has their references):
//
//   MinTwoNorm          min ||a||_2                          QP (qp::Solver), exact
//   MinOneNorm          min ||a||_1                          LP (LinearProgram), exact
//   MinInfinityNorm     min ||a||_inf                        LP (LinearProgram), exact
//   ClosedForm          a = a_m + W+ (w - W a_m)             Pott 2009: one pseudo-inverse
//   ImprovedClosedForm  the closed form, fixing the worst     Pott 2013: at most m + p - rank W
//                       violating entry at its bound and       pseudo-inverses
//                       solving again for the others
//   Puncture            the centroid of the feasible polygon  Mikelsons et al. 2008: robots with
//                       in the 2-dimensional null space of W  m + p = rank W + 2 only
//
// a_m = (a_min + a_max) / 2. The exact methods report Infeasible only when no actuation exists;
// the closed forms can miss a feasible actuation (OutOfBounds). Mixed units: the norms add N and
// N m alike (an HCDR's efforts count as much as its cable forces). Sized once from the model (or
// the sizes); solve() allocates nothing and never throws.

#include <memory>

#include "trispace/model/model.hpp"
#include "trispace/qp/linear_program.hpp"

namespace trispace {

enum class DistributionMethod { MinTwoNorm, MinOneNorm, MinInfinityNorm, ClosedForm, ImprovedClosedForm, Puncture };
const char* distributionMethodName(DistributionMethod method);  // "min_2_norm", ..., "puncture"
// False when `name` is none of the names above.
bool parseDistributionMethod(const std::string& name, DistributionMethod& method);

enum class DistributionStatus {
  Optimal,         // a meets W a = w and the bounds (and, for the exact methods, is optimal)
  Infeasible,      // no actuation within the bounds produces w (proved by the method)
  OutOfBounds,     // the closed forms: their answer leaves the bounds; a feasible one may exist
  RankDeficient,   // the closed forms and the puncture method need W of full row rank
  MaxIterations,   // the QP/LP solver's iteration limit
  InvalidInput,    // wrong sizes, NaN/inf in W or w
};
const char* distributionStatusName(DistributionStatus status);

class TensionDistribution {
 public:
  virtual ~TensionDistribution() = default;
  // a (m + p) gets the actuation; on anything but Optimal it holds the method's best attempt
  // (finite, but possibly out of bounds or missing w): callers keep their last good one.
  virtual DistributionStatus solve(const MatX& W, const VecX& w, VecX& a) noexcept = 0;
  // A new trajectory: forget warm starts.
  virtual void reset() noexcept {}
  virtual DistributionMethod method() const noexcept = 0;
  int rows() const { return rows_; }
  const VecX& aMin() const { return aMin_; }
  const VecX& aMax() const { return aMax_; }

 protected:
  // rows: the rows of W (n for B); aMin, aMax: the bounds of a, their size its columns.
  TensionDistribution(int rows, const VecX& aMin, const VecX& aMax);
  // Sizes and finiteness of (W, w, a).
  bool validInput(const MatX& W, const VecX& w, const VecX& a) const noexcept;

  int rows_, cols_;
  VecX aMin_, aMax_;
};

// The method for W of `rows` rows and actuation bounds aMin, aMax. Throws ConfigError when the
// method cannot serve these sizes (Puncture: cols != rows + 2).
std::unique_ptr<TensionDistribution> makeTensionDistribution(DistributionMethod method, int rows, const VecX& aMin,
                                                             const VecX& aMax);
// For the model's B: rows n, bounds [f_min; tau_min] .. [f_max; tau_max].
std::unique_ptr<TensionDistribution> makeTensionDistribution(DistributionMethod method, const Model& model);

}  // namespace trispace
