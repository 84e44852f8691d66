#pragma once
// Cel shading (docs/npr.md): the lecture's sum over lights replaced by the
// brightest single light at the point, its diffuse tone quantised by a ramp,
// a hard-edged highlight and a rim. Taking the brightest light (by the
// luminance of what it delivers) keeps a cartoon's flat bands and never
// exceeds one light's worth, however many lights there are.
#include "shading/light.h"
#include "shading/reflection.h"

#include <valgus/npr.h>

#include <span>

namespace valgus::shading {

// Relative luminance of linear sRGB (Rec. 709 primaries, D65).
inline float luminance(const glm::vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

// Nearest sample of a ramp of M entries at u in [0, 1]: entry min(floor(u M), M - 1).
inline const glm::vec3& ramp_nearest(const std::vector<glm::vec3>& ramp, float u) {
  const int m = static_cast<int>(ramp.size());
  const int k = std::clamp(static_cast<int>(u * static_cast<float>(m)), 0, m - 1);
  return ramp[k];
}

// The greys (k + 1)/N of N bands.
std::vector<glm::vec3> toon_bands(int n);

glm::vec3 shade_toon(const ToonStyle& style, const SurfaceTerms& s, std::span<const PreparedLight> lights,
                     const glm::vec3& p, const glm::vec3& n, const glm::vec3& v);

}  // namespace valgus::shading
