#pragma once
// Viewport conventions (docs/design.md): OpenGL's. The camera matrices are
// geometry/camera.h's, shared with the ray tracer; the viewport puts pixel
// (i, j)'s centre at (i + 0.5, j + 0.5) with row 0 at the top of the image.
#include "geometry/camera.h"
#include "raster/raster_triangle.h"

#include <valgus/scene.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace valgus::raster {

// NDC -> window coordinates in pixels (y down, row 0 at the top); depth maps
// [-1, 1] to [0, 1] as glDepthRange(0, 1) does.
inline glm::vec3 ndc_to_window(const glm::vec3& ndc, int width, int height) {
  return {(ndc.x * 0.5f + 0.5f) * width, (0.5f - ndc.y * 0.5f) * height, ndc.z * 0.5f + 0.5f};
}

// Perspective divide, viewport and snapping of a clip-space vertex with w > 0.
// Rounds to nearest (ties to even) on the 1/256 grid.
inline ScreenVertex project(const glm::vec4& clip, int width, int height) {
  const float inv_w = 1.0f / clip.w;
  const glm::vec3 win = ndc_to_window(glm::vec3(clip) * inv_w, width, height);
  return {static_cast<std::int32_t>(std::lrint(win.x * kSubpixel)),
          static_cast<std::int32_t>(std::lrint(win.y * kSubpixel)), win.z, inv_w};
}

// A triangle's box of pixel centres, inclusive; empty when min > max.
struct PixelBox {
  int min_x, min_y, max_x, max_y;
  bool empty() const { return min_x > max_x || min_y > max_y; }
};

// Pixels whose centres (i + 1/2) lie within the vertices' bounds, inside the
// image. Setup rejects triangles whose box is empty; the rasterizer
// recomputes it rather than storing it.
inline PixelBox pixel_box(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, int width,
                          int height) {
  constexpr int bits = kSubpixelBits, one = kSubpixel, half = one / 2;
  const std::int32_t min_x = std::min({a.x, b.x, c.x}), max_x = std::max({a.x, b.x, c.x});
  const std::int32_t min_y = std::min({a.y, b.y, c.y}), max_y = std::max({a.y, b.y, c.y});
  // The shifts floor.
  return {std::max(0, (min_x - half + one - 1) >> bits), std::max(0, (min_y - half + one - 1) >> bits),
          std::min(width - 1, (max_x - half) >> bits), std::min(height - 1, (max_y - half) >> bits)};
}

// Multisampling: every pixel whose closed square [i, i + 1] x [j, j + 1]
// meets the vertices' bounds, inside the image, a superset of the pixels
// with a sample position inside the triangle (every standard sample lies in
// its pixel's closed square; 16x has samples on its left and bottom sides).
// Setup bins by it; each sample's own box is pixel_box of the triangle
// moved by minus the sample's offset.
inline PixelBox sample_box(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, int width,
                           int height) {
  constexpr int bits = kSubpixelBits;
  return {std::max(0, (std::min({a.x, b.x, c.x}) - 1) >> bits), std::max(0, (std::min({a.y, b.y, c.y}) - 1) >> bits),
          std::min(width - 1, std::max({a.x, b.x, c.x}) >> bits), std::min(height - 1, std::max({a.y, b.y, c.y}) >> bits)};
}

}  // namespace valgus::raster
