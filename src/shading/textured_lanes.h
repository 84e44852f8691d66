#pragma once
// The last step of textured_point() for many gltf-pbr points at once: the
// sampled maps (baseColor, metallicRoughness, normal, occlusion, emissive)
// and the material's factors turned into what the SIMD gltf-pbr kernel
// lights (GltfPointMaterial) and the normal-mapped, visible-side normal,
// 8 or 16 points per vector. The same operations in the same order as
// textured_surface.cpp's scalar combination (which stays the reference: the
// ray tracer, the other models and maps read by the scalar sampler use it),
// nothing fused (-ffp-contract=off): the same bits (tests compare).
#include <glm/glm.hpp>

namespace valgus::shading {

struct GltfTexturedLanes {
  int count = 0;
  // Per point (arrays readable up to texture/sample_lanes.h's
  // round_up_lanes(count)): the interpolated front-side unit normal, the
  // tangent (w: handedness), COLOR_0, and -1 where the back is seen, else 1.
  const float *n[3], *tangent[4], *color[4], *flip;
  // Per map, its channels per point; map[k] == nullptr where the material
  // has none. k: 0 baseColor, 1 metallicRoughness, 2 normal, 3 occlusion,
  // 4 emissive (TextureSlot's order).
  const float* const* map[5];
  // The material: SurfaceTerms::microfacet.base_color, .alpha, .metallic;
  // Material::alpha, roughness, metallic, emission; k_a A; the occlusion
  // strength and the normal scale.
  glm::vec3 base_color_factor, ambient_term, emission;
  float alpha_factor, roughness, metallic, alpha_constant, metallic_constant, occlusion_strength, normal_scale;
  // Results per point, written up to round_up_lanes(count): the normal, the
  // coverage alpha, and GltfPointMaterial's arrays (base r, g, b, metallic,
  // alpha = roughness^2, constant r, g, b).
  float *out_n[3], *coverage, *gltf[8];
};

void gltf_textured_lanes(const GltfTexturedLanes& points);

}  // namespace valgus::shading
