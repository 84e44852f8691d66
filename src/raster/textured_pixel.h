#pragma once
// Phong-mode pixels of a material with texture maps (docs/shading.md,
// "Textures in the pipeline"): the maps are sampled at the pixel's
// perspective-correct UV with a level of detail from its exact screen
// derivatives, modulate the material's constants, and the pixel is lit by
// the scalar illuminate() of reflection.h (the same formulas the SIMD
// kernels evaluate for untextured materials).
#include "raster/frame.h"

#include <cstdint>

namespace valgus::raster {

// b: barycentrics of the pixel centre in the original triangle; b_dx, b_dy:
// those of the next pixel centres along +x and +y (the same planes, one
// pixel on), whose differences give d(uv)/dx and d(uv)/dy. n: the
// interpolated unit normal on the front side; back_face: the pixel sees the
// back (double-sided), where normal, tangent and bitangent all turn over.
// What a textured pixel is lit with: the material's terms modulated by its
// maps, the (normal-mapped, visible-side) normal, and its alpha.
struct TexturedPoint {
  shading::SurfaceTerms terms;
  glm::vec3 n;
  float alpha;
};
TexturedPoint textured_point(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                             const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy, const glm::vec3& n,
                             bool back_face);

// Returns the lit colour (unshadowed) and the pixel's alpha (as pixel_base_color's).
glm::vec4 shade_textured_pixel(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                               const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy, const glm::vec3& p,
                               const glm::vec3& n, bool back_face);

// The pixel's base colour: COLOR_0 x the baseColor texture (RGB, which the
// material's constants multiply), and its alpha, baseColorFactor.a x COLOR_0
// alpha x texture alpha (glTF 2.0 section 3.9.2, alpha coverage).
glm::vec4 pixel_base_color(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                           const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy);

}  // namespace valgus::raster
