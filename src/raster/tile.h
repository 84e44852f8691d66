#pragma once
// One screen tile's working memory. Rasterization first resolves visibility
// (nearest triangle per pixel, depth test LESS, in submission order) into the
// tile's depth and id buffers; only then is each visible pixel shaded, once.
// Shading after visibility gives the same image as shading every fragment
// that passes an early depth test, without paying for overdraw.
#include "memory/default_init_allocator.h"
#include "raster/raster_triangle.h"
#include "raster/sample_buffers.h"
#include "raster/setup.h"
#include "raster/transform.h"
#include "raster/shadowed_lighting.h"
#include "raster/textured_shadows.h"
#include "shading/batch.h"

#include <cstdint>
#include <vector>

namespace valgus::raster {

// Perspective-correct barycentrics as planes over the tile: q_k = lambda_k / w_k
// is affine in window space, so q_k(dx, dy) = c + gx dx + gy dy with (dx, dy)
// the pixel offset from the tile's first pixel, and b_k = q_k / (q0 + q1 + q2).
struct BaryPlanes {
  float c[3], gx[3], gy[3];
};

// Gouraud shading's colour over the tile: C = sum_k b_k C_k with b_k = q_k / Q
// and Q = q0 + q1 + q2, so Q C = sum_k q_k C_k is affine in window space like
// the q_k. Planes of (Q r, Q g, Q b, Q), set by the rasterizer when it makes
// the entry (set_color_planes in tile_interpolate.h, or lane-wise for small
// triangles), where it has just read the triangle's vertices: a pixel then
// evaluates four planes and divides, instead of three planes, the
// barycentrics and three vertex colours read through the entry's vertex
// indices from frame-wide arrays (cache misses in tile order).
struct ColorPlanes {
  float c[4], gx[4], gy[4];
};

// What shading needs of a triangle that won pixels of the tile, gathered once
// so that the per-pixel loop makes no dependent lookups.
struct TileEntry {
  ShadingMode shading;
  bool back_face;
  // Its pixels' colour is `color` alone (Gouraud, or flat once lit), the
  // material untextured: color_group.h may colour them.
  bool plain_color;
  std::uint32_t material;
  std::uint32_t vertex[3];  // frame vertex indices of the original triangle
  const ClipBary* bary;     // nullptr if not clipped
  // Left zero by the small-triangle batch for an untextured Gouraud or flat
  // entry of a frame that is not stylised: nothing reads them there (its
  // pixels take the colour planes, a flat one lit from its vertices; only
  // Phong, textured, alpha and stylised pixels interpolate barycentrics).
  BaryPlanes planes;
  // Gouraud shading; flat shading once lit by resolve_tile: constant planes
  // of the triangle's one colour (flat_color()).
  ColorPlanes color;
};

// A lit flat entry's colour: (c + 0 fx + 0 fy) / 1, its planes' c exactly.
inline glm::vec3 flat_color(const TileEntry& e) { return {e.color.c[0], e.color.c[1], e.color.c[2]}; }

// Moves every plane of the entry by (ox, oy) pixels: the pixel centre then
// evaluates what (dx + ox, dy + oy) did (multisampling's centroid).
inline void move_planes(TileEntry& e, float ox, float oy) {
  for (int k = 0; k < 3; ++k) e.planes.c[k] += e.planes.gx[k] * ox + e.planes.gy[k] * oy;
  for (int k = 0; k < 4; ++k) e.color.c[k] += e.color.gx[k] * ox + e.color.gy[k] * oy;
}

// A triangle as the rasterizer walks it: snapped window-space vertices in
// raster order (positive area).
struct RasterCorners {
  std::int32_t x[3], y[3];
  float z[3], inv_w[3];
  double inv_area2;  // 1 / (twice the area), positive
  PixelBox box;
  bool back_face;
  const ClipBary* bary;  // nullptr if not clipped

