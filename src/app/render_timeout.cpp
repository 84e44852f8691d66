#include "app/render_timeout.h"

#include <chrono>
#include <cstdio>
#include <unistd.h>

namespace valgus::app {

RenderTimeout::RenderTimeout(double seconds) {
  if (!(seconds > 0)) return;
  watchdog_ = std::thread([this, seconds] {
    std::unique_lock lock(mutex_);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    if (wake_.wait_until(lock, deadline, [this] { return state_ != running; })) return;
    // Still loading or rendering: nothing is on disk yet. The lock stays
    // held, so start_writing() cannot begin a write we would cut short.
    std::fprintf(stderr, "valgus: stopped after --timeout %g s; no image written\n", seconds);
    std::fflush(stderr);
    _exit(kTimeoutExitCode);  // no destructors: other threads are mid-render
  });
}

void RenderTimeout::start_writing() {
  std::lock_guard lock(mutex_);
  state_ = writing;
  wake_.notify_all();
}

RenderTimeout::~RenderTimeout() {
  {
    std::lock_guard lock(mutex_);
    state_ = done;
    wake_.notify_all();
  }
  if (watchdog_.joinable()) watchdog_.join();
}

}  // namespace valgus::app
