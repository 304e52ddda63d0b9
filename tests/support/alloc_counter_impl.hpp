#pragma once
// The allocation counter of alloc_counter.hpp. Include in exactly one .cpp of a test binary.
//
// It interposes the C allocator (malloc and friends, forwarding to glibc's own __libc_*
// functions), so it sees every heap allocation: operator new (which calls malloc) as well as
// Eigen's aligned allocations, which bypass operator new. Under AddressSanitizer, which owns the
// allocator, it counts through the sanitizer's allocation hook instead.
#include <cerrno>
#include <cstddef>

#include "support/alloc_counter.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define TRISPACE_ALLOC_COUNTER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TRISPACE_ALLOC_COUNTER_ASAN 1
#endif
#endif

#ifdef TRISPACE_ALLOC_COUNTER_ASAN
// The sanitizer runtime's hook (declared here: GCC ships no sanitizer headers).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*mallocHook)(const volatile void*, std::size_t),
                                                         void (*freeHook)(const volatile void*));

namespace trispace::test {
namespace {
std::atomic<std::size_t> g_allocations{0};
thread_local std::size_t t_allocations = 0;  // trivial: static TLS, no allocation of its own
void countAllocation(const volatile void*, std::size_t) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++t_allocations;
}
void ignoreFree(const volatile void*) {}
[[maybe_unused]] const int g_hooksInstalled = __sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree);
}  // namespace
std::size_t allocationCount() { return g_allocations.load(std::memory_order_relaxed); }
std::size_t threadAllocationCount() { return t_allocations; }
}  // namespace trispace::test

#else

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace trispace::test {
namespace {
std::atomic<std::size_t> g_allocations{0};
}
// Trivial: static TLS of the executable, which needs no allocation of its own.
thread_local std::size_t t_allocations = 0;
std::size_t allocationCount() { return g_allocations.load(std::memory_order_relaxed); }
std::size_t threadAllocationCount() { return t_allocations; }
}  // namespace trispace::test

extern "C" {
void* malloc(std::size_t size) {
  trispace::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++trispace::test::t_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  trispace::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++trispace::test::t_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  trispace::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++trispace::test::t_allocations;
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  trispace::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++trispace::test::t_allocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) { return memalign(alignment, size); }
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  void* p = memalign(alignment, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}
#endif
