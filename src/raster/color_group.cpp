// Picks the widest colour group kernel the CPU runs.
#include "raster/color_group.h"

#include "shading/simd_level.h"

namespace valgus::raster {

std::uint32_t color_groups_avx512(const TileEntry*, const std::uint32_t*, int, int, float*, bool);
std::uint32_t color_groups_avx2(const TileEntry*, const std::uint32_t*, int, int, float*, bool);
std::uint32_t color_groups_baseline(const TileEntry*, const std::uint32_t*, int, int, float*, bool);

std::uint32_t color_groups(const TileEntry* entries, const std::uint32_t* ids, int width, int ly, float* rgb,
                           bool all_plain) {
  using Copy = std::uint32_t (*)(const TileEntry*, const std::uint32_t*, int, int, float*, bool);
  static const Copy copy = [] {
    switch (shading::simd_level()) {
      case shading::SimdLevel::avx512: return color_groups_avx512;
      case shading::SimdLevel::avx2: return color_groups_avx2;
      default: return color_groups_baseline;
    }
  }();
  return copy(entries, ids, width, ly, rgb, all_plain);
}

}  // namespace valgus::raster
