// `valgus render --renderer ray` as a user runs it: the image does not
// depend on the number of threads (every random number is a hash of its
// pixel and sample), and with stderr not a terminal nothing is printed
// there (no progress bar).
#include "app/cli.h"

#include <gtest/gtest.h>

namespace valgus {
namespace {

// Runs `valgus render examples/whitted.json ARGS --threads 1` and `--threads 2`
// and returns both PNGs' bytes.
std::pair<std::string, std::string> with_one_and_two_threads(const std::string& name, const std::string& args) {
  const auto dir = testing::temp_dir(name);
  std::string images[2];
  for (int k = 0; k < 2; ++k) {
    const std::string out = (dir / ("t" + std::to_string(k + 1) + ".png")).string();
    const auto r = testing::run_render(dir, testing::shell_quote(testing::source_path("examples/whitted.json")) + " " +
                                                args + " --threads " + std::to_string(k + 1) + " -o " + out);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    images[k] = testing::read_bytes(out);
    EXPECT_FALSE(images[k].empty());
  }
  return {images[0], images[1]};
}

TEST(TraceCommand, RasterShadowsSameForAnyThreadCount) {
  const auto [one, two] = with_one_and_two_threads("raster-shadow-threads", "--shadows --width 96 --height 72");
  EXPECT_EQ(one, two);
}

TEST(TraceCommand, SameImageForAnyThreadCount) {
  // More threads than cores makes TBB itself warn on stderr, so 1 and 2.
  const auto [one, two] = with_one_and_two_threads(
      "trace-threads", "--renderer ray --spp 4 --shadow-samples 4 --width 96 --height 72");
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace valgus
