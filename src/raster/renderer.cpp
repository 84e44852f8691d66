// The pipeline, stage by stage (docs/design.md):
//   vertex stage (parallel over vertices) -> triangle setup and binning
//   (parallel over chunks of triangles) -> per tile, in parallel: visibility,
//   then shading of the visible pixels.
#include <valgus/render.h>

#include "raster/resolve.h"
#include "raster/setup.h"
#include "raster/tile.h"
#include "raster/vertex_stage.h"
#include "shading/visibility.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <memory>

namespace valgus {

using namespace raster;

struct Renderer::Impl {
  RenderOptions options;
  tbb::task_arena arena;
  Frame frame;
  std::vector<std::vector<std::uint32_t>> vertex_material;  // per object
  struct VertexWork {
    std::uint32_t object, first, last;
  };
  std::vector<VertexWork> vertex_work;
  std::vector<SetupChunk> chunks;
  tbb::enumerable_thread_specific<std::unique_ptr<TileBuffers>> tile_buffers;

  explicit Impl(RenderOptions o)
      : options(o), arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic) {}

  void vertex_stage(const Scene& scene) {
    prepare_frame(scene, frame);
    frame.shadows = options.shadows && options.shadows->any() ? options.shadows : nullptr;
    vertex_material.resize(frame.objects.size());
    for (std::size_t i = 0; i < frame.objects.size(); ++i) {
      const Mesh& mesh = *frame.objects[i].mesh;
      std::vector<std::uint32_t>& vm = vertex_material[i];
      vm.clear();
      // Gouraud lights a vertex once, so a vertex needs one material: the
      // last triangle's that uses it (importers split meshes per material,
      // so in practice every vertex has exactly one).
      if (mesh.triangle_material.empty() || frame.objects[i].shading != ShadingMode::gouraud) continue;
      vm.resize(mesh.positions.size(), 0);
      for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) vm[mesh.triangles[t][k]] = mesh.triangle_material[t];
    }
    // One parallel loop over pieces of at most kGrain vertices of every
    // object, so that a thousand small objects cost one loop, not a thousand.
    constexpr std::uint32_t kGrain = 4096;
    vertex_work.clear();
    for (std::uint32_t i = 0; i < frame.objects.size(); ++i) {
      const auto n = static_cast<std::uint32_t>(frame.objects[i].mesh->positions.size());
      for (std::uint32_t first = 0; first < n; first += kGrain) vertex_work.push_back({i, first, std::min(n, first + kGrain)});
    }
    tbb::parallel_for(std::size_t(0), vertex_work.size(), [&](std::size_t w) {
      const VertexWork& work = vertex_work[w];
      process_vertices(frame, frame.objects[work.object], work.first, work.last, vertex_material[work.object]);
    });
  }

  void setup_stage(const TileGrid& grid) {
    // Enough chunks to balance two or more cores, few enough that each
    // tile's walk over the chunks' bins stays short.
    constexpr std::uint64_t kTrianglesPerChunk = 16384;
    const std::uint64_t total = frame.triangle_count;
    const std::size_t count =
        static_cast<std::size_t>(std::clamp<std::uint64_t>((total + kTrianglesPerChunk - 1) / kTrianglesPerChunk, 1, 256));
    chunks.resize(count);
    for (std::size_t c = 0; c < count; ++c) {
      chunks[c].first = total * c / count;
      chunks[c].last = total * (c + 1) / count;
    }
    tbb::parallel_for(std::size_t(0), count, [&](std::size_t c) { setup_chunk(frame, grid, chunks[c]); });
  }

  template <typename Target>
  void raster_stage(const TileGrid& grid, Target& target) {
    tbb::parallel_for(0, grid.count(), [&](int tile) {
      std::unique_ptr<TileBuffers>& buffers = tile_buffers.local();
      if (!buffers) buffers = std::make_unique<TileBuffers>();
      const TileRect rect = tile_rect(grid, tile);
      rasterize_tile(frame, chunks, tile, rect, *buffers);
      resolve_tile(frame, *buffers, rect, target);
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
    vertex_stage(scene);
    setup_stage(grid);
    raster_stage(grid, target);
  });
  if (stats) {
    *stats = {};
    stats->triangles_in = frame.triangle_count;
    for (const SetupChunk& c : chunks) {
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
