#pragma once
// Gooch, Gooch, Shirley and Cohen 1998, "A non-photorealistic lighting model
// for automatic technical illustration": tone from cool to warm,
//   k_cool = k_blue + alpha k_d,  k_warm = k_yellow + beta k_d,
//   I = t k_warm + (1 - t) k_cool,  t = (1 + n.l) / 2,
// plus a white (k_s) Blinn-Phong highlight. The paper prints the weights the
// other way round, (1 + l.n)/2 on k_cool; its figures and text (warm towards
// the light) are what is implemented. With several lights the brightest at
// the point gives l (as in toon.h); with none, t = 0: all cool.
#include "shading/light.h"
#include "shading/reflection.h"

#include <valgus/npr.h>

#include <span>

namespace valgus::shading {

inline glm::vec3 gooch_tone(const GoochStyle& g, const glm::vec3& k_d, float n_dot_l) {
  const glm::vec3 k_cool = glm::vec3(0, 0, g.b) + g.alpha * k_d;
  const glm::vec3 k_warm = glm::vec3(g.y, g.y, 0) + g.beta * k_d;
  const float t = 0.5f * (1.0f + n_dot_l);
  return t * k_warm + (1.0f - t) * k_cool;
}

glm::vec3 shade_gooch(const GoochStyle& style, const SurfaceTerms& s, std::span<const PreparedLight> lights,
                      const glm::vec3& p, const glm::vec3& n, const glm::vec3& v);

}  // namespace valgus::shading
