#include "raster/textured_pixel.h"

#include <glm/glm.hpp>

namespace valgus::raster {
namespace {

template <typename T>
T at(const std::vector<T>& values, const std::uint32_t (&v)[3], const glm::vec3& b) {
  return b.x * values[v[0]] + b.y * values[v[1]] + b.z * values[v[2]];
}

shading::SurfaceUV uv_at(const std::vector<glm::vec2>& set, const std::uint32_t (&v)[3], const glm::vec3& b,
                         const glm::vec3& b_dx, const glm::vec3& b_dy) {
  const glm::vec2 uv = at(set, v, b);
  return {uv, at(set, v, b_dx) - uv, at(set, v, b_dy) - uv};
}

// Whether any of the material's maps reads TEXCOORD_1 (most read only 0).
bool reads_uv1(const Material& m) {
  for (const TextureRef& r : m.textures.slots)
    if (r.present() && r.texcoord != 0) return true;
  return false;
}

shading::TextureInputs inputs(const Frame& frame, const Material& m, const std::uint32_t (&v)[3], const glm::vec3& b,
                              const glm::vec3& b_dx, const glm::vec3& b_dy, bool tangent) {
  shading::TextureInputs in;
  in.set[0] = uv_at(frame.uv0, v, b, b_dx, b_dy);
  if (reads_uv1(m)) in.set[1] = uv_at(frame.uv1, v, b, b_dx, b_dy);
  in.vertex_color = at(frame.vertex_color, v, b);
  if (tangent) in.tangent = at(frame.world_tangent, v, b);
  return in;
}

}  // namespace

shading::TexturedMaterial textured_material(const Frame& frame, const MaterialFrame& m) {
  return {&m.terms, m.ambient_term, m.material, frame.textures};
}

shading::TextureInputs texture_inputs(const Frame& frame, const MaterialFrame& material,
                                      const std::uint32_t (&vertex)[3], const glm::vec3& b, const glm::vec3& b_dx,
                                      const glm::vec3& b_dy) {
  return inputs(frame, *material.material, vertex, b, b_dx, b_dy, true);
}

glm::vec4 pixel_base_color(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                           const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy) {
  return shading::textured_base_color(textured_material(frame, material),
                                      inputs(frame, *material.material, vertex, b, b_dx, b_dy, false));
}

TexturedPoint textured_point(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                             const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy, const glm::vec3& n_front,
                             bool back_face) {
  return shading::textured_point(textured_material(frame, material), texture_inputs(frame, material, vertex, b, b_dx, b_dy),
                                 n_front, back_face);
}

glm::vec4 shade_textured_pixel(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                               const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy, const glm::vec3& p,
                               const glm::vec3& n_front, bool back_face) {
  const TexturedPoint t = textured_point(frame, material, vertex, b, b_dx, b_dy, n_front, back_face);
  return {shading::illuminate(material.model, t.terms, frame.lights, p, t.n, glm::normalize(frame.eye - p)), t.alpha};
}

}  // namespace valgus::raster
