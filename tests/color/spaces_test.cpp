// Named spaces: the XYZ they meet in, round trips between every pair, and
// error messages for unknown names.
#include <valgus/color/spaces.h>
#include <valgus/color/tristimulus.h>
#include <valgus/error.h>

#include <gtest/gtest.h>

#include <cmath>

namespace valgus {
namespace {

// sRGB white is the D65 of IEC 61966-2-1, (0.3127, 0.3290): X = 100·0.3127/0.3290.
TEST(ColorSpaces, SrgbWhiteIsFourDigitD65) {
  const glm::dvec3 w = convert_color({1, 1, 1}, "srgb", "xyz");
  EXPECT_NEAR(w.x, 100 * 0.3127 / 0.3290, 1e-12);
  EXPECT_NEAR(w.y, 100, 1e-12);
  EXPECT_NEAR(w.z, 100 * 0.3583 / 0.3290, 1e-12);
  // ... which is within 0.03 of the often quoted ASTM E308 95.047, 108.883.
  EXPECT_NEAR(w.x, 95.047, 0.03);
  EXPECT_NEAR(w.z, 108.883, 0.03);
  // ACEScg's own white is adapted to the same D65.
  const glm::dvec3 aces = convert_color({1, 1, 1}, "acescg", "xyz");
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(aces[i], w[i], 1e-10);
}

// IEC 61966-2-1's first column (×100), 4 decimals.
TEST(ColorSpaces, SrgbRedIsTheFirstColumnOfM) {
  const glm::dvec3 red = convert_color({1, 0, 0}, "srgb", "xyz");
  EXPECT_NEAR(red.x, 41.24, 5e-3);
  EXPECT_NEAR(red.y, 21.26, 5e-3);
  EXPECT_NEAR(red.z, 1.93, 5e-3);
  const glm::dvec3 lab = convert_color({1, 1, 1}, "srgb", "lab");
  EXPECT_NEAR(lab.x, 100, 1e-12);
  EXPECT_NEAR(lab.y, 0, 1e-12);
  EXPECT_NEAR(lab.z, 0, 1e-12);
}

// hsv and hls are cylinders: the hue means nothing without chroma (a grey's
// hue is a convention, and near white HLS saturation is 0/0), so compare them
// as points (lightness, chroma·cos H, chroma·sin H), chroma = max − min.
glm::dvec3 comparable(const std::string& space, const glm::dvec3& v) {
  if (space == "lch" || space == "lchuv" || space == "oklch") {
    const double h = v.z * M_PI / 180;
    return {v.x, v.y * std::cos(h), v.y * std::sin(h)};
  }
  if (space != "hsv" && space != "hls") return v;
  const double h = v.x * M_PI / 180;
  const double chroma = space == "hsv" ? v.y * v.z : v.z * (1 - std::abs(2 * v.y - 1));
  return {space == "hsv" ? v.z : v.y, chroma * std::cos(h), chroma * std::sin(h)};
}

void expect_same(const std::string& space, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ca = comparable(space, a), cb = comparable(space, b);
  for (int i = 0; i < 3; ++i)
    EXPECT_LE(std::abs(ca[i] - cb[i]), 1e-9 * std::max(1.0, std::abs(cb[i])))
        << space << " channel " << i << ": " << a[i] << " vs " << b[i];
}

TEST(ColorSpaces, EveryPairRoundTrips) {
  const glm::dvec3 samples[] = {{0.8, 0.3, 0.1}, {0.1, 0.6, 0.9}, {0.5, 0.5, 0.5}, {0.02, 0.01, 0.03}, {1, 1, 1}};
  for (const glm::dvec3& srgb : samples)
    for (const std::string& a : color_space_names()) {
      const glm::dvec3 value = convert_color(srgb, "srgb", a);
      for (const std::string& b : color_space_names()) {
        SCOPED_TRACE(a + " -> " + b);
        expect_same(a, convert_color(convert_color(value, a, b), b, a), value);
      }
    }
}

TEST(ColorSpaces, UnknownNamesListTheValidOnes) {
  try {
    convert_color({0, 0, 0}, "srgb", "cmyk");
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'cmyk'"), std::string::npos) << m;
    for (const std::string& n : color_space_names()) EXPECT_NE(m.find(n), std::string::npos) << n;
  }
  EXPECT_THROW(to_xyz("rgb", {0, 0, 0}), Error);
}

// A saturated Display P3 green lies outside sRGB; each mapping lands inside.
TEST(ColorSpaces, GamutMappingOnTheWayOut) {
  const glm::dvec3 xyz = convert_color({0, 1, 0}, "display-p3-linear", "xyz");
  const glm::dvec3 raw = from_xyz("srgb-linear", xyz);
  EXPECT_LT(raw.x, 0);  // needs negative red in sRGB
  for (GamutMapping m : {GamutMapping::clip, GamutMapping::desaturate}) {
    const glm::dvec3 c = from_xyz("srgb-linear", xyz, {m});
    EXPECT_TRUE(in_gamut(c, 0)) << c.x << " " << c.y << " " << c.z;
  }
  // The models of sRGB get the mapped sRGB too: cmy stays within 0..1.
  EXPECT_TRUE(in_gamut(from_xyz("cmy", xyz, {GamutMapping::clip}), 0));
}

TEST(ColorSpaces, AdaptsAnotherWhiteToTheSpaceWhite) {
  const glm::dvec3 d50 = xyy_to_xyz({0.3457, 0.3585, 100});
  const glm::dvec3 rgb = xyz_to_linear_rgb(d50, d50, srgb_space());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(rgb[i], 1, 1e-12);
  const glm::dvec3 half = xyz_to_linear_rgb(d50 * 0.5, d50, srgb_space());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(half[i], 0.5, 1e-12);
}

// LCh is the polar form: (50, 20, −20) has C = √800 = 28.2843 and h = 315°.
TEST(ColorSpaces, LchIsPolarLab) {
  const glm::dvec3 lch = convert_color({50, 20, -20}, "lab", "lch");
  EXPECT_NEAR(lch.x, 50, 1e-9);
  EXPECT_NEAR(lch.y, std::sqrt(800.0), 1e-9);
  EXPECT_NEAR(lch.z, 315, 1e-9);
  const glm::dvec3 back = convert_color({50, 10, 90}, "lchuv", "luv");
  EXPECT_NEAR(back.y, 0, 1e-9);
  EXPECT_NEAR(back.z, 10, 1e-9);
}

// CSS Color 4 §9 gives sRGB red as oklch(62.8% 0.2577 29.23) (Ottosson's
// Oklab (0.62796, 0.22486, 0.12585) in polar form).
TEST(ColorSpaces, OklchOfSrgbRed) {
  const glm::dvec3 red = convert_color({1, 0, 0}, "srgb", "oklch");
  EXPECT_NEAR(red.x, 0.628, 5e-4);
  EXPECT_NEAR(red.y, 0.2577, 5e-4);
  EXPECT_NEAR(red.z, 29.23, 0.01);
}

TEST(ColorSpaces, NamesIgnoreCase) {
  const glm::dvec3 a = convert_color({1, 0.5, 0.25}, "SRGB", "Lab");
  const glm::dvec3 b = convert_color({1, 0.5, 0.25}, "srgb", "lab");
  EXPECT_EQ(a, b);
  EXPECT_TRUE(is_rgb_space("Display-P3"));
  EXPECT_FALSE(is_rgb_space("hsv"));
}

// A D50 white: CIE 15's D50 XYZ is (96.422, 100, 82.521), summed at 5 nm
// (the 1 nm sum valgus does gives Z 0.008 lower); sRGB's white then
// is L* = 100 and neutral after Bradford adaptation, and sRGB red is
// lab(54.29 80.80 69.89) as CSS Color 4 (D50, Bradford) and Lindbloom give it.
TEST(ColorSpaces, LabWithAD50White) {
  const glm::dvec3 d50 = white_by_name("D50");
  EXPECT_NEAR(d50.x, 96.422, 0.005);
  EXPECT_NEAR(d50.z, 82.521, 0.01);
  EXPECT_EQ(white_by_name("d65"), kD65White);
  const ConvertOptions options{GamutMapping::none, d50};
  const glm::dvec3 white = convert_color({1, 1, 1}, "srgb", "lab", options);
  EXPECT_NEAR(white.x, 100, 1e-9);
  EXPECT_NEAR(white.y, 0, 1e-6);
  EXPECT_NEAR(white.z, 0, 1e-6);
  const glm::dvec3 red = convert_color({1, 0, 0}, "srgb", "lab", options);
  EXPECT_NEAR(red.x, 54.29, 0.05);
  EXPECT_NEAR(red.y, 80.80, 0.1);
  EXPECT_NEAR(red.z, 69.89, 0.1);
  expect_same("lab", convert_color(convert_color(red, "lab", "xyz", options), "xyz", "lab", options), red);
}

// Ranges: RGB 0..1, L* 0..100, hue 0..360; YIQ's I reaches
// 0.74·0.70 + 0.27·0.30 = 0.599 (pure red), by hand from the FCC coefficients.
TEST(ColorSpaces, OutOfRangeNamesTheComponent) {
  EXPECT_EQ(out_of_range("srgb", {255, 128, 64}), "R = 255 is above 1");
  EXPECT_EQ(out_of_range("srgb", {1, 0.5, 0.25}), "");
  EXPECT_EQ(out_of_range("srgb", {1 + 1e-12, 0, 0}), "");
  EXPECT_EQ(out_of_range("lab", {101, -300, 300}), "L* = 101 is above 100");
  EXPECT_EQ(out_of_range("hsv", {-1, 0, 0}), "H = -1 is below 0");
  EXPECT_EQ(out_of_range("acescg", {20, 0, 0}), "");
  EXPECT_EQ(out_of_range("yiq", {0.5, 0.598, 0}), "");
  EXPECT_EQ(out_of_range("yiq", {0.5, 0.6, 0}), "I = 0.6 is above 0.599");
}

}  // namespace
}  // namespace valgus
