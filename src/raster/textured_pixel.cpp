#include "raster/textured_pixel.h"

#include <glm/glm.hpp>

namespace valgus::raster {
namespace {

template <typename T>
T at(const std::vector<T>& values, const std::uint32_t (&v)[3], const glm::vec3& b) {
  return b.x * values[v[0]] + b.y * values[v[1]] + b.z * values[v[2]];
}

// One UV set along a run: pixel k's uv at b[k], its differences to the
// next centres along x (pixel k + 1's uv, at b[k + 1]) and y (at b_dy[k]).
void uv_run(const std::vector<glm::vec2>& set, const std::uint32_t (&v)[3], const glm::vec3* b, const glm::vec3* b_dy,
            int n, int k_set, shading::TextureInputs* out) {
  glm::vec2 uv = at(set, v, b[0]);
  for (int k = 0; k < n; ++k) {
    const glm::vec2 next = at(set, v, b[k + 1]);
    out[k].set[k_set] = {uv, next - uv, at(set, v, b_dy[k]) - uv};
    uv = next;
  }
}

shading::TextureInputs inputs(const Frame& frame, const MaterialFrame& m, const std::uint32_t (&v)[3],
                              const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy) {
  const glm::vec3 row[2] = {b, b_dx};
  shading::TextureInputs in;
  texture_inputs_run(frame, m, v, row, &b_dy, 1, &in);
  return in;
}

}  // namespace

bool reads_uv1(const Material& m) {
  for (const TextureRef& r : m.textures.slots)
    if (r.present() && r.texcoord != 0) return true;
  return false;
}

shading::TexturedMaterial textured_material(const Frame& frame, const MaterialFrame& m) {
  return {&m.terms, m.ambient_term, m.material, frame.textures};
}

void texture_inputs_run(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                        const glm::vec3* b, const glm::vec3* b_dy, int n, shading::TextureInputs* out) {
  uv_run(frame.uv0, vertex, b, b_dy, n, 0, out);
  if (reads_uv1(*material.material)) uv_run(frame.uv1, vertex, b, b_dy, n, 1, out);
  for (int k = 0; k < n; ++k) {
    out[k].vertex_color = at(frame.vertex_color, vertex, b[k]);
    out[k].tangent = at(frame.world_tangent, vertex, b[k]);
  }
}

glm::vec4 pixel_base_color(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                           const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy) {
  return shading::textured_base_color(textured_material(frame, material),
                                      inputs(frame, material, vertex, b, b_dx, b_dy));
}

TexturedPoint textured_point(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                             const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy, const glm::vec3& n_front,
                             bool back_face) {
  return shading::textured_point(textured_material(frame, material), inputs(frame, material, vertex, b, b_dx, b_dy),
                                 n_front, back_face);
}

glm::vec4 shade_textured_pixel(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                               const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy, const glm::vec3& p,
                               const glm::vec3& n_front, bool back_face) {
  const TexturedPoint t = textured_point(frame, material, vertex, b, b_dx, b_dy, n_front, back_face);
  return {shading::illuminate(material.model, t.terms, frame.lights, p, t.n, glm::normalize(frame.eye - p)), t.alpha};
}

}  // namespace valgus::raster
