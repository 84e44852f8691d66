#include "app/progress_bar.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace valgus::app {

ProgressBar::ProgressBar(bool enabled, int fd, std::chrono::milliseconds delay)
    : enabled_(enabled && isatty(fd)), fd_(fd), delay_(delay), start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressBar::~ProgressBar() {
  if (drawn_) dprintf(fd_, "\r\033[K");  // leave the terminal as it was
}

std::function<void(double)> ProgressBar::callback() {
  if (!enabled_) return {};
  return [this](double fraction) { update(fraction); };
}

void ProgressBar::update(double fraction) {
  using namespace std::chrono;
  const auto now = steady_clock::now();
  const double elapsed = duration<double>(now - start_).count();
  if (elapsed < duration<double>(delay_).count() || (drawn_ && now - last_ < milliseconds(100))) return;
  last_ = now;
  drawn_ = true;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  const double left = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
  dprintf(fd_, "\r[%s%s] %3d%%  %.0f s left \033[K", std::string(filled, '#').c_str(),
          std::string(kWidth - filled, '.').c_str(), static_cast<int>(fraction * 100), left);
}

}  // namespace valgus::app
