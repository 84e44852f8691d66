#pragma once
// The rasterizer's shadows, answered with Embree: shading::LightVisibility
// implemented by occlusion rays from each lit point towards each light that
// casts shadows (the same rays, offset and soft-shadow sampling as the ray
// tracer's, trace/shadow_rays.h). Hard shadows of a batch go to Embree as
// one ray stream (rtcOccluded1M, flagged coherent: neighbouring pixels'
// rays to one light). Embree stays behind this header, so src/app can wire
// it to the rasterizer without Embree's headers.
#include "shading/visibility.h"

#include <valgus/scene.h>

#include <cstdint>
#include <memory>

namespace valgus::trace {

class EmbreeVisibility final : public shading::LightVisibility {
 public:
  // all_shadows: every light casts shadows (--shadows), else those with
  // Light::shadows; shadow_samples: rays per light with a size.
  EmbreeVisibility(bool all_shadows, int shadow_samples);
  ~EmbreeVisibility() override;

  // Builds the Embree scene for `scene` (again only if its geometry
  // changed); call before each frame that uses it. Returns true if it built.
  bool update(const Scene& scene);
  // Shadow rays traced since the last update.
  std::uint64_t rays() const;

  bool any() const override;
  void evaluate(std::span<const shading::PreparedLight> lights, const shading::ShadowBatch& batch) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace valgus::trace
