#pragma once
// Perspective-correct interpolation at a pixel of a tile (design.md,
// Conventions): the entry's barycentric planes, then, for a clipped
// triangle, the map back into the original triangle.
#include "raster/frame.h"
#include "raster/tile.h"

#include <cstdint>
#include <vector>

namespace valgus::raster {

// Barycentric coordinates in the original triangle of the pixel (dx, dy)
// from the tile's first pixel.
inline glm::vec3 barycentrics(const TileEntry& entry, int dx, int dy) {
  const BaryPlanes& p = entry.planes;
  const float fx = float(dx), fy = float(dy);
  const float q0 = p.c[0] + p.gx[0] * fx + p.gy[0] * fy;
  const float q1 = p.c[1] + p.gx[1] * fx + p.gy[1] * fy;
  const float q2 = p.c[2] + p.gx[2] * fx + p.gy[2] * fy;
  const float inv_sum = 1.0f / (q0 + q1 + q2);
  const glm::vec3 b(q0 * inv_sum, q1 * inv_sum, q2 * inv_sum);
  if (!entry.bary) return b;
  const ClipBary& m = *entry.bary;
  return b.x * m[0] + b.y * m[1] + b.z * m[2];
}

// A Gouraud entry's colour planes (TileEntry::color) from its barycentric
// planes and its vertices' colours: for each coefficient (q0 C0 + q1 C1) +
// q2 C2, and (q0 + q1) + q2 for Q, in float (the small-triangle batch of
// rasterize_kernel.h computes the same lane-wise). A clipped piece's plane k
// carries the mix of the original vertices' colours that its corner stands
// for (barycentrics() maps b to sum_k b_k bary[k]).
inline void set_color_planes(const Frame& frame, TileEntry& e) {
  const VertexColors& colors = e.back_face ? frame.color_back : frame.color_front;
  glm::vec3 carried[3];
  for (int k = 0; k < 3; ++k) {
    if (!e.bary) {
      carried[k] = colors[e.vertex[k]];
      continue;
    }
    const glm::vec3& m = (*e.bary)[k];
    carried[k] = m.x * colors[e.vertex[0]] + m.y * colors[e.vertex[1]] + m.z * colors[e.vertex[2]];
  }
  const BaryPlanes& q = e.planes;
  ColorPlanes& p = e.color;
  for (int i = 0; i < 3; ++i) {
    p.c[i] = q.c[0] * carried[0][i] + q.c[1] * carried[1][i] + q.c[2] * carried[2][i];
    p.gx[i] = q.gx[0] * carried[0][i] + q.gx[1] * carried[1][i] + q.gx[2] * carried[2][i];
    p.gy[i] = q.gy[0] * carried[0][i] + q.gy[1] * carried[1][i] + q.gy[2] * carried[2][i];
  }
  p.c[3] = q.c[0] + q.c[1] + q.c[2];
  p.gx[3] = q.gx[0] + q.gx[1] + q.gx[2];
  p.gy[3] = q.gy[0] + q.gy[1] + q.gy[2];
}

// A Gouraud entry's colour at the pixel (dx, dy) from the tile's first pixel
// (TileEntry::color): (Q C) / Q.
inline glm::vec3 gouraud_color(const TileEntry& entry, int dx, int dy) {
  const ColorPlanes& p = entry.color;
  const float fx = float(dx), fy = float(dy);
  const float inv_q = 1.0f / (p.c[3] + p.gx[3] * fx + p.gy[3] * fy);
  return {(p.c[0] + p.gx[0] * fx + p.gy[0] * fy) * inv_q, (p.c[1] + p.gx[1] * fx + p.gy[1] * fy) * inv_q,
          (p.c[2] + p.gx[2] * fx + p.gy[2] * fy) * inv_q};
}

// values: indexed by frame vertex (a vector or VertexColors).
template <typename Values>
inline auto interpolate(const Values& values, const std::uint32_t (&v)[3], const glm::vec3& b) {
  return b.x * values[v[0]] + b.y * values[v[1]] + b.z * values[v[2]];
}

// The unit normal of the entry's triangle plane on its visible side: shadow
// rays start off the plane along it (trace/ray_offset.h).
inline glm::vec3 geometric_normal(const Frame& frame, const TileEntry& e) {
  const glm::vec3& p0 = frame.world_position[e.vertex[0]];
  const glm::vec3 cross = glm::cross(frame.world_position[e.vertex[1]] - p0, frame.world_position[e.vertex[2]] - p0);
  const float len = glm::length(cross);
  const glm::vec3 n = len > 0 ? cross / len : glm::vec3(0, 0, 1);
  return e.back_face ? -n : n;
}

}  // namespace valgus::raster
