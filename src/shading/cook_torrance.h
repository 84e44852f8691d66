#pragma once
// The modern microfacet form of the Cook-Torrance model (Walter et al.
// 2007):
//   f = k_d rho_d + k_s rho_s,  rho_d = diffuse colour / pi,
//   rho_s = F(v.h) D(h) G(l, v, h) / (4 (n.l)(n.v)),
// with D Beckmann or GGX (alpha = roughness^2), G V-cavity or Smith
// (separable or height-correlated, its Lambda matched to D) and F Schlick,
// an exact dielectric or an exact conductor (fresnel.h).
#include "shading/masking_shadowing.h"
#include "shading/microfacet_distribution.h"
#include "shading/microfacet_terms.h"

#include <glm/glm.hpp>

namespace valgus::shading {

inline float microfacet_d(MicrofacetDistribution d, float n_dot_h, float alpha) {
  return d == MicrofacetDistribution::beckmann ? beckmann_d(n_dot_h, alpha) : ggx_d(n_dot_h, alpha);
}

// n, l, v unit, n.l > 0; the highlight is left out where n.v <= 0 (half_angles).
inline glm::vec3 cook_torrance(const MicrofacetTerms& t, const glm::vec3& n, const glm::vec3& l, const glm::vec3& v) {
  const HalfAngles a = half_angles(n, l, v);
  if (!a.lit) return t.rho_d;
  const float D = microfacet_d(t.distribution, a.n_dot_h, t.alpha);
  const float G = masking_shadowing(t.masking, t.distribution, t.alpha, a.n_dot_h, a.n_dot_v, a.n_dot_l, a.v_dot_h,
                                    a.v_dot_h);
  const glm::vec3 rho_s = fresnel(t.fresnel, a.v_dot_h) * (D * G / (4.0f * a.n_dot_l * a.n_dot_v));
  return t.rho_d + t.k_s * rho_s;
}

// At roughness 0 rho_s is a delta at h = n (D G / (4 (n.l)(n.v)) integrates
// to 1 over the light's directions as alpha -> 0): the mirror direction,
// weighted k_s F(n.v) with the material's own Fresnel (Schlick's F0, an
// exact dielectric or conductor). rho_d stays in cook_torrance().
inline glm::vec3 cook_torrance_mirror(const MicrofacetTerms& t, float n_dot_v) {
  return t.k_s * fresnel(t.fresnel, n_dot_v);
}

}  // namespace valgus::shading

