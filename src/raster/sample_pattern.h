#pragma once
// Multisample positions (docs/design.md, "Multisampling and
// supersampling"): the standard patterns of Direct3D 10.1+
// (D3D11_STANDARD_MULTISAMPLE_PATTERN) as OpenGL reports and uses them
// (glGetMultisamplefv(GL_SAMPLE_POSITION): llvmpipe's 4x are these four
// points), that is measured in OpenGL's window coordinates, y up. The table
// is in 1/16 pixel from the pixel centre, x right, y up; window_offset()
// turns y over for the rasterizer's window coordinates (row 0 at the top).
// Every point lies on the 1/16 grid, so it is exact on the 1/256 grid.
#include "raster/raster_triangle.h"
#include "raster/transform.h"

#include <array>
#include <cstdint>

namespace valgus::raster {

inline constexpr int kMaxSamples = 16;

struct SampleOffset {
  std::int8_t x, y;  // 1/16 pixel from the centre
};

struct SamplePattern {
  int count;
  std::array<SampleOffset, kMaxSamples> offset;
};

// count 1, 2, 4, 8 or 16; anything else is not a standard pattern (nullptr).
inline const SamplePattern* standard_pattern(int count) {
  static constexpr SamplePattern one{1, {{{0, 0}}}};
  static constexpr SamplePattern two{2, {{{4, 4}, {-4, -4}}}};
  static constexpr SamplePattern four{4, {{{-2, -6}, {6, -2}, {-6, 2}, {2, 6}}}};
  static constexpr SamplePattern eight{
      8, {{{1, -3}, {-1, 3}, {5, 1}, {-3, -5}, {-5, 5}, {-7, -1}, {3, 7}, {7, -7}}}};
  static constexpr SamplePattern sixteen{16, {{{1, 1}, {-1, -3}, {-3, 2}, {4, -1}, {-5, -2}, {2, 5}, {5, 3}, {3, -5},
                                               {-2, 6}, {0, -7}, {-4, -6}, {-6, 4}, {-8, 0}, {7, -4}, {6, 7}, {-7, -8}}}};
  switch (count) {
    case 1: return &one;
    case 2: return &two;
    case 4: return &four;
    case 8: return &eight;
    case 16: return &sixteen;
    default: return nullptr;
  }
}

// Sample s's offset from the pixel centre in window coordinates (x right,
// y down), in 1/16 pixel.
struct WindowOffset {
  int x, y;
};
inline WindowOffset window_offset(const SamplePattern& p, int s) { return {p.offset[s].x, -p.offset[s].y}; }

// 1/16 pixel in the rasterizer's 1/256-pixel units.
inline std::int32_t subpixel_offset(int sixteenths) { return std::int32_t(sixteenths) * (kSubpixel / 16); }

// The triangle whose pixel centres are sample s of triangle t's pixels: t
// moved by minus the sample's offset (an integer move on the 1/256 grid),
// with the pixel box of the moved corners clamped to (x1, y1).
template <typename Corners>
Corners moved_to_sample(const Corners& t, const SamplePattern& pattern, int s, int x1, int y1) {
  Corners moved = t;
  const WindowOffset w = window_offset(pattern, s);
  const std::int32_t ox = subpixel_offset(w.x), oy = subpixel_offset(w.y);
  ScreenVertex v[3];
  for (int k = 0; k < 3; ++k) {
    moved.x[k] -= ox, moved.y[k] -= oy;
    v[k] = {moved.x[k], moved.y[k], 0, 0};
  }
  moved.box = pixel_box(v[0], v[1], v[2], x1, y1);
  return moved;
}

}  // namespace valgus::raster
