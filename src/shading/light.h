#pragma once
// The lecture's light sources, reduced to what a shaded point needs: the
// unit vector l towards the light, its distance, and the scalar factors
// f_att (attenuation) and spot that scale the light's colour L.
#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace valgus::shading {

// A light with everything per-frame-constant precomputed (cos of the cutoff,
// -direction for directional lights).
struct PreparedLight {
  LightType type;
  glm::vec3 L;            // colour / intensity
  glm::vec3 position;     // point, spot
  glm::vec3 to_light;     // directional: -direction (unit)
  glm::vec3 spot_axis;    // spot: s (unit)
  glm::vec3 attenuation;  // c0, c1, c2
  float exponent;
  float exponent_floor;  // whole_power_floor(exponent) (whole_power.h), for the lanes' spot
  float cos_cutoff;
  // KHR_lights_punctual falloff (LightFalloff::gltf): 1 / range^4 (0 for an
  // infinite range) and the smooth cone's scale and offset.
  bool gltf;
  float inv_range4;
  float cone_scale, cone_offset;
};

PreparedLight prepare(const Light& light);
std::vector<PreparedLight> prepare(const std::vector<Light>& lights);

// f_att = min(1 / (c0 + c1 d + c2 d^2), 1). A zero denominator (all
// coefficients zero, or d = 0 with c0 = 0) means "no fall-off": 1.
inline float attenuation(const glm::vec3& c, float d) {
  const float denominator = c.x + d * (c.y + d * c.z);
  return denominator <= 1.0f ? 1.0f : 1.0f / denominator;
}

// spot = max(-l.s, 0)^exponent inside the cone (angle(-l, s) <= cutoff), else 0.
inline float spot_factor(const PreparedLight& light, const glm::vec3& l) {
  const float cos_angle = -glm::dot(l, light.spot_axis);
  if (cos_angle < light.cos_cutoff) return 0.0f;
  return std::pow(std::max(cos_angle, 0.0f), light.exponent);
}

// KHR_lights_punctual's recommended falloff of a point or spot light:
//   inverse square with the range window  max(min(1 - (d / range)^4, 1), 0) / d^2
//   and for a spot  t = clamp(cos_angle scale + offset, 0, 1), spot = t^2,
//   scale = 1 / max(0.001, cos_inner - cos_outer), offset = -cos_outer scale.
inline float gltf_distance_falloff(float inv_range4, float d) {
  const float d2 = d * d;
  const float window = std::clamp(1.0f - d2 * d2 * inv_range4, 0.0f, 1.0f);
  return window / d2;
}

inline float gltf_cone_falloff(const PreparedLight& light, const glm::vec3& l) {
  const float t = std::clamp(-glm::dot(l, light.spot_axis) * light.cone_scale + light.cone_offset, 0.0f, 1.0f);
  return t * t;
}

// What one light delivers at point p: the direction l towards it and the
// scalar f_att * spot by which its colour L is scaled.
struct Incidence {
  glm::vec3 l;
  float scale;
};

inline Incidence incidence(const PreparedLight& light, const glm::vec3& p) {
  if (light.type == LightType::directional) return {light.to_light, 1.0f};
  const glm::vec3 offset = light.position - p;
  const float d = glm::length(offset);
  if (d == 0.0f) return {glm::vec3(0), 0.0f};  // at the light itself: no direction, no light
  const glm::vec3 l = offset / d;
  if (light.gltf) {
    float scale = gltf_distance_falloff(light.inv_range4, d);
    if (light.type == LightType::spot) scale *= gltf_cone_falloff(light, l);
    return {l, scale};
  }
  float scale = attenuation(light.attenuation, d);
  if (light.type == LightType::spot) scale *= spot_factor(light, l);
  return {l, scale};
}

// Whether a light with incidence `in` lights a point whose unit normal n
// has n.l = n_dot_l at all: it reaches the point (scale > 0) and lies in
// front of its surface. Elsewhere the shading gives it nothing, so shadow
// queries skip it (no ray, no map lookup). The lane kernels' Lit
// (incidence_lanes-inl.h) is the same rule.
inline bool lit(const Incidence& in, float n_dot_l) { return in.scale > 0.0f && n_dot_l > 0.0f; }

}  // namespace valgus::shading
