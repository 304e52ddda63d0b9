#pragma once
// Inside learning/: what its files share (the searches, the evaluator, the scoring).

#include <cstdint>

#include "trispace/learning/learning.hpp"

namespace trispace::detail {

// SplitMix64: well-mixed, reproducible seeds from (experiment seed, evaluation or iteration index).
inline std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// P of every evaluation under the final normalisers (so that the history is one function of
// theta), theta* and P*, P0 (the first evaluation of theta0), and the best P after each
// iteration (the evaluations made by the end of each).
void scoreAll(LearningResult& result, const Normalisers& normalisers, const LearningSettings& settings,
              const VecX& theta0, const std::vector<int>& evaluationsAfterIteration);

}  // namespace trispace::detail
