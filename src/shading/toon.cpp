#include "shading/toon.h"

#include "shading/brightest_light.h"

namespace valgus::shading {

std::vector<glm::vec3> toon_bands(int n) {
  std::vector<glm::vec3> ramp;
  for (int k = 0; k < n; ++k) ramp.emplace_back(static_cast<float>(k + 1) / static_cast<float>(n));
  return ramp;
}

glm::vec3 shade_toon(const ToonStyle& style, const SurfaceTerms& s, std::span<const PreparedLight> lights,
                     const glm::vec3& p, const glm::vec3& n, const glm::vec3& v) {
  glm::vec3 I = s.base;
  const BrightestLight best = brightest_light(lights, p);
  if (best.light) {
    const float n_dot_l = glm::dot(n, best.in.l);
    const glm::vec3 L = best.in.scale * best.light->L;
    I += L * s.k_d * ramp_nearest(style.ramp, 0.5f * (1.0f + n_dot_l));
    if (n_dot_l > 0.0f &&
        specular_term<ReflectionModel::blinn_phong>(n, best.in.l, v, n_dot_l, s.n) >= style.specular_threshold)
      I += s.k_s;
  }
  if (glm::dot(n, v) <= style.rim_threshold) I += style.rim_color;
  return I;
}

}  // namespace valgus::shading
