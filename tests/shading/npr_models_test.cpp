#include "shading/gooch.h"
#include "shading/halftone.h"
#include "shading/map_shading.h"
#include "shading/tonal_art_map.h"
#include "shading/toon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace valgus::shading {
namespace {

Light directional_to(const glm::vec3& l, glm::vec3 color = glm::vec3(1)) {
  Light light;
  light.direction = -glm::normalize(l);
  light.color = color;
  return light;
}

SurfaceTerms plain(glm::vec3 k_d, glm::vec3 k_s = glm::vec3(0)) { return {glm::vec3(0), k_d, k_s, 32}; }

// Normal at angle theta from l = +z in the xz plane: n.l = cos theta.
glm::vec3 normal_with(float n_dot_l) {
  return {std::sqrt(std::max(0.0f, 1 - n_dot_l * n_dot_l)), 0, n_dot_l};
}

TEST(ShadingToon, BandsSwitchAtTheirThresholds) {
  ToonStyle style;
  style.ramp = toon_bands(4);  // thresholds at n.l = -0.5, 0, 0.5
  const std::vector<PreparedLight> lights = prepare(std::vector<Light>{directional_to({0, 0, 1})});
  const glm::vec3 v(0, 0, 1);
  const SurfaceTerms s = plain(glm::vec3(1));
  const float eps = 1e-4f;
  struct Case { float n_dot_l, tone; };
  for (const Case c : {Case{-1, 0.25f}, {-0.5f - eps, 0.25f}, {-0.5f + eps, 0.5f}, {-eps, 0.5f}, {eps, 0.75f},
                       {0.5f - eps, 0.75f}, {0.5f + eps, 1.0f}, {1, 1.0f}}) {
    const glm::vec3 n = normal_with(c.n_dot_l);
    EXPECT_FLOAT_EQ(shade_toon(style, s, lights, glm::vec3(0), n, v).x, c.tone)
        << c.n_dot_l;
  }
}

TEST(ShadingToon, HardHighlightAndRim) {
  ToonStyle style;
  style.specular_threshold = 0.5f;
  style.rim_color = glm::vec3(0.25f);
  style.rim_threshold = 0.3f;
  const std::vector<PreparedLight> lights = prepare(std::vector<Light>{directional_to({0, 0, 1})});
  const SurfaceTerms s{glm::vec3(0), glm::vec3(0), glm::vec3(1), 8};
  const glm::vec3 v(0, 0, 1);
  // l = v, so h = l and n.h = n.l; highlight where (n.h)^8 >= 0.5:
  // n.h >= 0.5^(1/8) = 0.917004.
  const float edge = std::pow(0.5f, 1.0f / 8.0f);
  EXPECT_FLOAT_EQ(shade_toon(style, s, lights, {}, normal_with(edge + 1e-4f), v).x, 1.0f);
  EXPECT_FLOAT_EQ(shade_toon(style, s, lights, {}, normal_with(edge - 1e-4f), v).x, 0.0f);
  // Rim where n.v <= 0.3 (n.v = n.l here).
  EXPECT_FLOAT_EQ(shade_toon(style, s, lights, {}, normal_with(0.29f), v).x, 0.25f);
  EXPECT_FLOAT_EQ(shade_toon(style, s, lights, {}, normal_with(0.31f), v).x, 0.0f);
}

TEST(ShadingToon, SeveralLightsTakeTheBrightestNotTheSum) {
  ToonStyle style;
  style.ramp = toon_bands(2);
  const SurfaceTerms s = plain(glm::vec3(1));
  const glm::vec3 n(0, 0, 1), v(0, 0, 1);
  const std::vector<PreparedLight> two =
      prepare(std::vector<Light>{directional_to({0, 0, 1}, glm::vec3(0.6f)), directional_to({0, 0.1f, 1})});
  // The second light (L = 1, n.l ~ 0.995) wins: tone 1, not 0.6 + 1.
  EXPECT_FLOAT_EQ(shade_toon(style, s, two, {}, n, v).x, 1.0f);
}

TEST(ShadingGooch, PaperFormulaAtMinusOneZeroOne) {
  const GoochStyle g;  // b = y = 0.4, alpha = 0.2, beta = 0.6
  const glm::vec3 k_d(0.5f, 0.25f, 1.0f);
  const std::vector<PreparedLight> lights = prepare(std::vector<Light>{directional_to({0, 0, 1})});
  const SurfaceTerms s = plain(k_d);
  // By hand: k_cool = (0, 0, 0.4) + 0.2 k_d = (0.1, 0.05, 0.6);
  //          k_warm = (0.4, 0.4, 0) + 0.6 k_d = (0.7, 0.55, 0.6).
  const glm::vec3 cool(0.1f, 0.05f, 0.6f), warm(0.7f, 0.55f, 0.6f);
  const glm::vec3 v(1, 0, 0);
  const glm::vec3 at_minus = shade_gooch(g, s, lights, {}, normal_with(-1), v);
  const glm::vec3 at_zero = shade_gooch(g, s, lights, {}, normal_with(0), v);
  const glm::vec3 at_one = shade_gooch(g, s, lights, {}, normal_with(1), v);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(at_minus[c], cool[c], 1e-6f);
    EXPECT_NEAR(at_zero[c], 0.5f * (cool[c] + warm[c]), 1e-6f);
    EXPECT_NEAR(at_one[c], warm[c], 1e-6f);
  }
}

