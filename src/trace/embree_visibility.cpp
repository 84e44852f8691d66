#include "trace/embree_visibility.h"

#include "trace/embree_scene.h"
#include "trace/shadow_rays.h"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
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

void EmbreeVisibility::update(const Scene& scene) {
  impl_->scene.update(scene);
  impl_->shadow = shadow_lights(scene.lights, impl_->all_shadows);
  for (std::uint64_t& r : impl_->rays) r = 0;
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
  std::uint64_t& rays = impl_->rays.local();
  std::vector<RTCRay>& stream = impl_->stream.local();
  for (std::size_t k = 0; k < lights.size(); ++k) {
    float* visible = b.visible + k * b.stride;
    if (!shadows.casts(k)) {
      std::fill_n(visible, b.count, 1.0f);
      continue;
    }
    const bool soft = shadows.soft(k);
    stream.clear();
    for (std::size_t i = 0; i < b.count; ++i) {
      const glm::vec3 p(b.px[i], b.py[i], b.pz[i]), n(b.nx[i], b.ny[i], b.nz[i]), g(b.gx[i], b.gy[i], b.gz[i]);
      const shading::Incidence in = shading::incidence(lights[k], p);
      // No ray where the light cannot light the point anyway: the kernel
      // gives it nothing there whatever the visibility.
      if (in.scale <= 0.0f || glm::dot(n, in.l) <= 0.0f) {
        visible[i] = 0.0f;
        continue;
      }
      if (soft) {
        visible[i] = shadows.visibility(k, in, p, g, {b.key[i], 0, 0, 0}, rays);
        continue;
      }
      const ShadowSegment s = shadows.centre(k, in, p, g);
      RTCRay ray;
      EmbreeScene::set_ray(ray, s.org, s.dir, 0.0f, s.tfar);
      ray.id = static_cast<unsigned>(i);
      stream.push_back(ray);
    }
    if (stream.empty()) continue;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcOccluded1M(impl_->scene.handle(), &context, stream.data(), static_cast<unsigned>(stream.size()), sizeof(RTCRay));
    for (const RTCRay& ray : stream) visible[ray.id] = ray.tfar < 0 ? 0.0f : 1.0f;
    rays += stream.size();
  }
}

}  // namespace valgus::trace
