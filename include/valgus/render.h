#pragma once
// The rasterization pipeline: scene -> image.
#include <valgus/image.h>
#include <valgus/scene.h>

#include <cstdint>
#include <memory>

namespace valgus {

namespace shading {
class LightVisibility;  // src/shading/visibility.h
}

struct RenderOptions {
  int threads = 0;  // 0: all cores
  // Shadows: asked, per batch of lit points, how much of each light reaches
  // them (src/trace's Embree occlusion rays, wired by the command). Not
  // owned; nullptr: no shadows.
  const shading::LightVisibility* shadows = nullptr;
};

struct RenderStats {
  std::uint64_t triangles_in = 0;      // triangles submitted
  std::uint64_t triangles_culled = 0;  // back faces, degenerate, outside the view volume
  std::uint64_t triangles_raster = 0;  // after clipping, sent to the rasterizer
};

// Keeps its working buffers between frames so that repeated frames allocate
// nothing; every frame still recomputes everything from the scene.
class Renderer {
 public:
  explicit Renderer(RenderOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders into `target`, resized to the scene's width x height: linear
  // float RGB, or straight to 8-bit sRGB codes (the same image encoded, at
  // a quarter of the memory).
  void render(const Scene& scene, Image& target, RenderStats* stats = nullptr);
  void render(const Scene& scene, SrgbImage& target, RenderStats* stats = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One-shot convenience.
Image render(const Scene& scene, const RenderOptions& options = {});

}  // namespace valgus
