#include "raster/vertex_stage.h"

#include "raster/clip.h"
#include "raster/transform.h"
#include "raster/vertex_block.h"
#include "memory/huge_pages.h"
#include "raster/shadowed_lighting.h"
#include "shading/batch.h"
#include "shading/textured_surface.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>

namespace valgus::raster {

void prepare_frame(const Scene& scene, const View& view, Frame& frame) {
  frame.width = view.width;
  frame.height = view.height;
  frame.view_projection = view.view_projection;
  frame.eye = view.eye;
  frame.background = scene.background;
  frame.shadows = view.shadows;
  frame.lights = shading::prepare(scene.lights);
  frame.materials.clear();
  frame.textures = &scene.textures;
  bool textured = false, alpha_tested = false;
  bool stylised = false;  // some material needs the world position of every pixel (art, contours)
  for (const Material& m : scene.materials) {
    const bool maps = shading::reads_maps(m);
    textured |= maps;
    // Shadow depth maps alpha-test MASK and BLEND alike (BLEND as MASK at
    // 0.5, shading::alpha_passes), as shadow rays do (docs/shading.md, "Alpha").
    const AlphaMode alpha = !view.depth_only || m.alpha_mode == AlphaMode::opaque ? m.alpha_mode : AlphaMode::mask;
    alpha_tested |= alpha != AlphaMode::opaque;
    const bool npr = m.npr.model != NprModel::none || m.npr.art.style != ArtStyle::none;
    stylised |= m.npr.art.style != ArtStyle::none || (m.npr.model == NprModel::map && m.npr.map.contour_interval > 0);
    frame.materials.push_back({shading::surface_terms(m, scene.ambient), m.model, m.double_sided, npr ? &m.npr : nullptr,
                               &m, maps, m.ambient * scene.ambient, alpha});
  }
  frame.stylised = stylised;
  if (frame.materials.empty()) frame.materials.push_back({shading::surface_terms(Material{}, scene.ambient),
                                                          ReflectionModel::phong, false});
  frame.objects.clear();
  std::uint64_t triangles = 0;
  for (const Object& object : scene.objects) {
    const Mesh& mesh = scene.meshes[object.mesh];
    frame.objects.push_back({&mesh, object.model, frame.view_projection * object.model,
                             view.depth_only ? ShadingMode::flat : object.shading, object.material, 0, triangles});
    triangles += mesh.triangles.size();
  }
  frame.triangle_count = triangles;
  // Vertices grouped by shading mode (Frame): Phong, flat, Gouraud.
  std::uint32_t vertices = 0;
  frame.objects_by_vertex.clear();
  const auto place = [&](ShadingMode group) {
    for (std::uint32_t i = 0; i < frame.objects.size(); ++i) {
      ObjectFrame& o = frame.objects[i];
      if (o.shading != group) continue;
      o.vertex_base = vertices;
      vertices += static_cast<std::uint32_t>(o.mesh->positions.size());
      frame.objects_by_vertex.push_back(i);
    }
    return vertices;
  };
  const std::uint32_t phong_end = place(ShadingMode::phong);
  const std::uint32_t flat_end = place(ShadingMode::flat);
  place(ShadingMode::gouraud);
  frame.any_flat = flat_end > phong_end;
  bool double_sided = false;
  for (const MaterialFrame& m : frame.materials) double_sided |= m.double_sided;
  memory::resize_on_huge_pages(frame.screen, vertices);
  memory::resize_on_huge_pages(frame.world_position, view.depth_only ? 0 : stylised ? vertices : flat_end);
  memory::resize_on_huge_pages(frame.world_normal, phong_end);
  const std::uint32_t gouraud = vertices - flat_end;
  frame.color_front.first = frame.color_back.first = flat_end;
  // One spare colour past the last (VertexColors::kSpare).
  const std::uint32_t colors = gouraud ? gouraud + VertexColors::kSpare : 0;
  memory::resize_on_huge_pages(frame.color_front.values, colors);
  memory::resize_on_huge_pages(frame.color_back.values, double_sided ? colors : 0);
  // A depth map reads UVs only for its alpha tests.
  const std::size_t textured_vertices = (view.depth_only ? alpha_tested : textured) ? vertices : 0;
  memory::resize_on_huge_pages(frame.uv0, textured_vertices);
  memory::resize_on_huge_pages(frame.uv1, textured_vertices);
  memory::resize_on_huge_pages(frame.world_tangent, textured_vertices);
  memory::resize_on_huge_pages(frame.vertex_color, textured_vertices);
}

namespace {

// Gouraud lights vertices SIMD-wide: a block of vertices sharing a material
// is lit by the batch kernel from the block's structure-of-arrays output.
struct VertexBatch : shading::PointArrays<kVertexBlock> {
  // With shadows, a vertex's rays start along its own (possibly negated)
  // normal, and its frame index seeds its soft-shadow samples.
  std::uint32_t key[kVertexBlock + shading::kBatchAlign];
  void light(Frame& frame, std::uint32_t first, int count, std::uint32_t material, VertexColors& out, float sign) {
    if (sign < 0)
      for (int i = 0; i < count; ++i) nx[i] = -nx[i], ny[i] = -ny[i], nz[i] = -nz[i];
    if (frame.shadows)
      for (int i = 0; i < count; ++i) key[i] = first + static_cast<std::uint32_t>(i);
    light_batch(frame, material, batch(count), nx, ny, nz, key);
    for (int i = 0; i < count; ++i) out[first + i] = {r[i], g[i], b[i]};
  }
};

// A run of vertices with one material (importers split meshes per material,
// so for meshes with per-triangle materials runs are long too).
std::uint32_t run_end(const std::vector<std::uint32_t>& vertex_material, std::uint32_t start, std::uint32_t last) {
  std::uint32_t end = start + 1;
  while (end < last && vertex_material[end] == vertex_material[start]) ++end;
  return end;
}

// What textured Phong pixels interpolate, per vertex (tangents in the
// world: shading::world_tangent).
void copy_texture_attributes(Frame& frame, const ObjectFrame& o, std::uint32_t first, std::uint32_t last) {
  const Mesh& mesh = *o.mesh;
  const glm::mat3 linear(o.model);
  const float handedness = shading::tangent_handedness(linear);
  for (std::uint32_t i = first; i < last; ++i) {
    const std::uint32_t v = o.vertex_base + i;
    frame.uv0[v] = i < mesh.uv0.size() ? mesh.uv0[i] : glm::vec2(0);
    frame.uv1[v] = i < mesh.uv1.size() ? mesh.uv1[i] : glm::vec2(0);
    const glm::vec4 t = i < mesh.tangents.size() ? mesh.tangents[i] : glm::vec4(1, 0, 0, 1);
    frame.world_tangent[v] = shading::world_tangent(linear, t, handedness);
    frame.vertex_color[v] = i < mesh.colors.size() ? mesh.colors[i] : glm::vec4(1);
  }
}

}  // namespace

void process_vertices(Frame& frame, const ObjectFrame& o, std::uint32_t first, std::uint32_t last,
                      const std::vector<std::uint32_t>& vertex_material) {
  const Mesh& mesh = *o.mesh;
  // Normals transform by the inverse transpose, so that they stay
  // perpendicular to the surface under non-uniform scale.
  const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(o.model));
  const bool gouraud = o.shading == ShadingMode::gouraud;
  const bool per_vertex_material = gouraud && !vertex_material.empty();
  VertexBatch lit;
  for (std::uint32_t start = first; start < last;) {
    std::uint32_t end = std::min<std::uint32_t>(last, start + kVertexBlock);
    if (per_vertex_material) end = std::min(end, run_end(vertex_material, start, last));
    const std::uint32_t v = o.vertex_base + start;
    const int count = static_cast<int>(end - start);
    transform_block({&mesh.positions[start], &mesh.normals[start], count, &o.mvp, &o.model, &normal_matrix,
                     frame.width, frame.height, &frame.screen[v],
                     v < frame.world_position.size() ? &frame.world_position[v] : nullptr,
                     v < frame.world_normal.size() ? &frame.world_normal[v] : nullptr, gouraud ? &lit : nullptr});
    if (gouraud) {
      const std::uint32_t material = per_vertex_material ? vertex_material[start] : o.material;
      lit.light(frame, v, count, material, frame.color_front, 1);
      if (frame.materials[material].double_sided) lit.light(frame, v, count, material, frame.color_back, -1);
    }
    start = end;
  }
  if (!frame.uv0.empty()) copy_texture_attributes(frame, o, first, last);
}

}  // namespace valgus::raster
