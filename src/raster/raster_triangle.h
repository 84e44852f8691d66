#pragma once
// What the rasterizer works on: projected vertices, the pieces clipping
// makes, and the exact integer edge functions with the fill rule.
#include <glm/glm.hpp>

#include <array>
#include <climits>
#include <cstdint>

namespace valgus::raster {

// Sub-pixel precision of the rasterizer: vertices snap to 1/256 pixel.
inline constexpr int kSubpixelBits = 8;
inline constexpr int kSubpixel = 1 << kSubpixelBits;

// The x of a vertex outside the view volume: lets the setup kernel tell
// such vertices by their position alone (a valid x lies within the guard
// band, far from it).
inline constexpr std::int32_t kOutsideX = INT32_MIN;

// A vertex after projection: snapped 24.8 window coordinates, depth and
// 1/w, valid when outcode is 0 (in front of the camera, inside the guard
// band); triangles with a vertex outside go through clipping instead.
// 16 bytes, four to a cache line: an outside vertex has no window position,
// so x marks it (kOutsideX) and y holds its outcode.
struct ScreenVertex {
  std::int32_t x, y;  // x == kOutsideX exactly when the outcode is not 0; then y is the outcode
  float z;      // window depth in [0, 1] (0 outside)
  float inv_w;  // 1 / w_clip, for perspective-correct interpolation (0 outside)
  std::uint32_t outcode() const { return x == kOutsideX ? static_cast<std::uint32_t>(y) : 0u; }
};

// Barycentric coordinates, in the original triangle, of a clipped
// sub-triangle's three vertices.
using ClipBary = std::array<glm::vec3, 3>;

// A sub-triangle made by clipping, in raster order (back faces already
// swapped), with its vertices' places in the original triangle and where the
// original came from. Unclipped triangles are not stored at all: the bins
// name them and the rasterizer re-reads their vertices.
struct ClippedTriangle {
  ScreenVertex v[3];
  ClipBary bary;
  std::uint32_t object;
  std::uint32_t triangle;  // index in the object's mesh
  bool back_face;
};

// Edge function of the edge a -> b at p: twice the signed area of (a, b, p),
// signed so that, with window y pointing down, it is positive inside a
// triangle that is counter-clockwise in NDC (y up), i.e. front-facing.
inline std::int64_t edge_function(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by,
                                  std::int64_t px, std::int64_t py) {
  return (by - ay) * (px - ax) - (bx - ax) * (py - ay);
}

// Top-left fill rule in window coordinates (y down, row 0 at the top): a
// pixel centre exactly on an edge belongs to the triangle only if the edge is
// a top edge (horizontal, interior below it: it runs right to left with this
// winding) or a left edge (interior to its right: it runs downwards).
// Returns the bias added to the edge function before testing >= 0.
inline std::int64_t fill_rule_bias(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by) {
  const std::int64_t dx = bx - ax, dy = by - ay;
  const bool top_left = dy > 0 || (dy == 0 && dx < 0);
  return top_left ? 0 : -1;
}

// Whether any pixel centre (i + 1/2, j + 1/2) with x0 <= i <= x1 and
// y0 <= j <= y1 belongs to the triangle a, b, c given in raster order
// (positive area): the rasterizer's edge tests with the fill rule, for a
// triangle at most a few pixels across, whose edge functions relative to
// its own vertices then fit in 32 bits (|E| < 2^31 while it spans less than
// 128 pixels).
inline bool covers_any_centre(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, int x0, int y0,
                              int x1, int y1) {
  const ScreenVertex* v[3] = {&a, &b, &c};
  const std::int32_t ox = x0 * kSubpixel + kSubpixel / 2, oy = y0 * kSubpixel + kSubpixel / 2;
  std::int32_t e[3], sx[3], sy[3];
  for (int k = 0; k < 3; ++k) {
    const ScreenVertex& p = *v[(k + 1) % 3];
    const ScreenVertex& q = *v[(k + 2) % 3];
    const std::int32_t dx = q.x - p.x, dy = q.y - p.y;
    e[k] = dy * (ox - p.x) - dx * (oy - p.y) + ((dy > 0 || (dy == 0 && dx < 0)) ? 0 : -1);
    sx[k] = dy * kSubpixel;
    sy[k] = -dx * kSubpixel;
  }
  for (int y = y0; y <= y1; ++y) {
    std::int32_t w0 = e[0], w1 = e[1], w2 = e[2];
    for (int x = x0; x <= x1; ++x) {
      if ((w0 | w1 | w2) >= 0) return true;
      w0 += sx[0], w1 += sx[1], w2 += sx[2];
    }
    e[0] += sy[0], e[1] += sy[1], e[2] += sy[2];
  }
  return false;
}

}  // namespace valgus::raster
