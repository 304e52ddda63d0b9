// Counts the heap allocations of a real process's main thread between its absolute sleeps, for
// the tests that hold the paced control loop to its promise (tests/online/test_loop_syscalls.py,
// tests/ros/test_ros_loop_thread.py). Loaded with LD_PRELOAD into `trispace run --realtime`:
//
// - malloc and friends are interposed (forwarding to glibc's own __libc_* functions) and counted
//   per thread;
// - clock_nanosleep is interposed: at each absolute sleep (TIMER_ABSTIME, as the loop waits for
//   its next period) of the main thread it notes the deadline and the main thread's allocation
//   count so far;
// - at exit it writes one line per such sleep, "deadline_ns allocations", to the file named by
//   TRISPACE_ALLOC_REPORT.
//
// The test finds the loop's periods among the sleeps (deadlines a whole number of periods apart)
// and checks that the count does not move between them. Nothing here makes a system call on the
// counted thread: the main thread is recognised by pthread_self, noted when the library loads.
// Not for AddressSanitizer builds, which own the allocator (the tests skip it there).
#include <dlfcn.h>
#include <pthread.h>
#include <time.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstdlib>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

namespace {

// Initial-exec: a preloaded library's TLS is static, so reading it allocates nothing.
__thread std::size_t t_allocations __attribute__((tls_model("initial-exec"))) = 0;

constexpr int kMaxSleeps = 1 << 20;
struct Sleep {
  long long deadlineNs;
  std::size_t allocations;
};
Sleep* g_sleeps = nullptr;  // kMaxSleeps entries, allocated when the library loads
std::atomic<int> g_count{0};
pthread_t g_main;
using ClockNanosleep = int (*)(clockid_t, int, const struct timespec*, struct timespec*);
ClockNanosleep g_real = nullptr;

__attribute__((constructor)) void start() {
  g_main = pthread_self();
  g_real = reinterpret_cast<ClockNanosleep>(dlsym(RTLD_NEXT, "clock_nanosleep"));
  g_sleeps = static_cast<Sleep*>(__libc_calloc(kMaxSleeps, sizeof(Sleep)));
}

__attribute__((destructor)) void report() {
  const char* path = std::getenv("TRISPACE_ALLOC_REPORT");
  if (!path || !g_sleeps) return;
  FILE* out = std::fopen(path, "w");
  if (!out) return;
  const int n = g_count.load();
  for (int i = 0; i < n && i < kMaxSleeps; ++i)
    std::fprintf(out, "%lld %zu\n", g_sleeps[i].deadlineNs, g_sleeps[i].allocations);
  std::fclose(out);
}

}  // namespace

extern "C" {

void* malloc(std::size_t size) {
  ++t_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  ++t_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  ++t_allocations;
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  ++t_allocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++t_allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  ++t_allocations;
  void* p = __libc_memalign(alignment, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}

int clock_nanosleep(clockid_t clock, int flags, const struct timespec* request, struct timespec* remain) {
  if ((flags & TIMER_ABSTIME) && g_sleeps && pthread_equal(pthread_self(), g_main)) {
    const int i = g_count.fetch_add(1);
    if (i < kMaxSleeps)
      g_sleeps[i] = {static_cast<long long>(request->tv_sec) * 1000000000LL + request->tv_nsec, t_allocations};
  }
  if (!g_real) return ENOSYS;
  return g_real(clock, flags, request, remain);
}

}  // extern "C"
