#include "trispace/online/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>

namespace trispace {

Seconds monotonicNow() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void sleepUntil(Seconds t) noexcept {
  if (!std::isfinite(t)) return;
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(std::floor(t));
  ts.tv_nsec = static_cast<long>((t - std::floor(t)) * 1e9);
  if (ts.tv_nsec >= 1000000000L) {
    ts.tv_sec += 1;
    ts.tv_nsec -= 1000000000L;
  }
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

RealtimeStatus enterRealtime(bool lockMemory, bool realtimeScheduling, int priority) {
  RealtimeStatus status;
  if (lockMemory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      status.memoryLocked = true;
    } else {
      status.detail += std::string("mlockall: ") + std::strerror(errno) + "; ";
    }
  }
  if (realtimeScheduling) {
    sched_param param{};
    param.sched_priority = priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (rc == 0) {
      status.realtimeScheduling = true;
    } else {
      status.detail += std::string("SCHED_FIFO: ") + std::strerror(rc) + "; ";
    }
  }
  if (!status.detail.empty()) status.detail.resize(status.detail.size() - 2);
  return status;
}

void leaveRealtime(const RealtimeStatus& status) {
  if (status.realtimeScheduling) {
    sched_param param{};
    param.sched_priority = 0;
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
  }
  if (status.memoryLocked) munlockall();
}

long residentMemoryKb() {
  // open/read rather than stdio: called from the control loop, it must not allocate.
  const int fd = ::open("/proc/self/statm", O_RDONLY);
  if (fd < 0) return 0;
  char text[128];
  const ssize_t got = ::read(fd, text, sizeof(text) - 1);
  ::close(fd);
  if (got <= 0) return 0;
  text[got] = '\0';
  char* end = nullptr;
  std::strtol(text, &end, 10);                   // total size
  const long resident = std::strtol(end, nullptr, 10);
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

}  // namespace trispace
