#pragma once
// The point a ray hit, rebuilt as the rasterizer's Phong mode builds a
// pixel's: world position and normal interpolated from the triangle's
// vertices with the hit's barycentrics, each vertex normal transformed by
// the inverse transpose of M and normalised first, the sum normalised again.
// On a back face (seen only on double-sided and transmissive materials)
// both normals are negated, as glTF specifies and the rasterizer does.
#include "trace/embree_scene.h"

#include <glm/glm.hpp>

namespace valgus::trace {

struct SurfacePoint {
  glm::vec3 p;
  glm::vec3 n;   // shading normal, unit, on the side the ray came from
  glm::vec3 ng;  // geometric normal, unit, on the side the ray came from
  std::uint32_t material;
  bool back_face;
};

SurfacePoint surface_point(const EmbreeScene& scene, const RayHit& hit, const glm::vec3& dir);

}  // namespace valgus::trace
