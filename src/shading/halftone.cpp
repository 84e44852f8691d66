#include "shading/halftone.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace valgus::shading {

float disc_in_square_area(float r) {
  if (r <= 0.5f) return std::numbers::pi_v<float> * r * r;
  if (r >= std::numbers::sqrt2_v<float> * 0.5f) return 1.0f;
  // The disc less four caps beyond the square's sides: each cap of a circle
  // of radius r cut by a chord at distance 1/2 is r^2 acos(h/r) - h sqrt(r^2 - h^2).
  const float h = 0.5f;
  const float cap = r * r * std::acos(h / r) - h * std::sqrt(r * r - h * h);
  return std::numbers::pi_v<float> * r * r - 4.0f * cap;
}

float halftone_coverage(float darkness, float x, float y, float cell) {
  constexpr float c = std::numbers::sqrt2_v<float> * 0.5f;  // cos 45 = sin 45
  int inked = 0;
  for (int sy = 0; sy < 4; ++sy)
    for (int sx = 0; sx < 4; ++sx) {
      const float px = x + (float(sx) + 0.5f) / 4.0f, py = y + (float(sy) + 0.5f) / 4.0f;
      const float u = (c * px + c * py) / cell, v = (-c * px + c * py) / cell;
      const float fu = u - std::floor(u) - 0.5f, fv = v - std::floor(v) - 0.5f;
      if (disc_in_square_area(std::sqrt(fu * fu + fv * fv)) < darkness) ++inked;
    }
  return float(inked) / 16.0f;
}

}  // namespace valgus::shading
