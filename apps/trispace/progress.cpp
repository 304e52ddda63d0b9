#include "progress.hpp"

#include <pthread.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace trispace::cli {

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(double done, double total, const std::string& extra) {
  if (!enabled_ || total <= 0) return;
  const int percent = static_cast<int>(std::floor(100.0 * done / total));
  // Off a terminal, print every 10 %; on one, redraw at every percent.
  if (percent == lastPercent_ || (!tty_ && percent / 10 == lastPercent_ / 10 && lastPercent_ >= 0)) return;
  lastPercent_ = percent;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double left = done > 0 ? elapsed * (total - done) / done : 0.0;
  const int width = 30, filled = std::min(width, percent * width / 100);
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(width, '.');
  std::fprintf(stderr, "%s%s [%s] %3d%%  %.0f s left%s%s%s", tty_ ? "\r" : "", label_.c_str(), bar.c_str(), percent,
               left, extra.empty() ? "" : "  ", extra.c_str(), tty_ ? "   " : "\n");
  std::fflush(stderr);
}

ProgressThread::ProgressThread(ProgressBar& bar, const std::atomic<int>& done, int total)
    : bar_(bar), done_(done), total_(total) {
  thread_ = std::thread([this] {
    // Not the real-time class the creating thread may have: drawing must never compete with the loop.
    sched_param normal{};
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
    while (!stop_.load()) {
      bar_.update(done_.load(std::memory_order_relaxed), total_);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
}

ProgressThread::~ProgressThread() {
  stop_ = true;
  thread_.join();
  bar_.update(done_.load(), total_);
  bar_.finish();
}

void ProgressBar::finish() {
  if (enabled_ && tty_ && lastPercent_ >= 0) std::fprintf(stderr, "\n");
}

}  // namespace trispace::cli
