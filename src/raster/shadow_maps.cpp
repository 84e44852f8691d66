#include "raster/shadow_maps.h"

#include "geometry/geometry_key.h"
#include "raster/pipeline.h"
#include "raster/tile.h"
#include "raster/transform.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

namespace valgus::raster {
namespace {

struct LightMaps {
  bool casts = false;
  std::vector<LightProjection> projections;  // 0, 1 or 6 (a cube, in cube_face order)
  std::vector<std::vector<float>> depth;     // per map, size x size window depths, row 0 at the top
};

}  // namespace

int shadow_map_count(const std::vector<Light>& lights, bool all_shadows) {
  int count = 0;
  for (const Light& l : lights)
    if (all_shadows || l.shadows) count += maps_for(l);
  return count;
}

struct ShadowMaps::Impl {
  Impl(bool all, int n, int threads)
      : all_shadows(all), size(n), arena(threads > 0 ? threads : tbb::task_arena::automatic) {}
  bool all_shadows;
  int size;
  tbb::task_arena arena;
  Pipeline pipeline;
  tbb::enumerable_thread_specific<std::unique_ptr<TileBuffers>> tile_buffers;
  std::vector<LightMaps> lights;
  GeometryKey key;  // what the maps were rendered from

  // The rasterizer's depth pass from a light: the same vertex stage,
  // setup, clipping, fill rule and depth interpolation as the camera's
  // image, with nothing shaded; each tile's depths copied into the map.
  void render_depth(const Scene& scene, const LightProjection& projection, std::vector<float>& depth) {
    depth.resize(static_cast<std::size_t>(size) * size);
    const TileGrid grid = TileGrid::of(size, size);
    pipeline.vertex_stage(scene, {projection.view_projection, glm::vec3(0), size, size, true, nullptr});
    pipeline.setup_stage(grid);
    tbb::parallel_for(0, grid.count(), [&](int tile) {
      std::unique_ptr<TileBuffers>& buffers = tile_buffers.local();
      if (!buffers) buffers = std::make_unique<TileBuffers>();
      const TileRect rect = tile_rect(grid, tile);
      rasterize_tile(pipeline.frame, pipeline.chunks, tile, rect, *buffers);
      for (int y = rect.y0; y < rect.y1; ++y)
        std::copy_n(buffers->depth + (y - rect.y0) * kTileSize, rect.width(),
                    depth.data() + static_cast<std::size_t>(y) * size + rect.x0);
    });
  }

