// The learning pool (runInParallel, which Evaluator runs its evaluations on): an exception thrown
// by an evaluation inside a worker thread becomes a trispace::Error naming that evaluation, not
// std::terminate (which would end this test program), whatever was thrown, and the process goes on
// to the next batch.
#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>

#include "trispace/learning/learning.hpp"

namespace trispace {
namespace {

// Runs 40 evaluations on `workers` threads, evaluation 17 throwing `thrown`; returns the error
// message (empty when nothing came out as a trispace::Error).
template <class Thrown>
std::string messageWhenEvaluation17Throws(size_t workers, const Thrown& thrown, std::atomic<int>& calls,
                                          std::thread::id& throwingThread) {
  try {
    runInParallel(
        40, workers,
        [&](size_t k, size_t worker) {
          EXPECT_LT(worker, workers);
          ++calls;
          if (k == 17) {
            throwingThread = std::this_thread::get_id();
            throw thrown;
          }
        },
        [](size_t k) { return "learning: evaluation " + std::to_string(k) + " (iteration 2)"; });
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(LearningPool, AnExceptionInAWorkerThreadBecomesAnErrorNamingTheEvaluation) {
  for (size_t workers : {size_t{1}, size_t{3}}) {
    std::atomic<int> calls{0};
    std::thread::id where;
    EXPECT_EQ(messageWhenEvaluation17Throws(workers, std::runtime_error("cable table corrupt"), calls, where),
              "learning: evaluation 17 (iteration 2) failed: cable table corrupt")
        << workers << " workers";
    // With several workers the evaluation ran on a thread of the pool, not on this one.
    if (workers > 1) EXPECT_NE(where, std::this_thread::get_id());
    // Every evaluation taken before 17 ran; alone, the pool started none after it.
    if (workers == 1) EXPECT_EQ(calls.load(), 18);
    else EXPECT_GE(calls.load(), 18);

    EXPECT_EQ(messageWhenEvaluation17Throws(workers, std::bad_alloc(), calls, where),
              "learning: evaluation 17 (iteration 2) failed: out of memory")
        << workers << " workers";
    EXPECT_EQ(messageWhenEvaluation17Throws(workers, 42, calls, where),
              "learning: evaluation 17 (iteration 2) failed: an exception that is not a std::exception")
        << workers << " workers";
  }
}

}  // namespace
}  // namespace trispace
