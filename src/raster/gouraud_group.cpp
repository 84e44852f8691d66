// Picks the widest Gouraud group kernel the CPU runs.
#include "raster/gouraud_group.h"

#include "shading/simd_level.h"

namespace valgus::raster {

bool gouraud_group_avx512(const TileEntry*, const std::uint32_t*, int, int, float*);
bool gouraud_group_avx2(const TileEntry*, const std::uint32_t*, int, int, float*);
bool gouraud_group_baseline(const TileEntry*, const std::uint32_t*, int, int, float*);

bool gouraud_group(const TileEntry* entries, const std::uint32_t* ids, int lx, int ly, float* rgb) {
  using Copy = bool (*)(const TileEntry*, const std::uint32_t*, int, int, float*);
  static const Copy copy = [] {
    switch (shading::simd_level()) {
      case shading::SimdLevel::avx512: return gouraud_group_avx512;
      case shading::SimdLevel::avx2: return gouraud_group_avx2;
      default: return gouraud_group_baseline;
    }
  }();
  return copy(entries, ids, lx, ly, rgb);
}

}  // namespace valgus::raster
