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
