#include "raster/light_projection.h"

#include "geometry/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace valgus::raster {
namespace {

void add(Box& b, const glm::vec3& p) {
  b.lo = glm::min(b.lo, p);
  b.hi = glm::max(b.hi, p);
}

// An up vector not parallel to `forward`.
glm::vec3 any_up(const glm::vec3& forward) {
  return std::abs(forward.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
}

// [lo, hi] widened so that it is not empty and its ends are not on the
// clipping planes (a surface exactly on the bounds would be clipped by rounding).
void pad(float& lo, float& hi, float fraction) {
  const float span = std::max(hi - lo, 1e-6f * std::max({std::abs(lo), std::abs(hi), 1.0f}));
  lo -= span * fraction;
  hi += span * fraction;
}

}  // namespace

Box world_bounds(const Scene& scene) {
  Box b;
  for (const Object& o : scene.objects)
    for (const glm::vec3& p : scene.meshes[o.mesh].positions) add(b, glm::vec3(o.model * glm::vec4(p, 1.0f)));
  return b;
}

Box visible_bounds(const Scene& scene, const Box& scene_bounds) {
  const glm::mat4 inverse =
      glm::inverse(projection_matrix(scene.camera, scene.width, scene.height) * view_matrix(scene.camera));
  Box frustum;
  for (int i = 0; i < 8; ++i) {
    const glm::vec4 p = inverse * glm::vec4(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1, 1);
    add(frustum, glm::vec3(p) / p.w);
  }
  Box b{glm::max(frustum.lo, scene_bounds.lo), glm::min(frustum.hi, scene_bounds.hi)};
  return b.empty() ? scene_bounds : b;
}

LightProjection directional_projection(const glm::vec3& travel, const Box& receivers, const Box& scene, int size) {
  const glm::mat4 view = glm::lookAt(glm::vec3(0), travel, any_up(travel));
  // Light-space bounds: across the light those of the receivers, along it
  // (depth = -z) those of the whole scene.
  float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f, d0 = 1e30f, d1 = -1e30f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 r = glm::vec3(view * glm::vec4(receivers.corner(i), 1.0f));
    x0 = std::min(x0, r.x), x1 = std::max(x1, r.x), y0 = std::min(y0, r.y), y1 = std::max(y1, r.y);
    const glm::vec3 s = glm::vec3(view * glm::vec4(scene.corner(i), 1.0f));
    d0 = std::min(d0, -s.z), d1 = std::max(d1, -s.z);
  }
  const float margin = float(kMapMargin) / float(size - 2 * kMapMargin);
  pad(x0, x1, margin);
  pad(y0, y1, margin);
  pad(d0, d1, 0.01f);
  const float texel = std::max(x1 - x0, y1 - y0) / float(size);
  return {glm::ortho(x0, x1, y0, y1, d0, d1) * view, texel, 0.0f};
}

LightProjection perspective_projection(const glm::vec3& position, const glm::vec3& forward, const glm::vec3& up,
                                       float tan_half, const Box& scene, int size) {
  // Far: the scene's farthest corner; near: as close as the scene comes,
  // but no closer than 2^-10 of far, which bounds the depth's precision
  // (docs/design.md, "Shadow maps").
  float far = 0;
  for (int i = 0; i < 8; ++i) far = std::max(far, glm::length(scene.corner(i) - position));
  const glm::vec3 nearest = glm::clamp(position, scene.lo, scene.hi);
  far = std::max(far * 1.01f, 1e-6f);
  const float near = std::max(far * 0x1p-10f, 0.99f * glm::length(nearest - position));
  const float t = tan_half * float(size) / float(size - 2 * kMapMargin);
  const glm::mat4 projection = glm::perspective(2.0f * std::atan(t), 1.0f, near, far);
  return {projection * glm::lookAt(position, position + forward, up), 0.0f, 2.0f * t / float(size)};
}

std::array<LightProjection, 6> cube_projections(const glm::vec3& position, const Box& scene, int size) {
  static const glm::vec3 forward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const glm::vec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  std::array<LightProjection, 6> faces;
  for (int f = 0; f < 6; ++f) faces[f] = perspective_projection(position, forward[f], up[f], 1.0f, scene, size);
  return faces;
}

int cube_face(const glm::vec3& d) {
  const glm::vec3 a = glm::abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= 0 ? 0 : 1;
  if (a.y >= a.z) return d.y >= 0 ? 2 : 3;
  return d.z >= 0 ? 4 : 5;
}

int maps_for(const Light& light) {
  return light.type == LightType::directional || (light.type == LightType::spot && light.cutoff_deg <= kWidestSpotDeg)
             ? 1
             : 6;
}

std::vector<LightProjection> light_projections(const Light& light, const Box& visible, const Box& bounds, int size) {
  if (light.type == LightType::directional) return {directional_projection(light.direction, visible, bounds, size)};
  if (maps_for(light) == 1) {
    const glm::vec3 up = std::abs(light.direction.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    return {perspective_projection(light.position, light.direction, up, std::tan(glm::radians(light.cutoff_deg)),
                                   bounds, size)};
  }
  const auto cube = cube_projections(light.position, bounds, size);
  return {cube.begin(), cube.end()};
}

}  // namespace valgus::raster
