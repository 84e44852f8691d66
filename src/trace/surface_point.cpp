#include "trace/surface_point.h"

namespace valgus::trace {

SurfacePoint surface_point(const EmbreeScene& scene, const RayHit& hit, const glm::vec3& dir) {
  const TraceObject& o = scene.objects()[hit.object];
  const Mesh& mesh = *o.mesh;
  const glm::uvec3 t = mesh.triangles[hit.triangle];
  const glm::vec3 b(1.0f - hit.u - hit.v, hit.u, hit.v);
  glm::vec3 world[3];
  for (int k = 0; k < 3; ++k)
    world[k] = o.world_positions ? o.world_positions[t[k]] : glm::vec3(o.model * glm::vec4(mesh.positions[t[k]], 1.0f));
  SurfacePoint s;
  s.p = b.x * world[0] + b.y * world[1] + b.z * world[2];
  // Counter-clockwise in the world (the scene re-winds mirrored objects).
  const glm::vec3 cross = glm::cross(world[1] - world[0], world[2] - world[0]);
  const float len = glm::length(cross);
  s.ng = len > 0 ? cross / len : glm::vec3(0, 0, 1);
  if (o.shading == ShadingMode::flat) {
    s.n = s.ng;
  } else {
    glm::vec3 n(0);
    for (int k = 0; k < 3; ++k)
      n += b[k] * (o.world_normals ? o.world_normals[t[k]] : glm::normalize(o.normal_matrix * mesh.normals[t[k]]));
    s.n = glm::normalize(n);
  }
  s.back_face = glm::dot(s.ng, dir) > 0;
  if (s.back_face) s.n = -s.n, s.ng = -s.ng;
  s.material = scene.material_of(o, hit.triangle);
  return s;
}

}  // namespace valgus::trace
