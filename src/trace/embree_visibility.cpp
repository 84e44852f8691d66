#include "trace/embree_visibility.h"

#include "trace/embree_scene.h"
#include "trace/shadow_rays.h"

#include <tbb/enumerable_thread_specific.h>

#include <vector>

namespace valgus::trace {

struct EmbreeVisibility::Impl {
  Impl(bool all, int n) : all_shadows(all), samples(n) {}
  bool all_shadows;
  int samples;
  EmbreeScene scene;
  std::vector<ShadowLight> shadow;
  // Per thread: ray counts, and the stream buffer (grown once, then reused).
  mutable tbb::enumerable_thread_specific<std::uint64_t> rays;
  mutable tbb::enumerable_thread_specific<std::vector<RTCRay>> stream;
};

EmbreeVisibility::EmbreeVisibility(bool all_shadows, int shadow_samples)
    : impl_(std::make_unique<Impl>(all_shadows, shadow_samples)) {}
EmbreeVisibility::~EmbreeVisibility() = default;

bool EmbreeVisibility::update(const Scene& scene) {
  const bool built = impl_->scene.update(scene);
  impl_->shadow = shadow_lights(scene.lights, impl_->all_shadows);
  for (std::uint64_t& r : impl_->rays) r = 0;
  return built;
}

std::uint64_t EmbreeVisibility::rays() const {
  std::uint64_t sum = 0;
  for (std::uint64_t r : impl_->rays) sum += r;
  return sum;
}

bool EmbreeVisibility::any() const {
  for (const ShadowLight& s : impl_->shadow)
    if (s.casts) return true;
  return false;
}

void EmbreeVisibility::evaluate(std::span<const shading::PreparedLight> lights,
                                const shading::ShadowBatch& b) const {
  const ShadowRays shadows(impl_->scene, lights, impl_->shadow, impl_->samples);
  shadows.batch(b, 0, impl_->stream.local(), impl_->rays.local());
}

}  // namespace valgus::trace
