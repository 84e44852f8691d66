// The pipeline, stage by stage (docs/design.md):
//   vertex stage (parallel over vertices) -> triangle setup and binning
//   (parallel over chunks of triangles) -> per tile, in parallel: visibility,
//   then shading of the visible pixels.
#include <valgus/render.h>

#include "raster/contour_labels.h"
#include "raster/outline_pass.h"
#include "raster/pipeline.h"
#include "raster/resolve.h"
#include "raster/tile.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <memory>

namespace valgus {

using namespace raster;

struct Renderer::Impl {
  RenderOptions options;
  tbb::task_arena arena;
  Pipeline pipeline;
  tbb::enumerable_thread_specific<std::unique_ptr<TileBuffers>> tile_buffers;
  OutlinePass outlines;
  bool outlined = false;
  ContourLabels contour_labels;
  bool labelled = false;

  explicit Impl(RenderOptions o)
      : options(o), arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic) {}

  template <typename Target>
  void raster_stage(const TileGrid& grid, Target& target) {
    tbb::parallel_for(0, grid.count(), [&](int tile) {
      std::unique_ptr<TileBuffers>& buffers = tile_buffers.local();
      if (!buffers) buffers = std::make_unique<TileBuffers>();
      const TileRect rect = tile_rect(grid, tile);
      rasterize_tile(pipeline.frame, pipeline.chunks, tile, rect, *buffers);
      resolve_tile(pipeline.frame, *buffers, rect, target);
      if (outlined) {
        outlines.store_depth(*buffers, rect);
        outlines.store_ids(pipeline.frame, *buffers, rect);
      }
    });
  }

  template <typename Target>
  void render(const Scene& scene, Target& target, RenderStats* stats);
};

Renderer::Renderer(RenderOptions options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

template <typename Target>
void Renderer::Impl::render(const Scene& scene, Target& target, RenderStats* stats) {
  if (target.width != scene.width || target.height != scene.height) target = Target(scene.width, scene.height);
  const TileGrid grid = TileGrid::of(scene.width, scene.height);
  arena.execute([&] {
    pipeline.vertex_stage(scene, camera_view(scene, options.shadows));
    pipeline.setup_stage(grid);
    outlined = outlines.begin(scene);
    labelled = contour_labels.begin(scene);
    pipeline.frame.contour_labels = labelled ? &contour_labels : nullptr;
    raster_stage(grid, target);
  });
  if (labelled) contour_labels.draw(scene, target);
  if (outlined) outlines.draw(scene, pipeline.frame, target);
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
