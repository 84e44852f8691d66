#pragma once
// The Whitted ray tracer (docs/design.md, "Ray tracing"): the same scene,
// camera, lights and reflection models as the rasterizer, with shadows,
// mirror reflection and refraction. Rays and the BVH are Intel Embree's.
#include <valgus/image.h>
#include <valgus/scene.h>

#include <cstdint>
#include <functional>
#include <memory>

namespace valgus {

inline constexpr int kMaxTraceDepth = 64;       // --max-depth cap
inline constexpr int kMaxSamplesPerPixel = 4096;  // --spp and --shadow-samples cap

struct TraceOptions {
  int threads = 0;         // 0: all cores
  int samples_per_pixel = 1;  // stratified over the pixel; 1: its centre
  int max_depth = 8;       // reflection / refraction bounces after the primary ray
  bool all_shadows = false;   // every light casts shadows (else each light's `shadows`)
  int shadow_samples = 16;    // rays per light of non-zero size, stratified
  // Called now and then from a worker thread with the fraction done, in
  // [0, 1]; never concurrently with itself.
  std::function<void(double)> progress;
};

struct TraceStats {
  std::uint64_t camera_rays = 0;
  std::uint64_t secondary_rays = 0;  // reflected and refracted
  std::uint64_t shadow_rays = 0;
  int scene_builds = 0;  // 1 if this frame built the Embree scene, 0 if it reused the last one
};

// Keeps the Embree scene between frames and rebuilds it only when the
// scene's geometry (meshes, objects, transforms, materials' sidedness)
// changes.
class RayTracer {
 public:
  explicit RayTracer(TraceOptions options = {});
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  // Renders into `target`, resized to the scene's width x height, in linear RGB.
  void render(const Scene& scene, Image& target, TraceStats* stats = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace valgus
