#include "raster/textured_pixel.h"

#include <glm/glm.hpp>

namespace valgus::raster {
namespace {

template <typename T>
T at(const std::vector<T>& values, const std::uint32_t (&v)[3], const glm::vec3& b) {
  return b.x * values[v[0]] + b.y * values[v[1]] + b.z * values[v[2]];
}

// A texture reference sampled at this pixel: its UV set and transform, the
// level of detail from the transformed derivatives (OpenGL 4.6 section 8.14.1).
struct PixelUV {
  const Frame& frame;
  const std::uint32_t (&vertex)[3];
  const glm::vec3 &b, &b_dx, &b_dy;

  glm::vec4 sample(const TextureRef& ref) const {
    const std::vector<glm::vec2>& set = ref.texcoord == 0 ? frame.uv0 : frame.uv1;
    const glm::vec2 uv = at(set, vertex, b);
    const glm::vec2 duv_dx = transform_texture_derivative(ref.transform, at(set, vertex, b_dx) - uv);
    const glm::vec2 duv_dy = transform_texture_derivative(ref.transform, at(set, vertex, b_dy) - uv);
    const Texture& texture = (*frame.textures)[static_cast<std::size_t>(ref.index)];
    return sample_texture(texture, apply_texture_transform(ref.transform, uv), texture_lod(texture, duv_dx, duv_dy));
  }
};

// glTF normalTexture: n' = normalize(T x + B y + N z) with (x, y, z) =
// (2c - 1) * (scale, scale, 1), T the interpolated tangent made orthogonal
// to N (Gram-Schmidt) and B = w cross(N, T).
glm::vec3 mapped_normal(const glm::vec3& n, const glm::vec4& tangent, const glm::vec4& texel, float scale) {
  const glm::vec3 c = 2.0f * glm::vec3(texel) - 1.0f;
  const glm::vec3 t_raw = glm::vec3(tangent) - n * glm::dot(n, glm::vec3(tangent));
  const float len = glm::length(t_raw);
  if (!(len > 0)) return n;  // no usable tangent: the map cannot be oriented
  const glm::vec3 t = t_raw / len;
  const glm::vec3 bitangent = (tangent.w < 0 ? -1.0f : 1.0f) * glm::cross(n, t);
  const glm::vec3 m = t * (c.x * scale) + bitangent * (c.y * scale) + n * c.z;
  const float m_len = glm::length(m);
  return m_len > 0 ? m / m_len : n;
}

}  // namespace

glm::vec4 pixel_base_color(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                           const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy) {
  const PixelUV uv{frame, vertex, b, b_dx, b_dy};
  glm::vec4 base = at(frame.vertex_color, vertex, b);  // COLOR_0 multiplies baseColor (glTF)
  if (const TextureRef& r = material.material->textures[TextureSlot::base_color]; r.present()) base *= uv.sample(r);
  base.w *= material.material->alpha;
  return base;
}

TexturedPoint textured_point(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                             const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy, const glm::vec3& n_front,
                             bool back_face) {
  const Material& m = *material.material;
  const MaterialTextures& maps = m.textures;
  const PixelUV uv{frame, vertex, b, b_dx, b_dy};
  shading::SurfaceTerms s = material.terms;

  const glm::vec4 base = pixel_base_color(frame, material, vertex, b, b_dx, b_dy);
  const glm::vec3 base_rgb(base);
  s.k_d *= base_rgb;
  s.microfacet.rho_d *= base_rgb;
  s.microfacet.base_color *= base_rgb;
  if (const TextureRef& r = maps[TextureSlot::specular]; r.present()) s.k_s *= glm::vec3(uv.sample(r));
  if (const TextureRef& r = maps[TextureSlot::metallic_roughness]; r.present() && m.model == ReflectionModel::gltf_pbr) {
    const glm::vec4 mr = uv.sample(r);
    const float roughness = m.roughness * mr.y;  // G
    s.microfacet.alpha = roughness * roughness;
    s.microfacet.metallic = m.metallic * mr.z;  // B
  }
  float occlusion = 1;
  if (const TextureRef& r = maps[TextureSlot::occlusion]; r.present()) occlusion = 1 + r.scale * (uv.sample(r).x - 1);
  glm::vec3 emission = m.emission;
  if (const TextureRef& r = maps[TextureSlot::emissive]; r.present()) emission *= glm::vec3(uv.sample(r));
  s.base = material.ambient_term * occlusion + emission;

  glm::vec3 n = n_front;
  if (const TextureRef& r = maps[TextureSlot::normal]; r.present())
    n = mapped_normal(n_front, at(frame.world_tangent, vertex, b), uv.sample(r), r.scale);
  if (back_face) n = -n;
  return {s, n, base.w};
}

glm::vec4 shade_textured_pixel(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                               const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy, const glm::vec3& p,
                               const glm::vec3& n_front, bool back_face) {
  const TexturedPoint t = textured_point(frame, material, vertex, b, b_dx, b_dy, n_front, back_face);
  return {shading::illuminate(material.model, t.terms, frame.lights, p, t.n, glm::normalize(frame.eye - p)), t.alpha};
}

}  // namespace valgus::raster
