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

float ShadowRays::visibility(std::size_t i, const shading::Incidence& in, const glm::vec3& p, const glm::vec3& ng,
                             SampleKey key, std::uint64_t& rays) const {
  const ShadowLight& shadow = shadow_[i];
  if (!shadow.casts) return 1.0f;
  const shading::PreparedLight& light = lights_[i];
  const glm::vec3 o = offset_origin(p, ng, in.l, scene_.extent());
  const bool directional = light.type == LightType::directional;
  const float size = directional ? shadow.tan_half_angle : shadow.radius;
  // The segment to a point light stops just short of it, so that a surface
  // through the light's own position does not hide it.
  constexpr float kShort = 1.0f - 0x1p-12f;
  const float tfar = directional ? std::numeric_limits<float>::infinity() : kShort;
  if (size <= 0.0f || strata_.count() == 1) {
    ++rays;
    return scene_.occluded(o, directional ? in.l : light.position - o, 0.0f, tfar) ? 0.0f : 1.0f;
  }
  glm::vec3 t, b;
  orthonormal_basis(in.l, t, b);
  int seen = 0;
  key.stream = 0x5000u + static_cast<std::uint32_t>(i);
  const std::uint32_t pixel_sample = key.sample;
  for (int k = 0; k < strata_.count(); ++k) {
    key.sample = (pixel_sample << 16) ^ static_cast<std::uint32_t>(k);
    const glm::vec2 d = size * concentric_disc(strata_.sample(k, key.hash()));
    const glm::vec3 offset = d.x * t + d.y * b;
    const glm::vec3 dir = directional ? in.l + offset : light.position + offset - o;
    seen += !scene_.occluded(o, dir, 0.0f, tfar);
  }
  rays += strata_.count();
  return float(seen) / float(strata_.count());
}

}  // namespace valgus::trace
