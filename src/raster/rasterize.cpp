// Picks the widest rasterizer the CPU runs.
#include "raster/tile.h"

#include "shading/simd_level.h"

namespace valgus::raster {

using RasterizeTile = void(const Frame&, const std::vector<SetupChunk>&, int, const TileRect&, TileBuffers&);
RasterizeTile rasterize_tile_avx512, rasterize_tile_avx2, rasterize_tile_baseline;

void rasterize_tile(const Frame& frame, const std::vector<SetupChunk>& chunks, int tile, const TileRect& rect,
                    TileBuffers& buffers) {
  switch (shading::simd_level()) {
    case shading::SimdLevel::avx512: return rasterize_tile_avx512(frame, chunks, tile, rect, buffers);
    case shading::SimdLevel::avx2: return rasterize_tile_avx2(frame, chunks, tile, rect, buffers);
    default: return rasterize_tile_baseline(frame, chunks, tile, rect, buffers);
  }
}

}  // namespace valgus::raster
