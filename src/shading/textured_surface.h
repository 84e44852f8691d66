#pragma once
// A material's texture maps read at one shading point (docs/shading.md,
// "Textures in the pipeline"): base colour and alpha, metallic-roughness,
// normal map, occlusion, emissive and MTL's map_Ks, turned into the
// SurfaceTerms and normal the point is lit with. Both renderers call this:
// the rasterizer with a pixel's perspective-correct UVs and their
// differences to the next pixel centres, the ray tracer with a hit's UVs
// and those of its offset rays (ray differentials). Only what is
// interpolated differs; every formula is here once.
#include "shading/reflection.h"

#include <valgus/scene.h>
#include <valgus/texture.h>

#include <glm/glm.hpp>

#include <vector>

namespace valgus::shading {

// One UV set at the point: its value and its change to the next pixel
// along x and along y (window x right, y down), before KHR_texture_transform.
struct SurfaceUV {
  glm::vec2 uv{0}, duv_dx{0}, duv_dy{0};
};

// What the maps need of the point besides the material.
struct TextureInputs {
  SurfaceUV set[2];           // by TextureRef::texcoord
  glm::vec4 vertex_color{1};  // COLOR_0, interpolated (white where the mesh has none)
  glm::vec4 tangent{1, 0, 0, 1};  // world-space tangent (w: handedness), interpolated
};

// The material a textured point starts from: its constant terms, the part
// k_a A of terms.base that occlusion scales, and the file's material (maps,
// factors, alpha).
struct TexturedMaterial {
  const SurfaceTerms* terms;
  glm::vec3 ambient_term;
  const Material* material;
  const std::vector<Texture>* textures;
};

// What a textured point is lit with: the material's terms modulated by its
// maps, the (normal-mapped, visible-side) normal, and its alpha.
struct TexturedPoint {
  SurfaceTerms terms;
  glm::vec3 n;
  float alpha;
};

// Each map is read at its UV set, through its transform, at the level of
// detail of the transformed derivatives (OpenGL 4.6 section 8.14.1); maps
// that share UV set, transform, sizes and sampler share one footprint
// (texel_footprint), computed once per point.

// The base colour: COLOR_0 x the baseColor texture (RGB, which the
// material's constants multiply), and its alpha, baseColorFactor.a x COLOR_0
// alpha x texture alpha (glTF 2.0 section 3.9.2, alpha coverage).
glm::vec4 textured_base_color(const TexturedMaterial& m, const TextureInputs& in);

// n_front: the interpolated unit normal on the front side; back_face: the
// point is seen from the back (double-sided), where normal, tangent and
// bitangent all turn over.
TexturedPoint textured_point(const TexturedMaterial& m, const TextureInputs& in, const glm::vec3& n_front,
                             bool back_face);

// Many points of one material, as textured_point gives each (the same
// values), with the maps that texture/sample_lanes.h reads (8-bit texels,
// power-of-two sizes) sampled 8 or 16 points at a time, each group of maps
// that shares a footprint together: the rasterizer's batches of textured
// pixels.
struct TexturedInputs {
  const TextureInputs* in;
  const glm::vec3* n_front;
  const bool* back_face;
  int count;
};
void textured_points(const TexturedMaterial& m, const TexturedInputs& points, TexturedPoint* out);

// Whether a material has texture maps or an alpha mode, read per point
// (by both renderers; an untextured material keeps their fast paths).
inline bool reads_maps(const Material& m) {
  if (m.alpha_mode != AlphaMode::opaque) return true;
  for (const TextureRef& r : m.textures.slots)
    if (r.present()) return true;
  return false;
}

// Whether a point of alpha `alpha` is kept by the material's alpha mode for
// what needs a yes or no (the rasterizer's MASK test, rays passing through,
// shadows): MASK keeps alpha >= alphaCutoff; BLEND is treated as MASK at
// 0.5 where only yes or no is possible (shadows, docs/shading.md "Alpha");
// OPAQUE keeps everything.
inline bool alpha_passes(const Material& m, float alpha) {
  switch (m.alpha_mode) {
    case AlphaMode::opaque: return true;
    case AlphaMode::mask: return alpha >= m.alpha_cutoff;
    case AlphaMode::blend: return alpha >= 0.5f;
  }
  return true;
}

// A mesh tangent in the world: xyz turns with the model matrix's linear
// part (tangents lie in the surface, unlike normals); a mirroring matrix
// flips the bitangent, so w takes handedness = sign(det M).
inline glm::vec4 world_tangent(const glm::mat3& linear, const glm::vec4& t, float handedness) {
  return {linear * glm::vec3(t), t.w * handedness};
}
inline float tangent_handedness(const glm::mat3& linear) { return glm::determinant(linear) < 0 ? -1.0f : 1.0f; }

}  // namespace valgus::shading
