#pragma once
// glTF alpha modes in the rasterizer (docs/shading.md, "Alpha"). Opaque
// triangles take the rasterizer's visibility pass unchanged. A MASK
// triangle is depth-tested in the same pass, in submission order, but a
// pixel is written only where its alpha (pixel_base_color) reaches the
// cutoff. A BLEND triangle is only recorded there; after the opaque
// surfaces are shaded, blend_tile draws the tile's blend triangles back to
// front (mean window depth of each triangle, a stable sort), depth-tested
// against the opaque depth without writing it, each pixel composited as
// OpenGL's glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), as the Khronos
// Sample Viewer does.
#include "raster/sample_pattern.h"
#include "raster/tile.h"
#include "raster/tile_interpolate.h"

#include <algorithm>
#include <cstdint>

namespace valgus::raster {

// A non-opaque triangle met in the tile's bins. `entry` is the triangle's
// entry without planes; they are computed here.
void alpha_triangle(const Frame& frame, const RasterCorners& t, TileEntry entry, const TileRect& rect,
                    TileBuffers& buf);

// A MASK triangle of a multisampled frame: each covered sample is depth
// tested and written as the one-sample rasterizer does it (the triangle
// moved by minus the sample's offset), but only in pixels where the alpha
// at the pixel centre, where the pixel is shaded, reaches the cutoff: the
// alpha test of a fragment shader applied to its covered samples, as
// OpenGL does without alpha-to-coverage (docs/shading.md, "Alpha").
void masked_samples(const Frame& frame, const RasterCorners& t, TileEntry entry, const TileRect& rect,
                    const SamplePattern& pattern, TileBuffers& buf);

// The colour and alpha of pixel (dx, dy) of the tile of a textured entry
// (one whose material has texture maps or an alpha mode), in its object's
// shading mode: Phong pixels as textured_pixel.h shades them; flat and
// Gouraud pixels take the lit colour of the triangle or of its interpolated
// vertices times the pixel's base colour (GL_MODULATE, docs/shading.md).
glm::vec4 textured_entry_color(const Frame& frame, const TileEntry& e, int dx, int dy);

// Adds pixel (dx, dy) of the tile `rect`, a textured Phong pixel of entry
// e, to `batch`, whose maps are read when it is lit (textured_shadows.h).
void add_textured_pixel(const Frame& frame, const TileEntry& e, const TileRect& rect, int dx, int dy,
                        TexturedBatch& batch);

// textured_entry_color for a blend pixel of the tile `rect`, shadowed as
// opaque pixels are when the frame has shadows (its Phong pixels through the shadowed
// textured batch, textured_shadows.h; flat and Gouraud colours already carry
// their shadows).
glm::vec4 blend_entry_color(const Frame& frame, const TileEntry& e, const TileRect& rect, int dx, int dy);

// Calls f(x, y, z) for each pixel of the tile whose centre the triangle
// covers (the rasterizer's edge tests and fill rule), z its window depth.
template <typename F>
void for_each_covered(const RasterCorners& t, const TileRect& rect, F&& f) {
  const int x0 = std::max(t.box.min_x, rect.x0), x1 = std::min(t.box.max_x + 1, rect.x1);
  const int y0 = std::max(t.box.min_y, rect.y0), y1 = std::min(t.box.max_y + 1, rect.y1);
  const std::int64_t bias1 = fill_rule_bias(t.x[2], t.y[2], t.x[0], t.y[0]);
  const std::int64_t bias2 = fill_rule_bias(t.x[0], t.y[0], t.x[1], t.y[1]);
  const std::int64_t bias0 = fill_rule_bias(t.x[1], t.y[1], t.x[2], t.y[2]);
  const float dz1 = static_cast<float>((t.z[1] - t.z[0]) * t.inv_area2);
  const float dz2 = static_cast<float>((t.z[2] - t.z[0]) * t.inv_area2);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::int64_t px = std::int64_t(x) * kSubpixel + kSubpixel / 2, py = std::int64_t(y) * kSubpixel + kSubpixel / 2;
      const std::int64_t e0 = edge_function(t.x[1], t.y[1], t.x[2], t.y[2], px, py);
      const std::int64_t e1 = edge_function(t.x[2], t.y[2], t.x[0], t.y[0], px, py);
      const std::int64_t e2 = edge_function(t.x[0], t.y[0], t.x[1], t.y[1], px, py);
      if (((e0 + bias0) | (e1 + bias1) | (e2 + bias2)) < 0) continue;
      f(x, y, t.z[0] + float(e1) * dz1 + float(e2) * dz2);
    }
}

// The tile's blend triangles back to front (stable: ties keep submission order).
inline void sort_back_to_front(TileBuffers& buf) {
  std::stable_sort(buf.blend.begin(), buf.blend.end(),
                   [](const BlendTriangle& a, const BlendTriangle& b) { return a.depth > b.depth; });
}

// Blending in a multisampled tile, after its resolve (buf.samples.sum,
// linear): each blend triangle, back to front, is shaded once per pixel at
// the pixel centre and composited over each sample it covers that passes
// that sample's opaque depth (LESS, no depth write), as GL blends one
// fragment colour into its covered samples; the pixel is then the mean of
// its samples again. A pixel's samples start from its resolved colour, so
// where its opaque samples differ (an opaque edge under a blended surface)
// their mean stands in for each.
void blend_samples(const Frame& frame, TileBuffers& buf, const TileRect& rect, const SamplePattern& pattern);

template <typename Pixels>
void blend_tile(const Frame& frame, TileBuffers& buf, const TileRect& rect, Pixels& out) {
  sort_back_to_front(buf);
  for (const BlendTriangle& tri : buf.blend) {
    const TileEntry& e = buf.entries[tri.entry];
    for_each_covered(tri.corners, rect, [&](int x, int y, float z) {
      const int dx = x - rect.x0, dy = y - rect.y0, index = dy * kTileSize + dx;
      if (!(z < buf.depth[index])) return;
      const glm::vec4 src = blend_entry_color(frame, e, rect, dx, dy);
      const float a = std::clamp(src.w, 0.0f, 1.0f);
      std::uint32_t& id = buf.id[index];
      const glm::vec3 dst = id == TileBuffers::kEmpty ? frame.background : out.get(x, y);
      out.put(x, y, a * glm::vec3(src) + (1 - a) * dst);
      if (id == TileBuffers::kEmpty) id = tri.entry;  // shaded now: no longer background
    });
  }
}

}  // namespace valgus::raster
