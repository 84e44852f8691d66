#pragma once
// Visibility of a light from a shaded point by Embree occlusion rays: the
// `visibility` callback the shading sum (shading::illuminate) asks, per light.
// A light of no size gets one ray towards its position (or along l for a
// directional light): a hard shadow. A light with a size gets N stratified
// rays (TraceOptions::shadow_samples) to points of a disc of `radius` facing
// the shaded point, or to directions within the cone of full angle `angle`
// (the disc of radius tan(angle / 2) across l); the visible fraction scales
// the light, whose direction l and f_att stay those of its centre.
#include "shading/light.h"
#include "shading/visibility.h"
#include "trace/embree_scene.h"
#include "trace/sampling.h"

#include <valgus/scene.h>

#include <cstdint>
#include <span>
#include <vector>

namespace valgus::trace {

struct ShadowLight {
  bool casts;
  float radius;          // point, spot: the disc's radius
  float tan_half_angle;  // directional
};

std::vector<ShadowLight> shadow_lights(const std::vector<Light>& lights, bool all_shadows);

// An occlusion ray: org + t dir, t in (0, tfar).
struct ShadowSegment {
  glm::vec3 org, dir;
  float tfar;
};

class ShadowRays {
 public:
  ShadowRays(const EmbreeScene& scene, std::span<const shading::PreparedLight> lights, std::span<const ShadowLight> shadow,
             int samples)
      : scene_(scene), lights_(lights), shadow_(shadow), strata_(samples) {}

  // The fraction of light i seen from p (geometric normal ng) along in.l.
  float visibility(std::size_t i, const shading::Incidence& in, const glm::vec3& p, const glm::vec3& ng,
                   SampleKey key, std::uint64_t& rays) const;

  // The visibility of every light at every point of a batch (the
  // rasterizer's query, shading/visibility.h, and the ray tracer's camera
  // hits): hard shadows as one coherent Embree stream per light, in
  // `stream`'s storage; soft ones point by point. `sample`: the pixel
  // sample the batch belongs to and `depth` the bounce of its points (both
  // seed soft shadows with the key).
  void batch(const shading::ShadowBatch& b, std::uint32_t sample, std::vector<RTCRay>& stream,
             std::uint64_t& rays, std::uint32_t depth = 0) const;

  bool casts(std::size_t i) const { return shadow_[i].casts; }
  // Whether light i is sampled over its area (else one ray, `centre`).
  bool soft(std::size_t i) const;
  // The one ray of a hard shadow: towards the light's centre.
  ShadowSegment centre(std::size_t i, const shading::Incidence& in, const glm::vec3& p, const glm::vec3& ng) const;

 private:
  const EmbreeScene& scene_;
  std::span<const shading::PreparedLight> lights_;
  std::span<const ShadowLight> shadow_;
  Strata strata_;
};

}  // namespace valgus::trace
