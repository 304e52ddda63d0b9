// solve allocates no heap memory. Eigen allocates with malloc, not operator new, so the C
// allocation functions themselves are replaced in this test binary (glibc: the executable's
// definitions interpose on libc's, and forward to glibc's __libc_* entry points); operator new
// goes through malloc too. Every allocation of the process is counted.

#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstddef>

#include "qp_test_support.hpp"

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);
}

namespace {
std::atomic<long> gAllocations{0};
}  // namespace

extern "C" {
void* malloc(size_t size) {
  ++gAllocations;
  return __libc_malloc(size);
}
void* calloc(size_t n, size_t size) {
  ++gAllocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t size) {
  ++gAllocations;
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
void* memalign(size_t alignment, size_t size) {
  ++gAllocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(size_t alignment, size_t size) {
  ++gAllocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, size_t alignment, size_t size) {
  ++gAllocations;
  void* p = __libc_memalign(alignment, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}

namespace trispace::qp::test {
namespace {

TEST(qpAlloc, CounterSeesAllocations) {
  // The check below would pass vacuously if the replacement were not in effect.
  long before = gAllocations;
  Eigen::VectorXd v(100);
  v.setZero();
  EXPECT_GT(gAllocations - before, 0);
  before = gAllocations;
  auto* i = new int(3);
  EXPECT_GT(gAllocations - before, 0);
  delete i;
}

TEST(qpAlloc, SolveAllocatesNothing) {
  const ControllerShape& shape = kSpiderArm;
  ControllerSequence seq(shape, 1);
  Solver solver(shape.nv(), shape.n, shape.ninMax);
  Problem p = makeControllerProblem(shape);
  Result r = solver.makeResult();
  // Every path of solve, prepared in advance (filling problems allocates: Eigen temporaries).
  std::vector<Problem> problems;
  for (int k = 0; k < 300; ++k) {
    seq.fill(k * 37, p);
    problems.push_back(p);
  }
  Problem changedH = problems[5];
  changedH.H.diagonal() *= 1.5;
  Problem infeasible = problems[7];
  infeasible.lb[shape.n] = 100;  // above its upper bound
  Problem invalid = problems[9];
  invalid.c[0] = std::numeric_limits<double>::quiet_NaN();
  Problem semidefinite = problems[11];
  semidefinite.H(0, 0) = 0;
  Problem contradictory = problems[13];
  contradictory.Ain.row(0).setZero();
  contradictory.Ain(0, shape.n) = -1;  // a_0 >= 70, above its upper bound 60
  contradictory.bin[0] = -70;
  contradictory.nin = 1;
  // A dense H (the general, non-diagonal paths), and a warm start whose bound a new equality
  // depends on (the equalities-first rebuild).
  Rng rng(8);
  Problem dense = problems[15];
  dense.H.bottomRightCorner(shape.nv() - shape.n, shape.nv() - shape.n) =
      randomHessian(rng, shape.nv() - shape.n, 1e6, false);
  Problem dependent = problems[0];
  dependent.Aeq.row(0).setZero();
  dependent.Aeq(0, shape.n) = 1;  // a_0 = 1: on its lower bound, active in problems[0]'s solution
  dependent.beq[0] = 1;
  Settings few;
  few.maxIterations = 1;
  Solver limited(shape.nv(), shape.n, shape.ninMax, few);
  Result wrong(1, 1, 1);

  const long before = gAllocations;
  int statuses[4] = {0, 0, 0, 0};
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t k = 0; k < problems.size(); ++k) {
      ++statuses[int(solver.solve(problems[k], r, k % 3 != 0))];
      ++statuses[int(limited.solve(problems[k], r, false))];
    }
    for (const Problem* q : {&changedH, &infeasible, &invalid, &semidefinite, &contradictory,
                             &dense, &dense, &problems[0], &dependent, &problems[0]})
      ++statuses[int(solver.solve(*q, r, true))];
    solver.solve(problems[0], wrong, true);
  }
  EXPECT_EQ(gAllocations - before, 0);
  for (int s = 0; s < 4; ++s) EXPECT_GT(statuses[s], 0) << statusName(Status(s)) << " never reached";
}

}  // namespace
}  // namespace trispace::qp::test
