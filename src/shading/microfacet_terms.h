#pragma once
// The per-frame constants of a microfacet material: what the three
// microfacet models (cook_torrance_1982.h, cook_torrance.h, gltf_pbr.h) read
// at every point. Built once per material per frame by microfacet_terms().
#include "shading/fresnel.h"

#include <valgus/scene.h>

#include <glm/glm.hpp>

namespace valgus::shading {

struct MicrofacetTerms {
  glm::vec3 rho_d{0.0f};  // k_d * diffuse / pi (the Cook-Torrance forms)
  float k_s = 0;          // weight of rho_s
  float alpha = 0;        // D's width: the 1982 slope m, else roughness^2
  MicrofacetDistribution distribution = MicrofacetDistribution::ggx;
  MaskingShadowing masking = MaskingShadowing::smith_height_correlated;
  FresnelTerms fresnel;
  glm::vec3 base_color{1.0f};  // gltf-pbr
  float metallic = 0;          // gltf-pbr
};

// The cosines a microfacet BRDF reads at (n, l, v), h = normalize(l + v).
// `lit` is false where the Cook-Torrance highlight is left out: n.v <= 0
// (an interpolated normal turned away from the eye; rho_s divides by n.v)
// or l = -v (no half vector).
struct HalfAngles {
  float n_dot_l, n_dot_v, n_dot_h, v_dot_h;
  bool lit;
};

inline HalfAngles half_angles(const glm::vec3& n, const glm::vec3& l, const glm::vec3& v) {
  HalfAngles a{glm::dot(n, l), glm::dot(n, v), 0.0f, 0.0f, false};
  const glm::vec3 sum = l + v;
  const float len = glm::length(sum);
  if (a.n_dot_v <= 0.0f || len == 0.0f) return a;
  const glm::vec3 h = sum / len;
  a.n_dot_h = glm::dot(n, h);
  a.v_dot_h = glm::dot(v, h);
  a.lit = true;
  return a;
}

// Throws valgus::Error when a named metal's data file is missing.
MicrofacetTerms microfacet_terms(const Material& m);

}  // namespace valgus::shading
