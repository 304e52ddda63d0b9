#pragma once
// SIGINT and SIGTERM as a stop request for the commands that run on the wall clock (run,
// virtual-robot): while a StopOnSignals lives, either signal stores its number in one flag that
// the loop polls, and the loop stops the clean way (log flushed, summary written). Its
// destruction restores the default handlers.
#include <atomic>
#include <csignal>

namespace trispace::cli {

inline std::atomic<int>& stopSignal() {
  static std::atomic<int> signal{0};
  return signal;
}

extern "C" inline void trispaceOnStopSignal(int signal) { stopSignal().store(signal); }

class StopOnSignals {
 public:
  StopOnSignals() {
    std::signal(SIGINT, trispaceOnStopSignal);
    std::signal(SIGTERM, trispaceOnStopSignal);
  }
  ~StopOnSignals() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;
};

// The shell's exit code for a stop by SIGINT (130) or SIGTERM (143); `otherwise` without one.
inline int stopExitCode(int otherwise) {
  const int s = stopSignal().load();
  return s == SIGINT ? 130 : s == SIGTERM ? 143 : otherwise;
}

}  // namespace trispace::cli
