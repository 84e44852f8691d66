#include "raster/alpha_pass.h"

#include "raster/phong_run.h"
#include "raster/textured_pixel.h"
#include "raster/tile_interpolate.h"

#include <vector>

namespace valgus::raster {
namespace {

void set_planes(const RasterCorners& t, const TileRect& rect, BaryPlanes& planes) {
  const std::int64_t px = std::int64_t(rect.x0) * kSubpixel + kSubpixel / 2;
  const std::int64_t py = std::int64_t(rect.y0) * kSubpixel + kSubpixel / 2;
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    const std::int64_t value = edge_function(t.x[a], t.y[a], t.x[b], t.y[b], px, py);
    set_bary_plane(t, k, value, std::int64_t(t.y[b] - t.y[a]) * kSubpixel, -std::int64_t(t.x[b] - t.x[a]) * kSubpixel, 0,
                   0, planes);
  }
}

glm::vec4 base_color(const Frame& frame, const TileEntry& e, int dx, int dy) {
  return pixel_base_color(frame, frame.materials[e.material], e.vertex, barycentrics(e, dx, dy),
                          barycentrics(e, dx + 1, dy), barycentrics(e, dx, dy + 1));
}

}  // namespace

void alpha_triangle(const Frame& frame, const RasterCorners& t, TileEntry entry, const TileRect& rect,
                    TileBuffers& buf) {
  set_planes(t, rect, entry.planes);
  if (entry.shading == ShadingMode::gouraud) set_color_planes(frame, entry);
  const auto id = static_cast<std::uint32_t>(buf.entries.size());
  buf.entries.push_back(entry);
  const MaterialFrame& material = frame.materials[entry.material];
  if (material.alpha == AlphaMode::blend) {
    buf.blend.push_back({t, id, (t.z[0] + t.z[1] + t.z[2]) / 3});
    return;
  }
  bool won = false;
  for_each_covered(t, rect, [&](int x, int y, float z) {
    const int dx = x - rect.x0, dy = y - rect.y0, index = dy * kTileSize + dx;
    if (!(z < buf.depth[index]) || !shading::alpha_passes(*material.material, base_color(frame, buf.entries[id], dx, dy).w))
      return;
    buf.depth[index] = z;
    buf.id[index] = id;
    won = true;
  });
  if (!won) buf.entries.pop_back();
}

void masked_samples(const Frame& frame, const RasterCorners& t, TileEntry entry, const TileRect& rect,
                    const SamplePattern& pattern, TileBuffers& buf) {
  set_planes(t, rect, entry.planes);
  if (entry.shading == ShadingMode::gouraud) set_color_planes(frame, entry);
  const auto id = static_cast<std::uint32_t>(buf.entries.size());
  buf.entries.push_back(entry);
  const Material& material = *frame.materials[entry.material].material;
  // Per tile pixel: 0 not tested yet, 1 passes, 2 fails (one alpha test per pixel).
  std::uint8_t tested[kTileSize * kTileSize] = {};
  bool won = false;
  for (int s = 0; s < pattern.count; ++s) {
    const RasterCorners moved = moved_to_sample(t, pattern, s, rect.x1, rect.y1);
    float* depth = buf.samples.depth_plane(s);
    std::uint32_t* ids = buf.samples.id_plane(s);
    for_each_covered(moved, rect, [&](int x, int y, float z) {
      const int dx = x - rect.x0, dy = y - rect.y0, index = dy * kTileSize + dx;
      if (!(z < depth[index])) return;
      if (tested[index] == 0)
        tested[index] = shading::alpha_passes(material, base_color(frame, buf.entries[id], dx, dy).w) ? 1 : 2;
      if (tested[index] != 1) return;
      depth[index] = z;
      ids[index] = id;
      won = true;
    });
  }
  if (!won) buf.entries.pop_back();
}

void blend_samples(const Frame& frame, TileBuffers& buf, const TileRect& rect, const SamplePattern& pattern) {
  sort_back_to_front(buf);
  SampleBuffers& samples = buf.samples;
  const int n = pattern.count;
  // Per sample colours of the pixels a blend triangle reaches, started from
  // the resolved colour; per thread, grown once.
  thread_local std::vector<float> colour;
  colour.resize(SampleBuffers::kPlane * std::size_t(n) * 3);
  std::uint8_t started[kTileSize * kTileSize] = {};
  std::uint16_t covered[kTileSize * kTileSize] = {};  // bit s: sample s covered and in front
  for (const BlendTriangle& tri : buf.blend) {
    int x0 = rect.x1, y0 = rect.y1, x1 = rect.x0, y1 = rect.y0;  // the pixels met
    for (int s = 0; s < n; ++s) {
      const float* depth = samples.depth_plane(s);
      for_each_covered(moved_to_sample(tri.corners, pattern, s, rect.x1, rect.y1), rect, [&](int x, int y, float z) {
        const int index = (y - rect.y0) * kTileSize + (x - rect.x0);
        if (!(z < depth[index])) return;
        covered[index] = static_cast<std::uint16_t>(covered[index] | (1u << s));
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x + 1), y1 = std::max(y1, y + 1);
      });
    }
    const TileEntry& e = buf.entries[tri.entry];
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const int dx = x - rect.x0, dy = y - rect.y0, index = dy * kTileSize + dx;
        if (covered[index] == 0) continue;
        float* c = colour.data() + std::size_t(index) * std::size_t(n) * 3;
        if (!started[index]) {
          started[index] = 1;
          for (int s = 0; s < n; ++s) std::copy_n(samples.sum.data() + 3 * std::size_t(index), 3, c + 3 * s);
        }
        const glm::vec4 src = blend_entry_color(frame, e, rect, dx, dy);
        const float a = std::clamp(src.w, 0.0f, 1.0f);
        for (int s = 0; s < n; ++s)
          if (covered[index] & (1u << s))
            for (int k = 0; k < 3; ++k) c[3 * s + k] = a * src[k] + (1 - a) * c[3 * s + k];
        covered[index] = 0;
      }
  }
  // The box filter again, over the blended samples, in sample order.
  for (int index = 0; index < kTileSize * kTileSize; ++index) {
    if (!started[index]) continue;
    const float* c = colour.data() + std::size_t(index) * std::size_t(n) * 3;
    for (int k = 0; k < 3; ++k) {
      float sum = 0;
      for (int s = 0; s < n; ++s) sum += c[3 * s + k];
      samples.sum[3 * std::size_t(index) + k] = sum / float(n);
    }
  }
}

