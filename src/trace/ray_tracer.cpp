// The ray tracer's frame: the Embree scene updated, then tiles of 16 x 16
// pixels traced in parallel by oneTBB. Each pixel's samples depend only on
// the pixel (sampling.h), so the image is the same for any thread count.
#include <valgus/trace.h>

#include "trace/camera_rays.h"
#include "trace/embree_scene.h"
#include "trace/sampling.h"
#include "trace/shadow_rays.h"
#include "trace/whitted.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>

namespace valgus {

using namespace trace;

struct RayTracer::Impl {
  TraceOptions options;
  tbb::task_arena arena;
  EmbreeScene embree;

  explicit Impl(TraceOptions o) : options(std::move(o)), arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic) {}

  void render(const Scene& scene, Image& target, TraceStats* stats);
};

RayTracer::RayTracer(TraceOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
RayTracer::~RayTracer() = default;
void RayTracer::render(const Scene& scene, Image& target, TraceStats* stats) { impl_->render(scene, target, stats); }

void RayTracer::Impl::render(const Scene& scene, Image& target, TraceStats* stats) {
  if (target.width != scene.width || target.height != scene.height) target = Image(scene.width, scene.height);
  const std::vector<shading::PreparedLight> lights = shading::prepare(scene.lights);
  const std::vector<ShadowLight> shadow = shadow_lights(scene.lights, options.all_shadows);
  const std::vector<TraceMaterial> materials = trace_materials(scene);
  const CameraRays camera(scene.camera, scene.width, scene.height);
  const Strata pixel_strata(options.samples_per_pixel);
  constexpr int kTile = 16;
  const int tiles_x = (scene.width + kTile - 1) / kTile, tiles_y = (scene.height + kTile - 1) / kTile;
  const int tiles = tiles_x * tiles_y;
  std::atomic<int> done{0};
  std::atomic_flag reporting = ATOMIC_FLAG_INIT;
  tbb::enumerable_thread_specific<RayCounts> counts;
  arena.execute([&] {
    embree.update(scene);
    const ShadowRays shadows(embree, lights, shadow, options.shadow_samples);
    const Whitted whitted(embree, materials, lights, shadows, scene.background, options.max_depth);
    tbb::parallel_for(0, tiles, [&](int tile) {
      RayCounts& c = counts.local();
      const int x0 = tile % tiles_x * kTile, y0 = tile / tiles_x * kTile;
      const int x1 = std::min(x0 + kTile, scene.width), y1 = std::min(y0 + kTile, scene.height);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const auto pixel = static_cast<std::uint32_t>(y * scene.width + x);
          glm::vec3 sum(0);
          for (int k = 0; k < pixel_strata.count(); ++k) {
            const SampleKey key{pixel, static_cast<std::uint32_t>(k), 0, 0};
            const glm::vec2 at = pixel_strata.sample(k, key.hash());
            ++c.camera;
            sum += whitted.radiance(camera.eye(), camera.direction(float(x) + at.x, float(y) + at.y), camera.near(),
                                    camera.far(), 0, key, c);
          }
          target.at(x, y) = sum / float(pixel_strata.count());
        }
      const int finished = ++done;
      if (options.progress && !reporting.test_and_set()) {
        options.progress(double(finished) / tiles);
        reporting.clear();
      }
    });
  });
  if (stats) {
    *stats = {};
    for (const RayCounts& c : counts) {
      stats->camera_rays += c.camera;
      stats->secondary_rays += c.secondary;
      stats->shadow_rays += c.shadow;
    }
  }
}

}  // namespace valgus
