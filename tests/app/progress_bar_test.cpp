// The progress bar of long renders (issue 12): on a terminal, once the
// render has run past the delay, "[###...] NN%  T s left" with the fraction
// done and the time left worked out as elapsed (1 - f) / f, cleared when
// the bar ends; nothing on a pipe, when disabled, or before the delay.
#include "app/progress_bar.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <string>
#include <thread>

namespace valgus::app {
namespace {

using namespace std::chrono_literals;

// Everything written so far to the terminal whose master side is `master`.
std::string drain(int master) {
  fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
  std::string out;
  char buffer[512];
  ssize_t n;
  while ((n = read(master, buffer, sizeof buffer)) > 0) out.append(buffer, static_cast<std::size_t>(n));
  return out;
}

struct Terminal {
  int master = -1, slave = -1;
  Terminal() { EXPECT_EQ(openpty(&master, &slave, nullptr, nullptr, nullptr), 0); }
  ~Terminal() { close(master), close(slave); }
};

TEST(ProgressBar, OnATerminalShowsTheFractionAndTheTimeLeftThenClears) {
  Terminal t;
  const auto start = std::chrono::steady_clock::now();
  std::string shown;
  double elapsed_max = 0;
  {
    ProgressBar bar(true, t.slave, 500ms);
    const auto callback = bar.callback();
    ASSERT_TRUE(callback);
    std::this_thread::sleep_for(600ms);
    callback(0.2);
    elapsed_max = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    shown = drain(t.master);
  }
  // 0.2 of 30 cells: 6 filled; 20 %.
  EXPECT_EQ(shown.substr(0, 38), "\r[######........................]  20%") << shown;
  // Time left = elapsed * 0.8 / 0.2, elapsed between 0.6 s and what the test measured.
  const std::size_t at = shown.find("%  ");
  ASSERT_NE(at, std::string::npos) << shown;
  const double left = std::stod(shown.substr(at + 3));
  EXPECT_GE(left, std::round(4 * 0.6));
  EXPECT_LE(left, std::round(4 * elapsed_max));
  EXPECT_NE(shown.find(" s left "), std::string::npos) << shown;
  EXPECT_EQ(drain(t.master), "\r\033[K");  // cleared when the bar ends
}

TEST(ProgressBar, NothingBeforeTheDelay) {
  Terminal t;
  {
    ProgressBar bar(true, t.slave, 3600s);
    bar.callback()(0.5);
  }
  EXPECT_EQ(drain(t.master), "");
}

TEST(ProgressBar, NothingOnAPipeOrWhenDisabled) {
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  EXPECT_FALSE(ProgressBar(true, pipe_fds[1], 0ms).callback());  // not a terminal: stays quiet
  close(pipe_fds[0]), close(pipe_fds[1]);
  Terminal t;
  EXPECT_FALSE(ProgressBar(false, t.slave, 0ms).callback());  // --quiet
  EXPECT_EQ(drain(t.master), "");
}

}  // namespace
}  // namespace valgus::app
