// The pipeline, stage by stage (docs/design.md):
//   vertex stage (parallel over vertices) -> triangle setup and binning
//   (parallel over chunks of triangles) -> per tile, in parallel: visibility,
//   then shading of the visible pixels.
#include <valgus/render.h>

#include "raster/contour_labels.h"
#include "raster/msaa_resolve.h"
#include "raster/outline_pass.h"
#include "raster/pipeline.h"
#include "raster/resolve.h"
#include "raster/supersample.h"
#include "raster/tile.h"
#include "memory/huge_pages.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <memory>

namespace valgus {

using namespace raster;

namespace {
const std::vector<glm::vec3>& pixels(const Image& image) { return image.pixels; }
const std::vector<std::uint8_t>& pixels(const SrgbImage& image) { return image.rgb; }
}  // namespace

struct Renderer::Impl {
  RenderOptions options;
  tbb::task_arena arena;
  Pipeline pipeline;
  tbb::enumerable_thread_specific<std::unique_ptr<TileBuffers>> tile_buffers;
  OutlinePass outlines;
  bool outlined = false;
  ContourLabels contour_labels;
  bool labelled = false;
  Image supersampled;  // --ssaa: the frame at N x N times the pixels

  explicit Impl(RenderOptions o)
      : options(o), arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic) {}

  template <typename Target>
  void raster_stage(const TileGrid& grid, Target& target) {
    tbb::parallel_for(0, grid.count(), [&](int tile) {
      std::unique_ptr<TileBuffers>& buffers = tile_buffers.local();
      if (!buffers) buffers = std::make_unique<TileBuffers>();
      const TileRect rect = tile_rect(grid, tile);
      rasterize_tile(pipeline.frame, pipeline.chunks, tile, rect, *buffers);
      if (pipeline.frame.samples > 1)
        resolve_multisampled(pipeline.frame, *buffers, rect, target);
      else
        resolve_tile(pipeline.frame, *buffers, rect, target);
      if (outlined) {
        outlines.store_depth(*buffers, rect);
        outlines.store_ids(pipeline.frame, *buffers, rect);
      }
    });
  }

  template <typename Target>
  void render_view(const Scene& scene, int width, int height, Target& target);
  template <typename Target>
  void render(const Scene& scene, Target& target, RenderStats* stats);
};

Renderer::Renderer(RenderOptions options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

// The scene's camera on a width x height grid of pixels (the image's, or
// supersampling's finer one: the same aspect, so the same projection).
template <typename Target>
void Renderer::Impl::render_view(const Scene& scene, int width, int height, Target& target) {
  if (target.width != width || target.height != height) {
    target = Target(width, height);
    // Each tile writes 64 rows of it, 64 pages apart on ordinary pages.
    memory::use_huge_pages(pixels(target));
  }
  const TileGrid grid = TileGrid::of(width, height);
  View view = camera_view(scene, options.shadows);
  view.width = width, view.height = height;
  arena.execute([&] {
    pipeline.vertex_stage(scene, view);
    pipeline.frame.samples = scene.msaa;
    pipeline.frame.centroid = scene.centroid;
    pipeline.setup_stage(grid);
    outlined = outlines.begin(scene, width, height);
    labelled = contour_labels.begin(scene, width, height);
    pipeline.frame.contour_labels = labelled ? &contour_labels : nullptr;
    raster_stage(grid, target);
  });
  if (labelled) contour_labels.draw(scene, target);
  // In the arena: the outline pass draws its bands on the frame's threads.
  if (outlined) arena.execute([&] { outlines.draw(scene, pipeline.frame, target); });
}

template <typename Target>
void Renderer::Impl::render(const Scene& scene, Target& target, RenderStats* stats) {
  if (scene.ssaa > 1) {
    const int n = scene.ssaa;
    render_view(scene, scene.width * n, scene.height * n, supersampled);
    if (target.width != scene.width || target.height != scene.height) target = Target(scene.width, scene.height);
    arena.execute([&] { downsample(supersampled, n, target); });
  } else {
    render_view(scene, scene.width, scene.height, target);
  }
  if (stats) {
    *stats = {};
    stats->triangles_in = pipeline.frame.triangle_count;
    for (const SetupChunk& c : pipeline.chunks) {
      stats->triangles_culled += c.culled;
      stats->triangles_raster += c.binned;
    }
  }
}

void Renderer::render(const Scene& scene, Image& target, RenderStats* stats) { impl_->render(scene, target, stats); }
void Renderer::render(const Scene& scene, SrgbImage& target, RenderStats* stats) { impl_->render(scene, target, stats); }

Image render(const Scene& scene, const RenderOptions& options) {
  Renderer renderer(options);
  Image image;
  renderer.render(scene, image);
  return image;
}

}  // namespace valgus
