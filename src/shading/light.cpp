#include "shading/light.h"

#include "shading/whole_power.h"

namespace valgus::shading {

PreparedLight prepare(const Light& light) {
  PreparedLight p{};
  p.type = light.type;
  p.L = light.color;
  p.position = light.position;
  p.to_light = -glm::normalize(light.direction);
  p.spot_axis = glm::normalize(light.direction);
  p.attenuation = light.attenuation;
  p.exponent = light.exponent;
  p.exponent_floor = whole_power_floor(light.exponent);
  p.cos_cutoff = std::cos(glm::radians(light.cutoff_deg));
  p.gltf = light.falloff == LightFalloff::gltf;
  const float r2 = light.range * light.range;
  p.inv_range4 = light.range > 0 ? 1.0f / (r2 * r2) : 0.0f;
  const float cos_inner = std::cos(glm::radians(light.inner_cone_deg));
  p.cone_scale = 1.0f / std::max(0.001f, cos_inner - p.cos_cutoff);
  p.cone_offset = -p.cos_cutoff * p.cone_scale;
  return p;
}

std::vector<PreparedLight> prepare(const std::vector<Light>& lights) {
  std::vector<PreparedLight> prepared;
  prepared.reserve(lights.size());
  for (const Light& light : lights) prepared.push_back(prepare(light));
  return prepared;
}

}  // namespace valgus::shading
