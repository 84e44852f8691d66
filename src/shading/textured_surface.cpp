#include "shading/textured_surface.h"

#include "texture/sample_lanes.h"

namespace valgus::shading {
namespace {

constexpr std::size_t kTextureSlots = static_cast<std::size_t>(TextureSlot::count);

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

// Whether maps a and b of a material are read through one footprint: the
// same UV set, transform, sizes and sampler (glTF models' maps mostly
// agree: the helmet's five share one).
bool same_footprint(const std::vector<Texture>& textures, const TextureRef& a, const TextureRef& b) {
  return a.texcoord == b.texcoord && same_transform(a.transform, b.transform) &&
         shares_footprint(textures[static_cast<std::size_t>(a.index)], textures[static_cast<std::size_t>(b.index)]);
}

const SurfaceUV& uv_set(const TextureInputs& in, const TextureRef& ref) { return in.set[ref.texcoord == 0 ? 0 : 1]; }

// Samples a point's maps one at a time, computing a footprint only when a
// map differs from the last one in UV set, transform, sizes or sampler.
class MapReader {
 public:
  MapReader(const Material& m, const std::vector<Texture>& textures, const TextureInputs& in)
      : maps_(m.textures), textures_(textures), in_(in) {}

  glm::vec4 operator()(TextureSlot slot) {
    const TextureRef& ref = maps_[slot];
    const Texture& texture = textures_[static_cast<std::size_t>(ref.index)];
    if (!last_ || !same_footprint(textures_, ref, *last_)) {
      const SurfaceUV& s = uv_set(in_, ref);
      footprint_ = transformed_footprint(texture, ref.transform, s.uv, s.duv_dx, s.duv_dy);
      last_ = &ref;
    }
    return sample_footprint(texture, footprint_);
  }

 private:
  const MaterialTextures& maps_;
  const std::vector<Texture>& textures_;
  const TextureInputs& in_;
  const TextureRef* last_ = nullptr;
  TexelFootprint footprint_;
};

// read(slot): the value of the material's map in that slot at the point.
template <typename Read>
glm::vec4 base_color(const Material& m, const TextureInputs& in, Read& read) {
  glm::vec4 base = in.vertex_color;  // COLOR_0 multiplies baseColor (glTF)
  if (m.textures[TextureSlot::base_color].present()) base *= read(TextureSlot::base_color);
  base.w *= m.alpha;
  return base;
}

template <typename Read>
TexturedPoint point(const TexturedMaterial& tm, const TextureInputs& in, const glm::vec3& n_front, bool back_face,
                    Read& read) {
  const Material& m = *tm.material;
  const MaterialTextures& maps = m.textures;
  SurfaceTerms s = *tm.terms;

  const glm::vec4 base = base_color(m, in, read);
  const glm::vec3 base_rgb(base);
  s.k_d *= base_rgb;
  s.microfacet.rho_d *= base_rgb;
  s.microfacet.base_color *= base_rgb;
  if (maps[TextureSlot::specular].present()) s.k_s *= glm::vec3(read(TextureSlot::specular));
  if (maps[TextureSlot::metallic_roughness].present() && m.model == ReflectionModel::gltf_pbr) {
    const glm::vec4 mr = read(TextureSlot::metallic_roughness);
    const float roughness = m.roughness * mr.y;  // G
    s.microfacet.alpha = roughness * roughness;
    s.microfacet.metallic = m.metallic * mr.z;  // B
  }
  float occlusion = 1;
  if (const TextureRef& r = maps[TextureSlot::occlusion]; r.present())
    occlusion = 1 + r.scale * (read(TextureSlot::occlusion).x - 1);
  glm::vec3 emission = m.emission;
  if (maps[TextureSlot::emissive].present()) emission *= glm::vec3(read(TextureSlot::emissive));
  s.base = tm.ambient_term * occlusion + emission;

  glm::vec3 n = n_front;
  if (const TextureRef& r = maps[TextureSlot::normal]; r.present())
    n = mapped_normal(n_front, in.tangent, read(TextureSlot::normal), r.scale);
  if (back_face) n = -n;
  return {s, n, base.w};
}

// The channels point() reads of each slot's map (bit c: channel c).
constexpr unsigned kChannelsRead[kTextureSlots] = {
    0xf,  // base colour: RGBA
    0x6,  // metallic-roughness: G, B
    0x7,  // normal: XYZ
    0x1,  // occlusion: R
    0x7,  // emissive: RGB
    0x7,  // specular: RGB
};

// The maps of many points: those sample_lanes reads, sampled SIMD-wide into
// per-thread arrays by groups that share a footprint; the others as
// MapReader reads them, per point.
class LanesMaps {
 public:
  LanesMaps(const Material& m, const std::vector<Texture>& textures, const TextureInputs* in, int count)
      : stride_(round_up_lanes(static_cast<std::size_t>(count))) {
    thread_local std::vector<float> scratch;  // grows once per thread, then reused
    const std::size_t arrays = 2 * 6 + kTextureSlots * 4;
    if (scratch.size() < arrays * stride_) scratch.resize(arrays * stride_);
    float* next = scratch.data();
    for (auto& set : uv_)
      for (float*& a : set) a = next, next += stride_;
    for (auto& slot : value_)
      for (float*& a : slot) a = next, next += stride_;
    bool filled[2] = {false, false};
    for (std::size_t a = 0; a < kTextureSlots; ++a) {
      const TextureRef& first = m.textures.slots[a];
      if (!first.present() || lanes_[a] || !lanes_readable(textures[static_cast<std::size_t>(first.index)])) continue;
      LanesMap group[kTextureSlots];
      int n = 0;
      for (std::size_t b = a; b < kTextureSlots; ++b) {
        const TextureRef& r = m.textures.slots[b];
        if (!r.present() || lanes_[b] || !same_footprint(textures, first, r)) continue;
        group[n++] = {&textures[static_cast<std::size_t>(r.index)], kChannelsRead[b],
                      {value_[b][0], value_[b][1], value_[b][2], value_[b][3]}};
        lanes_[b] = true;
      }
      const int set = first.texcoord == 0 ? 0 : 1;
      if (!filled[set]) fill_uv(set, in, count), filled[set] = true;
      float* const* uv = uv_[set];
      sample_lanes(group, n, first.transform, {uv[0], uv[1], uv[2], uv[3], uv[4], uv[5], count});
    }
  }

