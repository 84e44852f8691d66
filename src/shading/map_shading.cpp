#include "shading/map_shading.h"

#include <algorithm>
#include <cmath>

namespace valgus::shading {

glm::vec3 sun_direction(float azimuth_deg, float altitude_deg) {
  const float az = glm::radians(azimuth_deg), alt = glm::radians(altitude_deg);
  return {std::cos(alt) * std::sin(az), std::sin(alt), -std::cos(alt) * std::cos(az)};
}

glm::vec3 hypsometric(const std::vector<HeightStop>& ramp, float height) {
  if (height <= ramp.front().height) return ramp.front().color;
  for (std::size_t i = 1; i < ramp.size(); ++i)
    if (height < ramp[i].height) {
      const float t = (height - ramp[i - 1].height) / (ramp[i].height - ramp[i - 1].height);
      return glm::mix(ramp[i - 1].color, ramp[i].color, t);
    }
  return ramp.back().color;
}

float contour_coverage(const MapStyle& style, float height, float height_per_px) {
  if (style.contour_interval <= 0.0f || !(height_per_px > 0.0f)) return 0.0f;
  const float k = std::round(height / style.contour_interval);
  const float distance_px = std::abs(height - k * style.contour_interval) / height_per_px;
  const bool index = style.index_every > 0 && std::fmod(std::abs(k), float(style.index_every)) == 0.0f;
  const float width = index ? style.index_width_px : style.contour_width_px;
  return std::clamp(0.5f * width + 0.5f - distance_px, 0.0f, 1.0f);
}

}  // namespace valgus::shading
