#pragma once
// Progress of a long render on stderr: a bar with the fraction done and the
// time left, shown only when stderr is a terminal, from one second after
// the start (a quick render prints nothing), redrawn at most 10 times a
// second, and cleared when the render ends.
#include <chrono>
#include <functional>

namespace valgus::app {

class ProgressBar {
 public:
  // fd: where to draw (stderr; tests give a pseudo-terminal or a pipe);
  // delay: how long a render must have run before the bar shows.
  explicit ProgressBar(bool enabled, int fd = 2, std::chrono::milliseconds delay = std::chrono::seconds(1));
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // A callback for TraceOptions::progress (empty when disabled).
  std::function<void(double)> callback();

 private:
  void update(double fraction);

  bool enabled_;
  int fd_;
  std::chrono::milliseconds delay_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace valgus::app
