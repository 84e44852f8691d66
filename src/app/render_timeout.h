#pragma once
// --timeout: a render that cannot finish in the user's budget stops cleanly.
// A watchdog thread ends the process when the time is up (loading and
// rendering are not interruptible from outside: assimp has no hook), unless
// the output has started to be written, which then finishes. Either the
// whole image appears or none, never a temporary file.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace valgus::app {

// Exit status of a render stopped by --timeout (docs/robustness.md); 1 and 2
// are bad input and command-line misuse.
inline constexpr int kTimeoutExitCode = 3;

class RenderTimeout {
 public:
  // seconds <= 0: no limit (the watchdog is not started).
  explicit RenderTimeout(double seconds);
  ~RenderTimeout();
  RenderTimeout(const RenderTimeout&) = delete;
  RenderTimeout& operator=(const RenderTimeout&) = delete;

  // Called before the output is written: from then on the watchdog no
  // longer stops the process. Returns at once.
  void start_writing();

 private:
  enum State { running, writing, done };
  std::mutex mutex_;
  std::condition_variable wake_;
  State state_ = running;
  std::thread watchdog_;
};

}  // namespace valgus::app
