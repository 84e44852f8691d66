#include "trace/shadow_rays.h"

#include "trace/ray_offset.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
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

void ShadowRays::batch(const shading::ShadowBatch& b, std::uint32_t sample, std::vector<RTCRay>& stream,
                       std::uint64_t& rays, std::uint32_t depth) const {
  for (std::size_t k = 0; k < lights_.size(); ++k) {
    float* visible = b.visible + k * b.stride;
    if (!casts(k)) {
      std::fill_n(visible, b.count, 1.0f);
      continue;
    }
    const bool is_soft = soft(k);
    stream.clear();
    for (std::size_t i = 0; i < b.count; ++i) {
      const glm::vec3 p(b.px[i], b.py[i], b.pz[i]), n(b.nx[i], b.ny[i], b.nz[i]), g(b.gx[i], b.gy[i], b.gz[i]);
      const shading::Incidence in = shading::incidence(lights_[k], p);
      // No ray where the light cannot light the point anyway: the shading
      // sum gives it nothing there whatever the visibility.
      if (!shading::lit(in, glm::dot(n, in.l))) {
        visible[i] = 0.0f;
        continue;
      }
      if (is_soft) {
        visible[i] = visibility(k, in, p, g, {b.key[i], sample, 0, depth}, rays);
        continue;
      }
      const ShadowSegment s = centre(k, in, p, g);
      RTCRay ray;
      EmbreeScene::set_ray(ray, s.org, s.dir, 0.0f, s.tfar);
      ray.id = static_cast<unsigned>(i);
      stream.push_back(ray);
    }
    if (stream.empty()) continue;
    // Incoherent (rtcInitIntersectContext's default), although a batch's
    // rays often are coherent: Debian 12's Embree 3.13.5 can loop forever in
    // rtcOccluded1M with the COHERENT flag (bench/scenes/ray-mirror-glass.json
    // hung in about half of its runs, AVX-512, rays and geometry finite;
    // docs/design.md "Embree"). The flag bought 5-10 % on ray-bunny-shadows.
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcOccluded1M(scene_.handle(), &context, stream.data(), static_cast<unsigned>(stream.size()), sizeof(RTCRay));
    for (const RTCRay& ray : stream) visible[ray.id] = ray.tfar < 0 ? 0.0f : 1.0f;
    rays += stream.size();
  }
}

}  // namespace valgus::trace
