// Cartesian <-> polar for any opponent space (CIELAB, CIELUV, Oklab).
#include <valgus/color/lch.h>
#include <valgus/color/models.h>

#include <cmath>
#include <numbers>

namespace valgus {

glm::dvec3 opponent_to_polar(const glm::dvec3& lab) {
  const double c = std::hypot(lab.y, lab.z);
  const double h = c == 0 ? 0.0 : wrap_hue(std::atan2(lab.z, lab.y) * 180 / std::numbers::pi);
  return {lab.x, c, h};
}

glm::dvec3 polar_to_opponent(const glm::dvec3& lch) {
  const double h = lch.z * std::numbers::pi / 180;
  return {lch.x, lch.y * std::cos(h), lch.y * std::sin(h)};
}

}  // namespace valgus