TEST(ShadingMap, SunAndHillshadeMatchTheGisFormula) {
  const glm::vec3 sun = sun_direction(315, 45);
  EXPECT_NEAR(sun.x, -0.5f, 1e-6f);
  EXPECT_NEAR(sun.y, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(sun.z, -0.5f, 1e-6f);
  // GIS: hillshade = cos Z cos S + sin Z sin S cos(Az - A), Z = 90 - altitude,
  // S slope, A aspect (the compass direction the slope faces).
  for (float slope : {0.0f, 20.0f, 45.0f, 70.0f})
    for (float aspect : {0.0f, 90.0f, 180.0f, 315.0f}) {
      const float S = glm::radians(slope), A = glm::radians(aspect), Z = glm::radians(45.0f),
                  Az = glm::radians(315.0f);
      const float gis = std::cos(Z) * std::cos(S) + std::sin(Z) * std::sin(S) * std::cos(Az - A);
      // The normal of a slope S facing compass direction A (north = -z, east = +x).
      const glm::vec3 n(std::sin(S) * std::sin(A), std::cos(S), -std::sin(S) * std::cos(A));
      EXPECT_NEAR(hillshade(n, sun), std::max(gis, 0.0f), 1e-6f) << slope << " " << aspect;
    }
}

TEST(ShadingMap, HypsometricInterpolatesAndClamps) {
  const std::vector<HeightStop> ramp{{0, {0, 0, 0}}, {10, {1, 0.5f, 0}}, {20, {1, 1, 1}}};
  EXPECT_EQ(hypsometric(ramp, -5), glm::vec3(0));
  EXPECT_NEAR(hypsometric(ramp, 2.5f).x, 0.25f, 1e-6f);
  EXPECT_NEAR(hypsometric(ramp, 15).y, 0.75f, 1e-6f);
  EXPECT_EQ(hypsometric(ramp, 25), glm::vec3(1));
}

TEST(ShadingMap, ContourCoverageIsAPixelWideBoxFilteredLine) {
  MapStyle m;
  m.contour_interval = 10;
  m.contour_width_px = 1;
  m.index_every = 5;
  m.index_width_px = 3;
  // 2 height units per pixel: 0.5 px from the contour at 20 -> coverage 1/2 + 1/2 - 1/2.
  EXPECT_FLOAT_EQ(contour_coverage(m, 21, 2), 0.5f);
  EXPECT_FLOAT_EQ(contour_coverage(m, 20, 2), 1.0f);
  EXPECT_FLOAT_EQ(contour_coverage(m, 23, 2), 0.0f);
  // 50 is an index contour: 3 px wide, full up to 1 px away.
  EXPECT_FLOAT_EQ(contour_coverage(m, 52, 2), 1.0f);
  EXPECT_FLOAT_EQ(contour_coverage(m, 54, 2), 0.0f);
  m.contour_interval = 0;
  EXPECT_EQ(contour_coverage(m, 20, 2), 0.0f);
}

TEST(ShadingHatching, EveryToneImageReachesItsTargetAtEveryLevel) {
  const TonalArtMap& tam = TonalArtMap::shared();
  for (int tone = 0; tone < TonalArtMap::kTones; ++tone)
    for (int level = 0; level < TonalArtMap::kLevels; ++level) {
      EXPECT_GE(tam.mean(tone, level), TonalArtMap::kCoverage[tone]);
      EXPECT_LT(tam.mean(tone, level), TonalArtMap::kCoverage[tone] + 0.03f);
    }
  // Nesting: a darker tone has ink wherever a lighter one has.
  for (int level = 0; level < TonalArtMap::kLevels; ++level)
    for (int t = 0; t < TonalArtMap::size(level); ++t)
      for (int s = 0; s < TonalArtMap::size(level); ++s)
        ASSERT_GE(tam.texel(3, level, s, t), tam.texel(2, level, s, t));
}

TEST(ShadingHatching, MeanCoverageOfAPatchMatchesItsTone) {
  const TonalArtMap& tam = TonalArtMap::shared();
  for (float darkness : {0.05f, 0.2f, 0.33f, 0.5f, 0.75f, 0.9f}) {
    double sum = 0;
    const int n = 256;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) sum += tam.coverage(darkness, (x + 0.5f) / n, (y + 0.5f) / n, 0);
    EXPECT_NEAR(sum / (n * n), darkness, 0.05) << darkness;
  }
}

TEST(ShadingHalftone, DiscAreaAndCoverage) {
  EXPECT_NEAR(disc_in_square_area(0.25f), std::numbers::pi_v<float> / 16, 1e-6f);
  EXPECT_NEAR(disc_in_square_area(0.5f), std::numbers::pi_v<float> / 4, 1e-6f);
  EXPECT_NEAR(disc_in_square_area(std::sqrt(0.5f)), 1.0f, 1e-5f);
  // r = 0.6: by numerical integration over the square (independent of the cap formula).
  double inside = 0;
  const int m = 2000;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const double x = (i + 0.5) / m - 0.5, y = (j + 0.5) / m - 0.5;
      inside += x * x + y * y <= 0.36;
    }
  EXPECT_NEAR(disc_in_square_area(0.6f), inside / (double(m) * m), 1e-4);
  for (float darkness : {0.1f, 0.5f, 0.9f}) {
    double sum = 0;
    for (int y = 0; y < 120; ++y)
      for (int x = 0; x < 120; ++x) sum += halftone_coverage(darkness, float(x), float(y), 6);
    EXPECT_NEAR(sum / (120.0 * 120.0), darkness, 0.02) << darkness;
  }
}

}  // namespace
}  // namespace valgus::shading