glm::vec4 textured_entry_color(const Frame& frame, const TileEntry& e, int dx, int dy) {
  const glm::vec3 b = barycentrics(e, dx, dy);
  if (e.shading == ShadingMode::phong) {
    const glm::vec3 p = interpolate(frame.world_position, e.vertex, b);
    const glm::vec3 n = glm::normalize(interpolate(frame.world_normal, e.vertex, b));
    return shade_textured_pixel(frame, frame.materials[e.material], e.vertex, b, barycentrics(e, dx + 1, dy),
                                barycentrics(e, dx, dy + 1), p, n, e.back_face);
  }
  const glm::vec3 lit = e.shading == ShadingMode::flat ? flat_color(e) : gouraud_color(e, dx, dy);
  const glm::vec4 base = base_color(frame, e, dx, dy);
  return {lit * glm::vec3(base), base.w};
}

void add_textured_run(const Frame& frame, const TileEntry& e, const TileRect& rect, int dx0, int dx1, int dy,
                      TexturedBatch& batch) {
  const int n = dx1 - dx0;
  const MaterialFrame& m = frame.materials[e.material];
  const PhongRun run{&e.planes, e.bary, e.vertex, false, dx0, dy, n, 0};
  // The texture inputs by the run kernel (the per-pixel textured_point's
  // bits), then into the batch's per-point records.
  constexpr std::size_t kLength = kTileSize + shading::kBatchAlign;
  alignas(64) float arrays[2 * 6 + 8][kLength];
  TextureRunArrays a;
  for (int k = 0; k < 12; ++k) a.uv[k / 6][k % 6] = arrays[k];
  for (int c = 0; c < 4; ++c) a.color[c] = arrays[12 + c], a.tangent[c] = arrays[16 + c];
  const bool uv1 = reads_uv1(*m.material);
  const glm::vec2* const uv[2] = {frame.uv0.data(), uv1 ? frame.uv1.data() : nullptr};
  interpolate_texture_run(run, uv, frame.vertex_color.data(), frame.world_tangent.data(), a);
  shading::TextureInputs* in = batch.inputs + batch.count;
  for (int k = 0; k < n; ++k) {
    for (int set = 0; set < (uv1 ? 2 : 1); ++set) {
      float* const* t = a.uv[set];
      in[k].set[set] = {{t[0][k], t[1][k]}, {t[2][k], t[3][k]}, {t[4][k], t[5][k]}};
    }
    in[k].vertex_color = {a.color[0][k], a.color[1][k], a.color[2][k], a.color[3][k]};
    in[k].tangent = {a.tangent[0][k], a.tangent[1][k], a.tangent[2][k], a.tangent[3][k]};
  }
  // Positions and front-side unit normals by the Phong run kernel and
  // normalize_normals (the scalar interpolate() and glm::normalize() bit for
  // bit), the positions straight into the batch.
  alignas(64) float nx[kLength], ny[kLength], nz[kLength];
  const int first = batch.count;
  interpolate_phong_runs(&run, 1, frame.world_position.data(), frame.world_normal.data(), batch.px + first,
                         batch.py + first, batch.pz + first, nx, ny, nz);
  normalize_normals(nx, ny, nz, static_cast<std::size_t>(n));
  const glm::vec3 g = frame.shadows ? geometric_normal(frame, e) : glm::vec3(0);  // read by shadow rays only
  for (int k = 0; k < n; ++k) {
    const int dx = dx0 + k;
    batch.add(e.material, {nx[k], ny[k], nz[k]}, e.back_face, g,
              static_cast<std::uint32_t>((rect.y0 + dy) * frame.width + rect.x0 + dx),
              static_cast<std::uint16_t>(dy * kTileSize + dx));
  }
}

glm::vec4 blend_entry_color(const Frame& frame, const TileEntry& e, const TileRect& rect, int dx, int dy) {
  if (!frame.shadows || e.shading != ShadingMode::phong) return textured_entry_color(frame, e, dx, dy);
  // A batch of one: blend pixels are few, and each is shaded once per
  // covering blend triangle; per thread, so no allocation per pixel.
  thread_local TexturedBatch one;
  one.count = 0;
  add_textured_run(frame, e, rect, dx, dx + 1, dy, one);
  light_textured_batch(frame, one);
  return {one.r[0], one.g[0], one.b[0], one.alpha[0]};
}

}  // namespace valgus::raster
