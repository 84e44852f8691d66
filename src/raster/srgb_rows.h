#pragma once
// Encoding of shaded linear RGB to 8-bit sRGB codes, SIMD-wide
// (image/srgb_code.h's exact table lookup, 8 or 16 values at a time).
#include <cstddef>
#include <cstdint>

namespace valgus::raster {

// out[i] = srgb_encode_8bit(in[i]) for i < n.
void encode_srgb(const float* in, std::size_t n, std::uint8_t* out);

}  // namespace valgus::raster