  // 1 where the point (biased towards the light) is nearer the light than
  // every texel of the filter's 4 x 4 footprint, 0 where it is farther
  // than all, else the bilinear-weighted fraction of lit taps.
  float filtered(const std::vector<float>& depth, const glm::vec3& win) const {
    // Texel (i, j) has its centre at (i + 1/2, j + 1/2), as pixels do.
    const float u = win.x - 0.5f, v = win.y - 0.5f;
    const float fu = std::floor(u), fv = std::floor(v);
    const int i0 = static_cast<int>(fu), j0 = static_cast<int>(fv);
    const float a = u - fu, b = v - fv;
    // 3 x 3 bilinear taps one texel apart: texels i0 - 1 ... i0 + 2 weighted
    // (1 - a, 1, 1, a) / 3 per axis.
    const float wu[4] = {1.0f - a, 1.0f, 1.0f, a}, wv[4] = {1.0f - b, 1.0f, 1.0f, b};
    float shadowed = 0;
    int count = 0;
    for (int y = 0; y < 4; ++y) {
      const int j = j0 - 1 + y;
      if (j < 0 || j >= size) continue;  // outside the map: lit
      const float* row = depth.data() + static_cast<std::size_t>(j) * size;
      for (int x = 0; x < 4; ++x) {
        const int i = i0 - 1 + x;
        if (i < 0 || i >= size || win.z <= row[i]) continue;
        shadowed += wu[x] * wv[y];
        ++count;
      }
    }
    if (count == 0) return 1.0f;
    if (count == 16) return 0.0f;
    return std::clamp(1.0f - shadowed / 9.0f, 0.0f, 1.0f);
  }
};

ShadowMaps::ShadowMaps(bool all_shadows, int size, int threads)
    : impl_(std::make_unique<Impl>(all_shadows, size, threads)) {}
ShadowMaps::~ShadowMaps() = default;

int ShadowMaps::update(const Scene& scene) {
  Impl& m = *impl_;
  // A map is rendered again only if the geometry or its projection changed:
  // a moving camera refits a directional light's map (and re-renders it
  // when the fit moved) but leaves spot and point maps as they are.
  GeometryKey key = GeometryKey::of(scene);
  const bool same_geometry = key == m.key;
  m.key = std::move(key);
  m.lights.resize(scene.lights.size());
  const Box bounds = world_bounds(scene);
  if (bounds.empty()) {  // nothing to cast a shadow
    m.lights.assign(scene.lights.size(), {});
    return 0;
  }
  const Box visible = visible_bounds(scene, bounds);
  int rendered = 0;
  for (std::size_t k = 0; k < scene.lights.size(); ++k) {
    const Light& light = scene.lights[k];
    LightMaps& maps = m.lights[k];
    maps.casts = m.all_shadows || light.shadows;
    if (!maps.casts) {
      maps = {};
      continue;
    }
    std::vector<LightProjection> projections = light_projections(light, visible, bounds, m.size);
    const bool same_view =
        projections.size() == maps.projections.size() &&
        std::equal(projections.begin(), projections.end(), maps.projections.begin(),
                   [](const LightProjection& a, const LightProjection& b) { return a.view_projection == b.view_projection; });
    maps.projections = std::move(projections);
    if (same_geometry && same_view) continue;
    maps.depth.resize(maps.projections.size());
    m.arena.execute([&] {
      for (std::size_t f = 0; f < maps.projections.size(); ++f) m.render_depth(scene, maps.projections[f], maps.depth[f]);
    });
    rendered += static_cast<int>(maps.projections.size());
  }
  return rendered;
}

const std::vector<LightProjection>& ShadowMaps::projections(std::size_t light) const {
  return impl_->lights[light].projections;
}

bool ShadowMaps::any() const {
  for (const LightMaps& l : impl_->lights)
    if (l.casts) return true;
  return false;
}

void ShadowMaps::evaluate(std::span<const shading::PreparedLight> lights, const shading::ShadowBatch& b) const {
  const Impl& m = *impl_;
  for (std::size_t k = 0; k < lights.size(); ++k) {
    float* visible = b.visible + k * b.stride;
    const LightMaps* maps = k < m.lights.size() ? &m.lights[k] : nullptr;
    if (!maps || !maps->casts || maps->projections.empty()) {
      std::fill_n(visible, b.count, 1.0f);
      continue;
    }
    const bool cube = maps->projections.size() == 6;
    for (std::size_t i = 0; i < b.count; ++i) {
      const glm::vec3 p(b.px[i], b.py[i], b.pz[i]), n(b.nx[i], b.ny[i], b.nz[i]), g(b.gx[i], b.gy[i], b.gz[i]);
      const shading::Incidence in = shading::incidence(lights[k], p);
      // As for rays: nothing to look up where the light gives nothing.
      if (in.scale <= 0.0f || glm::dot(n, in.l) <= 0.0f) {
        visible[i] = 0.0f;
        continue;
      }
      const std::size_t face = cube ? static_cast<std::size_t>(cube_face(p - lights[k].position)) : 0;
      const LightProjection& projection = maps->projections[face];
      // Slope-scaled bias: a surface at angle theta to the light changes
      // depth by tan(theta) per texel across the map.
      const float c = glm::dot(g, in.l);
      const float slope = c > 0.0f ? std::min(std::sqrt(std::max(0.0f, 1.0f - c * c)) / c, kMaxSlope) : kMaxSlope;
      const glm::mat4& vp = projection.view_projection;
      const float w = (vp * glm::vec4(p, 1.0f)).w;
      const float bias = projection.texel(w) * (kConstantBias + kSlopeBias * slope);
      // Moving along l keeps the point on its line to the light, so only
      // its depth changes, not the texels it reads.
      const glm::vec4 clip = vp * glm::vec4(p + bias * in.l, 1.0f);
      if (clip.w <= 0.0f) {
        visible[i] = 1.0f;
        continue;
      }
      visible[i] = m.filtered(maps->depth[face], ndc_to_window(glm::vec3(clip) / clip.w, m.size, m.size));
    }
  }
}

}  // namespace valgus::raster