  // Which original vertex raster vertex k interpolates from: a back face is
  // rasterized with vertices 1 and 2 swapped, so that its edge functions are
  // positive inside; a clipped piece's bary is in raster order already.
  int source_vertex(int k) const { return back_face && !bary && k ? 3 - k : k; }
};

// Raster vertex k's barycentric plane over the tile: q_k = lambda_k / w_k =
// E_k / (2A w_k), from the unbiased edge value `value` of the edge opposite
// k at the pixel (ox, oy) of the tile (in pixels from its first) and the
// edge's steps per pixel, moved back to the tile's first pixel. Planes are
// stored in the order of the vertices they interpolate from.
inline void set_bary_plane(const RasterCorners& t, int k, std::int64_t value, std::int64_t step_x, std::int64_t step_y,
                           int ox, int oy, BaryPlanes& planes) {
  const double scale = t.inv_area2 * t.inv_w[k];
  const double gx = double(step_x) * scale, gy = double(step_y) * scale;
  const int j = t.source_vertex(k);
  planes.c[j] = float(double(value) * scale - gx * ox - gy * oy);
  planes.gx[j] = float(gx);
  planes.gy[j] = float(gy);
}

// A blended triangle of the tile, drawn after the opaque ones (alpha_pass.h).
struct BlendTriangle {
  RasterCorners corners;
  std::uint32_t entry;  // its TileEntry
  float depth;          // sort key: mean window depth of its corners
};

struct TileRect {
  int x0, y0, x1, y1;  // pixels, end exclusive
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

inline TileRect tile_rect(const TileGrid& grid, int tile) {
  const int tx = tile % grid.tiles_x, ty = tile / grid.tiles_x;
  const int x0 = tx * kTileSize, y0 = ty * kTileSize;
  return {x0, y0, std::min(x0 + kTileSize, grid.width), std::min(y0 + kTileSize, grid.height)};
}

// Per-pixel Phong shading gathers the tile's visible points of one material
// into structure-of-arrays form and lights them SIMD-wide (shading/batch.h).
struct PhongPoints : shading::PointArrays<kTileSize * kTileSize>, ShadowInputs<kTileSize * kTileSize> {
  std::uint16_t pixel[kTileSize * kTileSize + 16];  // tile-local pixel index (padded: written 16 at a time)
  int count = 0;
  std::uint32_t material = ~0u;
};

struct TileBuffers {
  static constexpr std::uint32_t kEmpty = SampleBuffers::kEmpty;
  // Both planes padded by 16 values (kPlanePad, the samples' planes' too):
  // the resolve compares a row's ids 16 at a time past its end, and the
  // depth test may rewrite a whole vector of a row starting in the last one
  // (rasterize_kernel.h, DepthTestRow).
  static constexpr int kPlanePad = static_cast<int>(SampleBuffers::kPlanePad);
  float depth[kTileSize * kTileSize + kPlanePad]{};
  std::uint32_t id[kTileSize * kTileSize + kPlanePad]{};  // index into entries, per pixel
  // Grown without zeroing (memory/default_init_allocator.h): whoever adds
  // an entry writes every field.
  std::vector<TileEntry, memory::DefaultInitAllocator<TileEntry>> entries;
  std::vector<BlendTriangle> blend;  // in submission order until sorted back to front
  PhongPoints phong;
  TexturedBatch textured;  // textured Phong pixels awaiting their lighting (textured_shadows.h)
  std::uint32_t flat_entry[kTileSize * kTileSize];  // the entry each point of a flat batch lights
  float color[kTileSize * kTileSize * 3];  // shaded linear RGB, for 8-bit output
  SampleBuffers samples;                   // multisampling only
};

// Resolves visibility of the tile from every chunk's bin, in chunk order.
void rasterize_tile(const Frame& frame, const std::vector<SetupChunk>& chunks, int tile, const TileRect& rect,
                    TileBuffers& buffers);

}  // namespace valgus::raster
