#pragma once
// A one-line progress bar on stderr (redrawn in place on a terminal, a few lines otherwise).
#include <chrono>
#include <string>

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

}  // namespace trispace::cli
