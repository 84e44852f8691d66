#pragma once
// glTF 2.0 metallic-roughness, as the specification's Appendix B composes
// it, alpha = roughness^2:
//   specular_brdf = V D,  D = GGX,  V = G / (4 |n.l| |n.v|)
//   metal_brdf      = conductor_fresnel(f0 = baseColor, specular_brdf)
//                   = specular_brdf (baseColor + (1 - baseColor)(1 - |v.h|)^5)
//   dielectric_brdf = fresnel_mix(ior = 1.5, base = baseColor / pi, layer = specular_brdf)
//                   = mix(baseColor / pi, specular_brdf, 0.04 + 0.96 (1 - |v.h|)^5)
//   f = mix(dielectric_brdf, metal_brdf, metallic)
// The specification leaves G's form open (its text shows the separable
// Smith product); like the Khronos Sample Viewer we use the
// height-correlated Smith GGX term in its closed visibility form
//   V = 0.5 / ((n.l) sqrt((n.v)^2 (1 - a^2) + a^2) + (n.v) sqrt((n.l)^2 (1 - a^2) + a^2))
// with n.v clamped to [0, 1] and V = 0 where its denominator is 0, as the
// Sample Viewer does (docs/shading.md lists each such choice).
#include "shading/fresnel.h"
#include "shading/microfacet_distribution.h"
#include "shading/microfacet_terms.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace valgus::shading {

inline constexpr float kGltfDielectricF0 = 0.04f;  // ((1.5 - 1) / (1.5 + 1))^2

inline float gltf_visibility(float n_dot_l, float n_dot_v, float alpha) {
  const float a2 = alpha * alpha;
  const float ggx_v = n_dot_l * std::sqrt(n_dot_v * n_dot_v * (1.0f - a2) + a2);
  const float ggx_l = n_dot_v * std::sqrt(n_dot_l * n_dot_l * (1.0f - a2) + a2);
  const float sum = ggx_v + ggx_l;
  return sum > 0.0f ? 0.5f / sum : 0.0f;
}

// fresnel_mix: the base layer where the coating does not reflect.
inline glm::vec3 fresnel_mix(float f0, const glm::vec3& base, const glm::vec3& layer, float v_dot_h) {
  const float fr = f0 + (1.0f - f0) * schlick_weight(std::abs(v_dot_h));
  return glm::mix(base, layer, fr);
}

inline glm::vec3 conductor_fresnel(const glm::vec3& f0, float bsdf, float v_dot_h) {
  return bsdf * fresnel_schlick(f0, std::abs(v_dot_h));
}

// n, l, v unit, n.l > 0.
inline glm::vec3 gltf_pbr(const MicrofacetTerms& t, const glm::vec3& n, const glm::vec3& l, const glm::vec3& v) {
  const float n_dot_l = std::clamp(glm::dot(n, l), 0.0f, 1.0f);
  const float n_dot_v = std::clamp(glm::dot(n, v), 0.0f, 1.0f);
  const glm::vec3 sum = l + v;
  const float len = glm::length(sum);
  const glm::vec3 h = len > 0.0f ? sum / len : n;
  const float n_dot_h = std::clamp(glm::dot(n, h), 0.0f, 1.0f), v_dot_h = glm::dot(v, h);
  const float specular = gltf_visibility(n_dot_l, n_dot_v, t.alpha) * ggx_d(n_dot_h, t.alpha);
  const glm::vec3 metal = conductor_fresnel(t.base_color, specular, v_dot_h);
  const glm::vec3 dielectric = fresnel_mix(kGltfDielectricF0, t.base_color / kPi, glm::vec3(specular), v_dot_h);
  return glm::mix(dielectric, metal, t.metallic);
}

// At roughness 0 (alpha = 0) specular_brdf is a delta at h = n, which no
// light of no size meets (ggx_d is 0 there) but a ray tracer can follow: the
// mirror direction, where v.h = n.v, seen with weight
//   mix(fresnel_mix(0.04, 0, 1), conductor_fresnel(baseColor, 1), metallic)
// (the composition above with specular_brdf's integral, 1 as alpha -> 0
// with G -> 1, in its place and without the diffuse base, which stays in
// gltf_pbr()). A metal (metallic 1) reflects baseColor at normal incidence.
inline glm::vec3 gltf_pbr_mirror(const MicrofacetTerms& t, float n_dot_v) {
  const glm::vec3 metal = conductor_fresnel(t.base_color, 1.0f, n_dot_v);
  const glm::vec3 dielectric = fresnel_mix(kGltfDielectricF0, glm::vec3(0.0f), glm::vec3(1.0f), n_dot_v);
  return glm::mix(dielectric, metal, t.metallic);
}

}  // namespace valgus::shading
