#include "shading/gooch.h"

#include "shading/brightest_light.h"

namespace valgus::shading {

glm::vec3 shade_gooch(const GoochStyle& style, const SurfaceTerms& s, std::span<const PreparedLight> lights,
                      const glm::vec3& p, const glm::vec3& n, const glm::vec3& v) {
  const BrightestLight best = brightest_light(lights, p);
  if (!best.light) return gooch_tone(style, s.k_d, -1.0f);
  const float n_dot_l = glm::dot(n, best.in.l);
  glm::vec3 I = gooch_tone(style, s.k_d, n_dot_l);
  if (n_dot_l > 0.0f) I += s.k_s * specular_term<ReflectionModel::blinn_phong>(n, best.in.l, v, n_dot_l, s.n);
  return I;
}

}  // namespace valgus::shading
