#pragma once
// A one-line progress bar on stderr (redrawn in place on a terminal, a few lines otherwise).
#include <atomic>
#include <chrono>
#include <string>
#include <thread>

namespace trispace::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label, bool enabled = true);
  // done of total; extra: a short text after the bar (for example "best P 0.93").
  void update(double done, double total, const std::string& extra = "");
  void finish();

 private:
  std::string label_;
  bool enabled_, tty_;
  int lastPercent_ = -1;
  std::chrono::steady_clock::time_point start_;
};

// Shows a count that another thread advances (the control loop stores its periods in `done` and
// does nothing else for progress): polled ten times a second on a thread of its own, at normal
// priority, until destroyed, when it shows the last count.
class ProgressThread {
 public:
  ProgressThread(ProgressBar& bar, const std::atomic<int>& done, int total);
  ~ProgressThread();
  ProgressThread(const ProgressThread&) = delete;
  ProgressThread& operator=(const ProgressThread&) = delete;

 private:
  ProgressBar& bar_;
  const std::atomic<int>& done_;
  int total_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace trispace::cli
