#pragma once
// A grayscale PNG read as a height map: 16-bit samples (or 8-bit ones) as
// heights in [0, 1] (code / 65535, or code / 255), row 0 at the top. The
// codes are taken as they are, not sRGB-decoded: a height map stores
// numbers, not light.
#include <cstdint>
#include <string>
#include <vector>

namespace valgus {

struct HeightMap {
  int width = 0, height = 0;
  std::vector<float> samples;  // row-major, row 0 at the top
};

inline constexpr int kMaxHeightMapSide = 4096;

// Throws valgus::Error "path: ..." for unreadable files or files over
// max_bytes, colour PNGs, and sides under 2 or over kMaxHeightMapSide
// (checked from the header, before the samples are allocated).
HeightMap read_height_png(const std::string& path, std::uint64_t max_bytes);

}  // namespace valgus