  // Point i's maps: read(slot) as MapReader's, from the arrays where sampled.
  class Reader {
   public:
    Reader(const LanesMaps& maps, const Material& m, const std::vector<Texture>& textures, const TextureInputs& in,
           int i)
        : maps_(maps), scalar_(m, textures, in), i_(static_cast<std::size_t>(i)) {}
    glm::vec4 operator()(TextureSlot slot) {
      const auto s = static_cast<std::size_t>(slot);
      if (!maps_.lanes_[s]) return scalar_(slot);
      float* const* v = maps_.value_[s];
      return {v[0][i_], v[1][i_], v[2][i_], v[3][i_]};
    }

   private:
    const LanesMaps& maps_;
    MapReader scalar_;
    std::size_t i_;
  };

 private:
  void fill_uv(int set, const TextureInputs* in, int count) {
    float* const* a = uv_[set];
    for (int i = 0; i < count; ++i) {
      const SurfaceUV& s = in[i].set[set];
      a[0][i] = s.uv.x, a[1][i] = s.uv.y, a[2][i] = s.duv_dx.x, a[3][i] = s.duv_dx.y;
      a[4][i] = s.duv_dy.x, a[5][i] = s.duv_dy.y;
    }
  }

  std::size_t stride_;
  float* uv_[2][6];               // u, v, du/dx, dv/dx, du/dy, dv/dy of each UV set
  float* value_[kTextureSlots][4];  // per slot, per channel, per point
  bool lanes_[kTextureSlots] = {};
};

}  // namespace

glm::vec4 textured_base_color(const TexturedMaterial& m, const TextureInputs& in) {
  MapReader read(*m.material, *m.textures, in);
  return base_color(*m.material, in, read);
}

TexturedPoint textured_point(const TexturedMaterial& tm, const TextureInputs& in, const glm::vec3& n_front,
                             bool back_face) {
  MapReader read(*tm.material, *tm.textures, in);
  return point(tm, in, n_front, back_face, read);
}

void textured_points(const TexturedMaterial& tm, const TexturedInputs& points, TexturedPoint* out) {
  const LanesMaps maps(*tm.material, *tm.textures, points.in, points.count);
  for (int i = 0; i < points.count; ++i) {
    LanesMaps::Reader read(maps, *tm.material, *tm.textures, points.in[i], i);
    out[i] = point(tm, points.in[i], points.n_front[i], points.back_face[i], read);
  }
}

}  // namespace valgus::shading
