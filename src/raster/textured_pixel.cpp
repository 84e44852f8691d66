#include "raster/textured_pixel.h"

#include "raster/tile_interpolate.h"

#include <glm/glm.hpp>

namespace valgus::raster {
namespace {

// A pixel's texture inputs: each UV set read at b and its differences to
// the next centres (at b_dx, b_dy), COLOR_0 and the tangent at b. A run of
// pixels gets the same values from interpolate_texture_run (phong_run.h).
shading::TextureInputs inputs(const Frame& frame, const MaterialFrame& m, const std::uint32_t (&v)[3],
                              const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy) {
  shading::TextureInputs in;
  const auto set = [&](const std::vector<glm::vec2>& uv, shading::SurfaceUV& out) {
    const glm::vec2 at_b = interpolate(uv, v, b);
    out = {at_b, interpolate(uv, v, b_dx) - at_b, interpolate(uv, v, b_dy) - at_b};
  };
  set(frame.uv0, in.set[0]);
  if (reads_uv1(*m.material)) set(frame.uv1, in.set[1]);
  in.vertex_color = interpolate(frame.vertex_color, v, b);
  in.tangent = interpolate(frame.world_tangent, v, b);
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
