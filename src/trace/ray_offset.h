#pragma once
// Where a secondary ray (shadow, reflected, refracted) starts: the hit point
// moved off the surface along the geometric normal, to the side the ray
// leaves by, by
//   epsilon = 2^-16 * max(|p|_inf, 2^-10 * extent)
// (extent: the largest coordinate of the scene's bounds).
// Why no acne: p is rebuilt from barycentrics with an error of a few ulps of
// its largest coordinate (one ulp is 2^-23 |p|_inf), so the triangle's plane
// is within ~2^-21 |p|_inf of p; 2^-16 is 32x that, and the ray, leaving
// away from the plane, cannot hit its own triangle again. The floor keeps
// points near the origin (|p| ~ 0, where the vertices' rounding, not p's,
// dominates) off their plane too.
// Why no leaks: 2^-16 |p| is 1.5e-5 of the point's distance from the
// origin, far below any gap between surfaces a scene models (the examples'
// thinnest is ~1e-3 of their size), so the origin never crosses to the other
// side of a neighbouring surface; only where two surfaces touch within
// epsilon can light pass, in a seam under a thousandth of a pixel.
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace valgus::trace {

inline float offset_scale(const glm::vec3& p, float extent) {
  const float m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), extent * 0x1p-10f});
  return m * 0x1p-16f;
}

// ng: unit geometric normal; the ray leaves along `dir`.
inline glm::vec3 offset_origin(const glm::vec3& p, const glm::vec3& ng, const glm::vec3& dir, float extent) {
  const float e = offset_scale(p, extent);
  return p + (glm::dot(ng, dir) >= 0 ? e : -e) * ng;
}

}  // namespace valgus::trace
