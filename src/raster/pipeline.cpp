#include "raster/pipeline.h"

#include "raster/transform.h"
#include "raster/vertex_stage.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace valgus::raster {

View camera_view(const Scene& scene, const shading::LightVisibility* shadows) {
  return {projection_matrix(scene.camera, scene.width, scene.height) * view_matrix(scene.camera), scene.camera.eye,
          scene.width, scene.height, false, shadows && shadows->any() ? shadows : nullptr};
}

void Pipeline::vertex_stage(const Scene& scene, const View& view) {
  prepare_frame(scene, view, frame);
  vertex_material_.resize(frame.objects.size());
  for (std::size_t i = 0; i < frame.objects.size(); ++i) {
    const Mesh& mesh = *frame.objects[i].mesh;
    std::vector<std::uint32_t>& vm = vertex_material_[i];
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
  vertex_work_.clear();
  for (std::uint32_t i = 0; i < frame.objects.size(); ++i) {
    const auto n = static_cast<std::uint32_t>(frame.objects[i].mesh->positions.size());
    for (std::uint32_t first = 0; first < n; first += kGrain) vertex_work_.push_back({i, first, std::min(n, first + kGrain)});
  }
  tbb::parallel_for(std::size_t(0), vertex_work_.size(), [&](std::size_t w) {
    const VertexWork& work = vertex_work_[w];
    process_vertices(frame, frame.objects[work.object], work.first, work.last, vertex_material_[work.object]);
  });
}

void Pipeline::setup_stage(const TileGrid& grid) {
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

}  // namespace valgus::raster
