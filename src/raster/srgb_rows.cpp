// Picks the widest sRGB encoding kernel the CPU runs.
#include "raster/srgb_rows.h"

#include "shading/simd_level.h"

namespace valgus::raster {

void encode_srgb_avx512(const float*, std::size_t, std::uint8_t*);
void encode_srgb_avx2(const float*, std::size_t, std::uint8_t*);
void encode_srgb_baseline(const float*, std::size_t, std::uint8_t*);

void encode_srgb(const float* in, std::size_t n, std::uint8_t* out) {
  switch (shading::simd_level()) {
    case shading::SimdLevel::avx512: return encode_srgb_avx512(in, n, out);
    case shading::SimdLevel::avx2: return encode_srgb_avx2(in, n, out);
    default: return encode_srgb_baseline(in, n, out);
  }
}

}  // namespace valgus::raster
