#pragma once
// Geometric attenuation G(l, v, h): the fraction of microfacets facing h
// that are neither masked (towards v) nor shadowed (towards l).
//  - V-cavity (Torrance & Sparrow 1967, as Cook & Torrance 1982 use it):
//      G = min(1, 2 (n.h)(n.v) / (v.h), 2 (n.h)(n.l) / (v.h))
//  - Smith, separable:          G = G1(v) G1(l),  G1 = 1 / (1 + Lambda)
//  - Smith, height-correlated:  G = 1 / (1 + Lambda(v) + Lambda(l))
//    (Heitz 2014, "Understanding the masking-shadowing function"),
// with Lambda matched to the distribution D (microfacet_distribution.h).
// Every form is 0 where a microfacet would be seen from behind
// (chi+(v.h / n.v), chi+(l.h / n.l)).
#include "shading/microfacet_distribution.h"

#include <valgus/scene.h>

#include <algorithm>

namespace valgus::shading {

inline float v_cavity_g(float n_dot_h, float n_dot_v, float n_dot_l, float v_dot_h) {
  if (v_dot_h <= 0.0f) return 0.0f;
  return std::min({1.0f, 2.0f * n_dot_h * n_dot_v / v_dot_h, 2.0f * n_dot_h * n_dot_l / v_dot_h});
}

inline float smith_lambda(MicrofacetDistribution d, float cos_theta, float alpha) {
  return d == MicrofacetDistribution::beckmann ? beckmann_lambda(cos_theta, alpha) : ggx_lambda(cos_theta, alpha);
}

inline float smith_g1(MicrofacetDistribution d, float cos_theta, float alpha) {
  return 1.0f / (1.0f + smith_lambda(d, cos_theta, alpha));
}

// n_dot_v, n_dot_l > 0; v_dot_h, l_dot_h: the same sign conditions as above.
inline float masking_shadowing(MaskingShadowing g, MicrofacetDistribution d, float alpha, float n_dot_h, float n_dot_v,
                               float n_dot_l, float v_dot_h, float l_dot_h) {
  if (v_dot_h <= 0.0f || l_dot_h <= 0.0f) return 0.0f;
  switch (g) {
    case MaskingShadowing::v_cavity: return v_cavity_g(n_dot_h, n_dot_v, n_dot_l, v_dot_h);
    case MaskingShadowing::smith_separable: return smith_g1(d, n_dot_v, alpha) * smith_g1(d, n_dot_l, alpha);
    case MaskingShadowing::smith_height_correlated:
      return 1.0f / (1.0f + smith_lambda(d, n_dot_v, alpha) + smith_lambda(d, n_dot_l, alpha));
  }
  return 0.0f;
}

}  // namespace valgus::shading
