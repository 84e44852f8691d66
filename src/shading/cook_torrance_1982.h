#pragma once
// Cook & Torrance (1982), "A reflectance model for computer graphics", in
// the lecture's form:
//   f = k_d rho_d + k_s rho_s,  k_d + k_s = 1,  rho_d = diffuse colour / pi,
//   rho_s = (F / pi) D G / ((n.l)(n.v)),
// D the paper's Beckmann distribution of rms slope m (without 1/pi:
// beckmann_slope_distribution), G the V-cavity term, F(v.h) the material's
// Fresnel. docs/shading.md compares its normalisation with the modern 1/4.
#include "shading/masking_shadowing.h"
#include "shading/microfacet_distribution.h"
#include "shading/microfacet_terms.h"

#include <glm/glm.hpp>

namespace valgus::shading {

// n, l, v unit, n.l > 0. Where n.v <= 0 (an interpolated normal turned away
// from the eye) the highlight, divided by n.v, is left out.
inline glm::vec3 cook_torrance_1982(const MicrofacetTerms& t, const glm::vec3& n, const glm::vec3& l,
                                    const glm::vec3& v) {
  const HalfAngles a = half_angles(n, l, v);
  if (!a.lit) return t.rho_d;
  const float D = beckmann_slope_distribution(a.n_dot_h, t.alpha);
  const float G = v_cavity_g(a.n_dot_h, a.n_dot_v, a.n_dot_l, a.v_dot_h);
  const glm::vec3 rho_s = fresnel(t.fresnel, a.v_dot_h) / kPi * (D * G / (a.n_dot_l * a.n_dot_v));
  return t.rho_d + t.k_s * rho_s;
}

}  // namespace valgus::shading
