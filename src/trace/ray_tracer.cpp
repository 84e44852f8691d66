// The ray tracer's frame: the Embree scene updated, then tiles of 16 x 16
// pixels traced in parallel by oneTBB. Each pixel's samples depend only on
// the pixel (sampling.h), so the image is the same for any thread count.
#include <valgus/trace.h>

#include "trace/camera_rays.h"
#include "trace/embree_scene.h"
#include "trace/sampling.h"
#include "trace/shadow_rays.h"
#include "trace/surface_point.h"
#include "trace/whitted.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>

namespace valgus {

using namespace trace;

namespace {

constexpr int kTile = 16;

// One tile's camera rays, their hits as points for the shadow batch, and
// the visibilities found: per thread, reused from tile to tile.
struct TileRays {
  static constexpr int kCount = kTile * kTile, kCapacity = kCount;
  RTCRayHit rays[kCount];
  glm::vec3 sum[kCount];
  SurfacePoint point[kCount];
  int index[kCount];  // the tile pixel of each hit
  float px[kCapacity], py[kCapacity], pz[kCapacity], nx[kCapacity], ny[kCapacity], nz[kCapacity];
  float gx[kCapacity], gy[kCapacity], gz[kCapacity];
  std::uint32_t key[kCapacity];
  std::vector<float> visible;
  std::vector<RTCRay> stream;

  void set(int h, int pixel, const SurfacePoint& s, std::uint32_t k) {
    index[h] = pixel;
    px[h] = s.p.x, py[h] = s.p.y, pz[h] = s.p.z;
    nx[h] = s.n.x, ny[h] = s.n.y, nz[h] = s.n.z;
    gx[h] = s.ng.x, gy[h] = s.ng.y, gz[h] = s.ng.z;
    key[h] = k;
  }
};

}  // namespace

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
  const int tiles_x = (scene.width + kTile - 1) / kTile, tiles_y = (scene.height + kTile - 1) / kTile;
  const int tiles = tiles_x * tiles_y;
  std::atomic<int> done{0};
  std::atomic_flag reporting = ATOMIC_FLAG_INIT;
  tbb::enumerable_thread_specific<RayCounts> counts;
  tbb::enumerable_thread_specific<std::unique_ptr<TileRays>> tile_rays_storage;
  bool built = false;
  arena.execute([&] {
    built = embree.update(scene);
    const ShadowRays shadows(embree, lights, shadow, options.shadow_samples);
    const Whitted whitted(embree, materials, lights, shadows, scene.background, options.max_depth);
    tbb::parallel_for(0, tiles, [&](int tile) {
      RayCounts& c = counts.local();
      const int x0 = tile % tiles_x * kTile, y0 = tile / tiles_x * kTile;
      const int x1 = std::min(x0 + kTile, scene.width), y1 = std::min(y0 + kTile, scene.height);
      // A tile's camera rays for one pixel sample go to Embree as one
      // coherent stream, and so do the shadow rays from their hits towards
      // each light; each hit is then shaded (and its secondary rays traced,
      // one by one) with those visibilities.
      const int w = x1 - x0, n = w * (y1 - y0);
      std::unique_ptr<TileRays>& storage = tile_rays_storage.local();
      if (!storage) storage = std::make_unique<TileRays>();
      TileRays& t = *storage;
      std::fill_n(t.sum, n, glm::vec3(0));
      const std::size_t stride = TileRays::kCount;
      t.visible.resize(stride * lights.size());
      for (int k = 0; k < pixel_strata.count(); ++k) {
        for (int i = 0; i < n; ++i) {
          const int x = x0 + i % w, y = y0 + i / w;
          const SampleKey key{static_cast<std::uint32_t>(y * scene.width + x), static_cast<std::uint32_t>(k), 0, 0};
          const glm::vec2 at = pixel_strata.sample(k, key.hash());
          EmbreeScene::set_ray(t.rays[i].ray, camera.eye(), camera.direction(float(x) + at.x, float(y) + at.y),
                               camera.near(), camera.far());
        }
        embree.intersect_coherent(t.rays, static_cast<unsigned>(n));
        c.camera += n;
        int hits = 0;
        for (int i = 0; i < n; ++i) {
          RayHit hit;
          if (!EmbreeScene::hit(t.rays[i], hit)) continue;
          const glm::vec3 dir(t.rays[i].ray.dir_x, t.rays[i].ray.dir_y, t.rays[i].ray.dir_z);
          t.point[hits] = surface_point(embree, hit, dir);
          t.set(hits, i, t.point[hits], static_cast<std::uint32_t>((y0 + i / w) * scene.width + x0 + i % w));
          ++hits;
        }
        shadows.batch({t.px, t.py, t.pz, t.nx, t.ny, t.nz, t.gx, t.gy, t.gz, t.key, std::size_t(hits), t.visible.data(),
                       stride},
                      static_cast<std::uint32_t>(k), t.stream, c.shadow);
        int next = 0;
        for (int i = 0; i < n; ++i) {
          if (next < hits && t.index[next] == i) {
            const SampleKey key{t.key[next], static_cast<std::uint32_t>(k), 0, 0};
            const glm::vec3 dir(t.rays[i].ray.dir_x, t.rays[i].ray.dir_y, t.rays[i].ray.dir_z);
            t.sum[i] += whitted.shade(t.point[next], dir, 0, 1.0f, key, c, t.visible.data() + next, stride);
            ++next;
          } else {
            t.sum[i] += whitted.background();
          }
        }
      }
      for (int i = 0; i < n; ++i) target.at(x0 + i % w, y0 + i / w) = t.sum[i] / float(pixel_strata.count());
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
    stats->scene_builds = built ? 1 : 0;
  }
}

}  // namespace valgus
