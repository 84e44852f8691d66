#pragma once
// Where a shadow map looks from (docs/design.md, "Shadow maps"): the light's
// view-projection for each of its depth maps, in the camera's conventions
// (OpenGL clip space, the rasterizer's viewport), so that the depth pass is
// the rasterizer itself. A directional light is orthographic, fitted across
// the light to the visible part of the scene (the view frustum's bounds
// intersected with the scene's) and along it to the whole scene, whose
// casters may lie outside the view; a spot is a perspective covering its
// cone; a point light is a cube of six 90-degree perspectives.
#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace valgus::raster {

struct Box {
  glm::vec3 lo{1e30f}, hi{-1e30f};
  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  glm::vec3 corner(int i) const { return {i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z}; }
};

// The world-space bounds of every object's vertices.
Box world_bounds(const Scene& scene);
// The bounds of the camera's view frustum (near to far) intersected with `scene`.
Box visible_bounds(const Scene& scene, const Box& scene_bounds);

struct LightProjection {
  glm::mat4 view_projection;
  // The world-space width of one texel at a point of clip-space w:
  // texel_base + texel_per_w * w (orthographic: constant; perspective:
  // proportional to the distance along the map's axis, which w is).
  float texel_base, texel_per_w;
  float texel(float w) const { return texel_base + texel_per_w * w; }
};

// Texels kept around what a map must cover, so that a PCF footprint near its
// edge still reads texels of the map (raster/shadow_maps.cpp reads 2 away).
inline constexpr int kMapMargin = 4;

LightProjection directional_projection(const glm::vec3& travel, const Box& receivers, const Box& scene, int size);
// A perspective map from `position` along `forward`, covering the square of
// half-width tan_half (before the margin) at unit distance.
LightProjection perspective_projection(const glm::vec3& position, const glm::vec3& forward, const glm::vec3& up,
                                       float tan_half, const Box& scene, int size);
// OpenGL's cube map faces, in its order +X, -X, +Y, -Y, +Z, -Z.
std::array<LightProjection, 6> cube_projections(const glm::vec3& position, const Box& scene, int size);
// The face whose axis is the major axis of d (OpenGL's selection rule).
int cube_face(const glm::vec3& d);

// A spot's cone half-angle above which one perspective map would be too
// stretched at its rim (tan 60 = 1.7 times the cube face's): a cube instead.
inline constexpr float kWidestSpotDeg = 60;

// The number of maps `light` needs: 1 (orthographic or perspective) or 6 (a cube).
int maps_for(const Light& light);
// Its maps' projections: a directional light's fitted to `visible` across
// it, a narrow spot's perspective over its cone, else a cube; `bounds`: the
// whole scene's.
std::vector<LightProjection> light_projections(const Light& light, const Box& visible, const Box& bounds, int size);

}  // namespace valgus::raster
