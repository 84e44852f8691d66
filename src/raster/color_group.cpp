// Picks the widest colour group kernel the CPU runs.
#include "raster/color_group.h"

#include "shading/simd_level.h"

namespace valgus::raster {

bool color_group_avx512(const TileEntry*, const std::uint32_t*, int, int, float*, bool);
bool color_group_avx2(const TileEntry*, const std::uint32_t*, int, int, float*, bool);
bool color_group_baseline(const TileEntry*, const std::uint32_t*, int, int, float*, bool);

bool color_group(const TileEntry* entries, const std::uint32_t* ids, int lx, int ly, float* rgb, bool all_plain) {
  using Copy = bool (*)(const TileEntry*, const std::uint32_t*, int, int, float*, bool);
  static const Copy copy = [] {
    switch (shading::simd_level()) {
      case shading::SimdLevel::avx512: return color_group_avx512;
      case shading::SimdLevel::avx2: return color_group_avx2;
      default: return color_group_baseline;
    }
  }();
  return copy(entries, ids, lx, ly, rgb, all_plain);
}

}  // namespace valgus::raster
