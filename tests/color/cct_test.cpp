// CCT and Duv against published values: CIE 015:2018 gives D65 as 6504 K
// and illuminant A as 2856 K (its Planckian temperature); Ohno (2013) lists
// D65's Duv as +0.0032. A Planckian point is its own CCT with Duv 0.
#include <valgus/color/cct.h>
#include <valgus/color/observer.h>
#include <valgus/color/tristimulus.h>
#include <valgus/error.h>

#include <gtest/gtest.h>

namespace valgus {
namespace {

TEST(ColorCct, PublishedIlluminants) {
  const Cct d65 = correlated_color_temperature({0.31271, 0.32902});  // CIE 15 Table T.3
  EXPECT_NEAR(d65.kelvin, 6504, 1);
  EXPECT_NEAR(d65.duv, 0.0032, 0.00005);
  const Cct a = correlated_color_temperature({0.44757, 0.40745});
  EXPECT_NEAR(a.kelvin, 2856, 1);
  EXPECT_NEAR(a.duv, 0, 0.00005);
}

TEST(ColorCct, PlanckianPointsAreTheirOwnTemperature) {
  for (double t : {1500.0, 3200.0, 5000.0, 9300.0, 20000.0}) {
    const Cct c = correlated_color_temperature(planckian_chromaticity(t, cie1931_2deg()));
    EXPECT_NEAR(c.kelvin, t, 1e-4 * t) << t;
    EXPECT_NEAR(c.duv, 0, 1e-9) << t;
  }
}

// 1960 UCS by hand: u = 4x/(−2x + 12y + 3), v = 6y/(…); for (0.3127, 0.3290):
// denominator 6.3226, u = 0.197830, v = 0.312213.
TEST(ColorCct, Uv1960AndSign) {
  const glm::dvec2 uv = xy_to_uv1960({0.3127, 0.3290});
  EXPECT_NEAR(uv.x, 0.197830, 1e-6);
  EXPECT_NEAR(uv.y, 0.312213, 1e-6);
  // Pink (below the locus, towards purple) has negative Duv, green positive.
  EXPECT_LT(correlated_color_temperature({0.33, 0.31}).duv, 0);
  EXPECT_GT(correlated_color_temperature({0.32, 0.36}).duv, 0);
  EXPECT_THROW(correlated_color_temperature({0.7, 0.29}), Error);  // far below 1000 K
  EXPECT_THROW(correlated_color_temperature({0, 0}), Error);
}

}  // namespace
}  // namespace valgus
