#include "trace/shadow_rays.h"

#include "trace/ray_offset.h"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <limits>

namespace valgus::trace {

std::vector<ShadowLight> shadow_lights(const std::vector<Light>& lights, bool all_shadows) {
  std::vector<ShadowLight> out;
  for (const Light& l : lights)
    out.push_back({all_shadows || l.shadows, l.type == LightType::directional ? 0.0f : l.radius,
                   l.type == LightType::directional ? std::tan(glm::radians(l.angle_deg) * 0.5f) : 0.0f});
  return out;
}

namespace {

// The segment to a point light stops just short of it, so that a surface
// through the light's own position does not hide it.
constexpr float kShort = 1.0f - 0x1p-12f;

}  // namespace

bool ShadowRays::soft(std::size_t i) const {
  const float size = lights_[i].type == LightType::directional ? shadow_[i].tan_half_angle : shadow_[i].radius;
  return size > 0.0f && strata_.count() > 1;
}

ShadowSegment ShadowRays::centre(std::size_t i, const shading::Incidence& in, const glm::vec3& p,
                                 const glm::vec3& ng) const {
  const shading::PreparedLight& light = lights_[i];
  const glm::vec3 o = offset_origin(p, ng, in.l, scene_.extent());
  if (light.type == LightType::directional) return {o, in.l, std::numeric_limits<float>::infinity()};
  return {o, light.position - o, kShort};
}

float ShadowRays::visibility(std::size_t i, const shading::Incidence& in, const glm::vec3& p, const glm::vec3& ng,
                             SampleKey key, std::uint64_t& rays) const {
  if (!shadow_[i].casts) return 1.0f;
  const ShadowSegment c = centre(i, in, p, ng);
  if (!soft(i)) {
    ++rays;
    return scene_.occluded(c.org, c.dir, 0.0f, c.tfar) ? 0.0f : 1.0f;
  }
  const float size = lights_[i].type == LightType::directional ? shadow_[i].tan_half_angle : shadow_[i].radius;
  glm::vec3 t, b;
  orthonormal_basis(in.l, t, b);
  int seen = 0;
  key.stream = 0x5000u + static_cast<std::uint32_t>(i);
  const std::uint32_t pixel_sample = key.sample;
  for (int k = 0; k < strata_.count(); ++k) {
    key.sample = (pixel_sample << 16) ^ static_cast<std::uint32_t>(k);
    const glm::vec2 d = size * concentric_disc(strata_.sample(k, key.hash()));
    // A point of the disc facing p (directional: across l at unit distance).
    seen += !scene_.occluded(c.org, c.dir + d.x * t + d.y * b, 0.0f, c.tfar);
  }
  rays += strata_.count();
  return float(seen) / float(strata_.count());
}

}  // namespace valgus::trace
