// CCT and Duv by Ohno's (2013) definition: the nearest point of the
// Planckian locus in (u, v). Ohno finds it with a cascade of ever finer
// temperature tables and then a triangular or parabolic fit; here a 1 %
// table brackets the nearest point and golden-section search narrows the
// bracket until it is below 1e-9 of T, so the result is the exact minimum
// (to far below the 0.01 K Ohno's method reaches) with no fit error.
#include <valgus/color/cct.h>
#include <valgus/color/observer.h>
#include <valgus/color/tristimulus.h>
#include <valgus/error.h>

#include <cmath>
#include <string>
#include <vector>

namespace valgus {

namespace {

constexpr double kLowest = 1000, kHighest = 100000;

glm::dvec2 locus_uv(double kelvin) { return xy_to_uv1960(planckian_chromaticity(kelvin, cie1931_2deg())); }

double distance_to_locus(glm::dvec2 uv, double log_kelvin) {
  const glm::dvec2 d = uv - locus_uv(std::exp(log_kelvin));
  return std::hypot(d.x, d.y);
}

}  // namespace

glm::dvec2 xy_to_uv1960(glm::dvec2 xy) {
  const double d = -2 * xy.x + 12 * xy.y + 3;
  return {4 * xy.x / d, 6 * xy.y / d};
}

Cct correlated_color_temperature(glm::dvec2 xy) {
  if (!(xy.x > 0 && xy.y > 0 && xy.x + xy.y <= 1))
    throw Error("(" + std::to_string(xy.x) + ", " + std::to_string(xy.y) + ") is not a chromaticity");
  const glm::dvec2 uv = xy_to_uv1960(xy);
  // Temperatures 1 % apart, in log T (the locus is nearly uniform in it).
  const double step = std::log(1.01);
  std::vector<double> log_t;
  for (double l = std::log(kLowest); l <= std::log(kHighest) + 1e-12; l += step) log_t.push_back(l);
  std::size_t best = 0;
  double best_d = distance_to_locus(uv, log_t[0]);
  for (std::size_t i = 1; i < log_t.size(); ++i) {
    const double d = distance_to_locus(uv, log_t[i]);
    if (d < best_d) best = i, best_d = d;
  }
  if (best == 0 || best + 1 == log_t.size())
    throw Error("the CCT of (" + std::to_string(xy.x) + ", " + std::to_string(xy.y) + ") is outside " +
                "1000-100000 K");
  // Golden-section search for the minimum in [T(best-1), T(best+1)].
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = log_t[best - 1], b = log_t[best + 1];
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = distance_to_locus(uv, c), fd = distance_to_locus(uv, d);
  while (b - a > 1e-9) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a), fc = distance_to_locus(uv, c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a), fd = distance_to_locus(uv, d);
    }
  }
  const double kelvin = std::exp((a + b) / 2);
  const glm::dvec2 nearest = locus_uv(kelvin);
  const double distance = std::hypot(uv.x - nearest.x, uv.y - nearest.y);
  return {kelvin, uv.y >= nearest.y ? distance : -distance};
}

}  // namespace valgus
