// Exposure and the tone-mapping operators against hand evaluation of their
// published formulas.
#include <valgus/tonemap.h>

#include <valgus/error.h>

#include <gtest/gtest.h>

#include <cmath>

namespace valgus {
namespace {

TEST(Tonemap, NoneIsExposureOnly) {
  const glm::vec3 c = tonemap({0.25f, 1.5f, 3.0f}, Tonemap::none, 2);
  EXPECT_EQ(c, glm::vec3(1.0f, 6.0f, 12.0f));  // times 2^2, exactly
  EXPECT_EQ(tonemap({0.3f, 0.2f, 0.1f}, Tonemap::none, 0), glm::vec3(0.3f, 0.2f, 0.1f));
}

TEST(Tonemap, KhronosNeutralByHand) {
  // Peak under 0.76 and no channel under 0.08: only the 0.04 offset.
  const glm::vec3 low = tonemap({0.5f, 0.3f, 0.2f}, Tonemap::khronos_neutral, 0);
  EXPECT_NEAR(low.x, 0.46f, 1e-6f);
  EXPECT_NEAR(low.y, 0.26f, 1e-6f);
  EXPECT_NEAR(low.z, 0.16f, 1e-6f);
  // Grey 4: offset 0.04, peak 3.96, new peak 1 - 0.24^2 / (3.96 + 0.24 - 0.76); a grey stays grey.
  const double new_peak = 1 - 0.24 * 0.24 / (3.96 + 0.24 - 0.76);
  const glm::vec3 grey = tonemap(glm::vec3(4.0f), Tonemap::khronos_neutral, 0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(grey[c], new_peak, 1e-6);
  // The toe: x = 0.05 < 0.08 subtracts x - 6.25 x^2.
  const glm::vec3 toe = tonemap({0.05f, 0.2f, 0.3f}, Tonemap::khronos_neutral, 0);
  EXPECT_NEAR(toe.x, 0.05 - (0.05 - 6.25 * 0.0025), 1e-6);
}

TEST(Tonemap, AcesHillGreyByHand) {
  // Every row of both of Hill's matrices sums to 1, so a grey stays grey
  // and only the rational RRT + ODT fit acts on it.
  for (double x : {0.18, 1.0, 8.0}) {
    const double want = (x * (x + 0.0245786) - 0.000090537) / (x * (0.983729 * x + 0.4329510) + 0.238081);
    const glm::vec3 got = tonemap(glm::vec3(float(x)), Tonemap::aces, 0);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], std::min(want, 1.0), 2e-4) << x;
  }
}

TEST(Tonemap, AgxIsMonotoneAndBounded) {
  float previous = -1;
  for (float x = 1e-4f; x < 100; x *= 1.5f) {
    const glm::vec3 c = tonemap(glm::vec3(x), Tonemap::agx, 0);
    EXPECT_GE(c.y, previous) << x;
    EXPECT_LE(c.y, 1.0f);
    EXPECT_GE(c.y, 0.0f);
    previous = c.y;
  }
  // Mid grey 0.18 lands near the middle of the display range (AgX's
  // design: 0.18 -> about 0.5 encoded, i.e. about 0.2 linear after 2.2).
  const float mid = tonemap(glm::vec3(0.18f), Tonemap::agx, 0).y;
  EXPECT_GT(mid, 0.12f);
  EXPECT_LT(mid, 0.30f);
}

TEST(Tonemap, Names) {
  EXPECT_EQ(tonemap_by_name("khronos-neutral"), Tonemap::khronos_neutral);
  EXPECT_THROW(tonemap_by_name("reinhard"), Error);
}

}  // namespace
}  // namespace valgus
