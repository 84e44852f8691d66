#include "shading/textured_surface.h"

namespace valgus::shading {
namespace {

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

bool same_transform(const TextureTransform& a, const TextureTransform& b) {
  return a.offset == b.offset && a.rotation == b.rotation && a.scale == b.scale;
}

// The footprint of `ref` at the point: its UV set, transform, and the level
// of detail of the transformed derivatives (OpenGL 4.6 section 8.14.1).
TexelFootprint map_footprint(const Texture& texture, const TextureRef& ref, const TextureInputs& in) {
  const SurfaceUV& s = in.set[ref.texcoord == 0 ? 0 : 1];
  const float lambda = texture_lod(texture, transform_texture_derivative(ref.transform, s.duv_dx),
                                   transform_texture_derivative(ref.transform, s.duv_dy));
  return texel_footprint(texture, apply_texture_transform(ref.transform, s.uv), lambda);
}

// Samples a point's maps, computing a footprint only when a map differs
// from the last one in UV set, transform, sizes or sampler (glTF models'
// maps mostly agree: the helmet's five share one).
class MapReader {
 public:
  MapReader(const std::vector<Texture>& textures, const TextureInputs& in) : textures_(textures), in_(in) {}

  glm::vec4 operator()(const TextureRef& ref) {
    const Texture& texture = textures_[static_cast<std::size_t>(ref.index)];
    if (!last_ || !shares_footprint(*last_, texture) || ref.texcoord != last_ref_->texcoord ||
        !same_transform(ref.transform, last_ref_->transform)) {
      footprint_ = map_footprint(texture, ref, in_);
      last_ = &texture;
      last_ref_ = &ref;
    }
    return sample_footprint(texture, footprint_);
  }

 private:
  const std::vector<Texture>& textures_;
  const TextureInputs& in_;
  const Texture* last_ = nullptr;
  const TextureRef* last_ref_ = nullptr;
  TexelFootprint footprint_;
};

glm::vec4 base_color(const Material& m, const TextureInputs& in, MapReader& read) {
  glm::vec4 base = in.vertex_color;  // COLOR_0 multiplies baseColor (glTF)
  if (const TextureRef& r = m.textures[TextureSlot::base_color]; r.present()) base *= read(r);
  base.w *= m.alpha;
  return base;
}

}  // namespace

glm::vec4 textured_base_color(const TexturedMaterial& m, const TextureInputs& in) {
  MapReader read(*m.textures, in);
  return base_color(*m.material, in, read);
}

TexturedPoint textured_point(const TexturedMaterial& tm, const TextureInputs& in, const glm::vec3& n_front,
                             bool back_face) {
  const Material& m = *tm.material;
  const MaterialTextures& maps = m.textures;
  MapReader read(*tm.textures, in);
  SurfaceTerms s = *tm.terms;

  const glm::vec4 base = base_color(m, in, read);
  const glm::vec3 base_rgb(base);
  s.k_d *= base_rgb;
  s.microfacet.rho_d *= base_rgb;
  s.microfacet.base_color *= base_rgb;
  if (const TextureRef& r = maps[TextureSlot::specular]; r.present()) s.k_s *= glm::vec3(read(r));
  if (const TextureRef& r = maps[TextureSlot::metallic_roughness]; r.present() && m.model == ReflectionModel::gltf_pbr) {
    const glm::vec4 mr = read(r);
    const float roughness = m.roughness * mr.y;  // G
    s.microfacet.alpha = roughness * roughness;
    s.microfacet.metallic = m.metallic * mr.z;  // B
  }
  float occlusion = 1;
  if (const TextureRef& r = maps[TextureSlot::occlusion]; r.present())
    occlusion = 1 + r.scale * (read(r).x - 1);
  glm::vec3 emission = m.emission;
  if (const TextureRef& r = maps[TextureSlot::emissive]; r.present()) emission *= glm::vec3(read(r));
  s.base = tm.ambient_term * occlusion + emission;

  glm::vec3 n = n_front;
  if (const TextureRef& r = maps[TextureSlot::normal]; r.present())
    n = mapped_normal(n_front, in.tangent, read(r), r.scale);
  if (back_face) n = -n;
  return {s, n, base.w};
}

}  // namespace valgus::shading
