// `valgus render --renderer ray` as a user runs it: the image does not
// depend on the number of threads (every random number is a hash of its
// pixel and sample), and with stderr not a terminal nothing is printed
// there (no progress bar).
#include "app/cli.h"

#include <gtest/gtest.h>

namespace valgus {
namespace {

TEST(TraceCommand, SameImageForAnyThreadCount) {
  const auto dir = testing::temp_dir("trace-threads");
  // More threads than cores makes TBB itself warn on stderr, so 1 and 2.
  std::string images[2];
  const char* threads[2] = {"1", "2"};
  for (int k = 0; k < 2; ++k) {
    const std::string out = (dir / (std::string("t") + threads[k] + ".png")).string();
    const auto r = testing::run_render(dir, testing::shell_quote(testing::source_path("examples/whitted.json")) +
                                                " --renderer ray --spp 4 --shadow-samples 4 --width 96 --height 72 "
                                                "--threads " + threads[k] + " -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");  // stderr is a file: no progress bar
    images[k] = testing::read_bytes(out);
    ASSERT_FALSE(images[k].empty());
  }
  EXPECT_EQ(images[0], images[1]);
}

}  // namespace
}  // namespace valgus
