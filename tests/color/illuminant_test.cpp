// Illuminants: the CIE daylight recipe and Planck's law are checked against
// the CIE's own tables, which were computed independently of this code.
#include <valgus/color/illuminant.h>
#include <valgus/color/observer.h>
#include <valgus/color/tristimulus.h>
#include <valgus/error.h>

#include <gtest/gtest.h>

#include <cmath>

namespace valgus {
namespace {

// Largest |a - b| relative to b over b's samples (values below 1 compared
// absolutely, since the tables give them to 5-6 decimals only).
double worst_difference(const Spectrum& a, const Spectrum& b) {
  double worst = 0;
  for (std::size_t i = 0; i < b.wavelengths().size(); ++i) {
    const double ref = b.values()[i];
    const double d = std::abs(a(b.wavelengths()[i]) - ref);
    worst = std::max(worst, ref > 1 ? d / ref : d / 1.0);
  }
  return worst;
}

// CIE 15:2004: D65 is daylight at 6500 K on the old c2 scale, i.e. 6504 K
// today, with M1, M2 rounded to 3 decimals and S0..S2 read linearly between
// their 5 nm samples. Done that way, it reproduces the 1 nm table to its
// printed precision (6 significant digits; 2e-5 leaves room for the
// rounding of the S0..S2 entries).
TEST(ColorIlluminant, DaylightRecipeReproducesTheD65Table) {
  EXPECT_LT(worst_difference(daylight(6500 * kNominalCctToCct), illuminant_d65()), 2e-5);
}

TEST(ColorIlluminant, DaylightRecipeReproducesTheD50Table) {
  EXPECT_LT(worst_difference(daylight(5000 * kNominalCctToCct), illuminant_d50()), 2e-5);
}

TEST(ColorIlluminant, DaylightLocusBranchesMeetAt7000K) {
  const glm::dvec2 below = daylight_chromaticity(7000);
  const glm::dvec2 above = daylight_chromaticity(7000.001);
  EXPECT_NEAR(below.x, above.x, 1e-6);
  EXPECT_NEAR(below.y, above.y, 1e-6);
  EXPECT_THROW(daylight_chromaticity(3999), Error);
  EXPECT_THROW(daylight(25001), Error);
}

// CIE 15:2004 defines A by Planck's law with c2 = 1.435e-2 m·K at 2848 K,
// normalised to 100 at 560 nm. Only c2/T matters, so our Planck (c2 =
// 1.4388e-2) at 2848·1.4388/1.435 K must give the table to its 6 digits.
TEST(ColorIlluminant, PlanckReproducesIlluminantA) {
  const double t = 2848 * 1.4388 / 1.435;
  const Spectrum bb = blackbody(t).scaled(100 / planck_radiance(560, t));
  EXPECT_LT(worst_difference(bb, illuminant_a()), 1e-5);
}

// Absolute scale: π·∫L dλ over all wavelengths is c1·π⁵·T⁴/(15·c2⁴) (the
// Stefan-Boltzmann integral with our c1, c2). Midpoint sums in u = ln λ.
TEST(ColorIlluminant, PlanckIntegratesToStefanBoltzmann) {
  const double t = 5778;
  const double c1 = 2 * 6.62607015e-34 * 299792458.0 * 299792458.0, c2 = 1.4388e-2;
  const double expected = c1 * std::pow(M_PI, 5) * std::pow(t, 4) / (15 * std::pow(c2, 4));
  const double lo = std::log(10.0), hi = std::log(1e7);  // 10 nm .. 1 cm
  const int n = 200000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double nm = std::exp(lo + (hi - lo) * (i + 0.5) / n);
    sum += planck_radiance(nm, t) * nm * (hi - lo) / n;  // dλ = λ du
  }
  EXPECT_NEAR(M_PI * sum / expected, 1.0, 1e-6);
  // And that is σT⁴ up to c2 = 1.4388e-2 vs hc/k = 1.438777e-2 (6e-5).
  EXPECT_NEAR(M_PI * sum / (5.670374419e-8 * std::pow(t, 4)), 1.0, 1e-4);
}

TEST(ColorIlluminant, ByName) {
  EXPECT_EQ(illuminant_by_name("D65").values(), illuminant_d65().values());
  EXPECT_EQ(illuminant_by_name("d50").values(), illuminant_d50().values());
  EXPECT_EQ(illuminant_by_name("A").values(), illuminant_a().values());
  EXPECT_DOUBLE_EQ(illuminant_by_name("E")(555), 100);
  EXPECT_EQ(illuminant_by_name("D55").values(), daylight(5500 * kNominalCctToCct).values());
  EXPECT_EQ(illuminant_by_name("D6000").values(), daylight(6000).values());
  EXPECT_EQ(illuminant_by_name("blackbody:3000").values(), blackbody(3000).values());
  const std::string long_digits = "D" + std::string(400, '9');
  const std::string long_f = "F" + std::string(400, '1');
  for (const std::string bad : {"F13", "F0", "FL", long_f.c_str(), "LED-B", "D", "D3000", "D6", "D123456", "blackbody:", "blackbody:-5", "blackbody:x",
                                "blackbody:inf", "", long_digits.c_str()})
    EXPECT_THROW(illuminant_by_name(bad), Error) << bad;
}

// CIE 015:2018 Tables 10.3 and 12.3 publish the chromaticity (2° observer)
// of each fluorescent and LED illuminant, computed from the same 5 nm tables
// by 5 nm summation. valgus sums at 1 nm over the linearly interpolated
// table, which moves line spectra by up to a few 1e-4; FL1's published y
// (0.3373) is 2e-4 above what its own table gives even by 5 nm summation.
TEST(ColorIlluminant, FluorescentAndLedChromaticitiesMatchCie15) {
  struct Published {
    const char* name;
    double x, y;
  };
  const Published table[] = {
      {"F1", 0.3131, 0.3373},     {"F2", 0.3721, 0.3751},     {"F3", 0.4091, 0.3941},
      {"F4", 0.4402, 0.4031},     {"F5", 0.3138, 0.3452},     {"F6", 0.3779, 0.3882},
      {"F7", 0.3129, 0.3292},     {"F8", 0.3458, 0.3586},     {"F9", 0.3741, 0.3727},
      {"F10", 0.3458, 0.3588},    {"F11", 0.3805, 0.3769},    {"F12", 0.4370, 0.4042},
      {"LED-B1", 0.4560, 0.4078}, {"LED-B2", 0.4357, 0.4012}, {"LED-B3", 0.3756, 0.3723},
      {"LED-B4", 0.3422, 0.3502}, {"LED-B5", 0.3118, 0.3236},
  };
  for (const Published& p : table) {
    const glm::dvec2 xy = chromaticity(white_point(illuminant_by_name(p.name), cie1931_2deg()));
    EXPECT_NEAR(xy.x, p.x, 6e-4) << p.name;
    EXPECT_NEAR(xy.y, p.y, 6e-4) << p.name;
  }
  // Both spellings and any case name the same lamp.
  EXPECT_EQ(illuminant_by_name("fl11").values(), illuminant_by_name("F11").values());
  EXPECT_EQ(illuminant_by_name("led-b3").values(), illuminant_by_name("LED-B3").values());
  EXPECT_THROW(illuminant_by_name("F13"), Error);
  EXPECT_THROW(illuminant_by_name("LED-B6"), Error);
}

}  // namespace
}  // namespace valgus
