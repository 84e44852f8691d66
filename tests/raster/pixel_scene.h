#pragma once
// Scenes whose z = 0 plane maps onto pixels by a known affine map, so that
// expected coverage and colours can be worked out by hand: the camera sits at
// (0, 0, 1) looking at the origin with fov_y = 90 degrees and a square image
// of side W, hence window X = (x + 1) W / 2 and Y = (1 - y) W / 2.
#include <valgus/render.h>
#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <vector>

namespace valgus::testing {

inline Scene pixel_scene(int size) {
  Scene s;
  s.width = s.height = size;
  s.camera.eye = {0, 0, 1};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.fov_y_deg = 90;
  s.camera.near = 0.1f;
  s.camera.far = 10;
  return s;
}

// World point on z = 0 at window position (X, Y) in pixels.
inline glm::vec3 at_pixel(const Scene& s, double X, double Y) {
  return {float(2.0 * X / s.width - 1.0), float(1.0 - 2.0 * Y / s.height), 0.0f};
}

// A material that shows exactly its emission E.
inline Material emissive(glm::vec3 e) {
  Material m;
  m.ambient = m.diffuse = m.specular = glm::vec3(0);
  m.emission = e;
  return m;
}

// A Lambertian material (k_d = 1, no ambient or specular) whose base colour
// is texture 0: under a white light along -z, a quad facing +z shows each
// texel as it is.
inline Material textured_diffuse() {
  Material m;
  m.ambient = m.specular = glm::vec3(0);
  m.diffuse = glm::vec3(1);
  m.textures[TextureSlot::base_color].index = 0;
  return m;
}

// Adds a mesh of the given triangles (flat normals +z) as one object.
inline void add_triangles(Scene& s, const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& tris,
                          std::uint32_t material, ShadingMode mode = ShadingMode::flat) {
  Mesh m;
  m.positions = positions;
  m.normals.assign(positions.size(), glm::vec3(0, 0, 1));
  m.triangles = tris;
  s.meshes.push_back(std::move(m));
  Object o;
  o.mesh = static_cast<std::uint32_t>(s.meshes.size() - 1);
  o.material = material;
  o.shading = mode;
  s.objects.push_back(o);
}

// The quad [-1, 1]^2 on z = 0 (filling the image) with TEXCOORD_0
// (u, v) = ((x + 1) / 2, (1 - y) / 2): pixel (X, Y) at uv = (X, Y) / size.
inline void add_textured_quad(Scene& s, std::uint32_t material, ShadingMode mode) {
  add_triangles(s, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}, material, mode);
  s.meshes.back().uv0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
}

}  // namespace valgus::testing
