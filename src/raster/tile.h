#pragma once
// One screen tile's working memory. Rasterization first resolves visibility
// (nearest triangle per pixel, depth test LESS, in submission order) into the
// tile's depth and id buffers; only then is each visible pixel shaded, once.
// Shading after visibility gives the same image as shading every fragment
// that passes an early depth test, without paying for overdraw.
#include "raster/raster_triangle.h"
#include "raster/sample_buffers.h"
#include "raster/setup.h"
#include "raster/shadowed_lighting.h"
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

// What shading needs of a triangle that won pixels of the tile, gathered once
// so that the per-pixel loop makes no dependent lookups.
struct TileEntry {
  ShadingMode shading;
  bool back_face;
  std::uint32_t material;
  std::uint32_t vertex[3];  // frame vertex indices of the original triangle
  const ClipBary* bary;     // nullptr if not clipped
  BaryPlanes planes;
  glm::vec3 flat_color;     // flat shading: the triangle's one colour, lit by resolve_tile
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
  std::uint16_t pixel[kTileSize * kTileSize];  // tile-local pixel index
  int count = 0;
  std::uint32_t material = ~0u;
};

struct TileBuffers {
  static constexpr std::uint32_t kEmpty = SampleBuffers::kEmpty;
  float depth[kTileSize * kTileSize];
  std::uint32_t id[kTileSize * kTileSize];  // index into entries
  std::vector<TileEntry> entries;
  PhongPoints phong;
  std::uint32_t flat_entry[kTileSize * kTileSize];  // the entry each point of a flat batch lights
  float color[kTileSize * kTileSize * 3];  // shaded linear RGB, for 8-bit output
  SampleBuffers samples;                   // multisampling only
};

// Resolves visibility of the tile from every chunk's bin, in chunk order.
void rasterize_tile(const Frame& frame, const std::vector<SetupChunk>& chunks, int tile, const TileRect& rect,
                    TileBuffers& buffers);

}  // namespace valgus::raster
