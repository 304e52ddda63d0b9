#pragma once
// Heap allocation counting for the no-allocation tests (allocation_counter.cpp replaces the
// global operator new, and on glibc malloc and friends, in the test_trajectory executable).

namespace trispace::test {

// Heap allocations made by this process so far: every form of operator new, and on glibc (without
// sanitizers) also malloc, calloc, realloc and the aligned forms, which Eigen's dynamic matrices
// use instead of operator new.
long long allocationCount() noexcept;

// Whether malloc is counted too (otherwise only operator new is).
bool countsMalloc() noexcept;

}  // namespace trispace::test
