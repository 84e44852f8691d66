#pragma once
// The linear value of each 8-bit sRGB code, decoded once: passes that blend
// into an 8-bit frame after it is encoded (outlines, contour labels) decode
// the pixel with it, blend in linear light and encode again.
#include <valgus/image.h>

#include <array>

namespace valgus::raster {

inline const std::array<float, 256>& srgb_decode_table() {
  static const std::array<float, 256> linear = [] {
    std::array<float, 256> t{};
    for (int c = 0; c < 256; ++c) t[c] = srgb_decode(float(c) / 255.0f);
    return t;
  }();
  return linear;
}

}  // namespace valgus::raster
