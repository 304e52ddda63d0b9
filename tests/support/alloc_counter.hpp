#pragma once
// Counting heap allocations in a test binary. Exactly one .cpp of the binary includes
// "support/alloc_counter_impl.hpp", which replaces the global operator new.
#include <atomic>
#include <cstddef>

namespace trispace::test {

std::size_t allocationCount();
// The allocations made by the calling thread alone.
std::size_t threadAllocationCount();

// Counts the allocations made while it is alive.
class AllocationScope {
 public:
  AllocationScope() : start_(allocationCount()) {}
  std::size_t count() const { return allocationCount() - start_; }

 private:
  std::size_t start_;
};

}  // namespace trispace::test
