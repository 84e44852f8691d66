#pragma once
// Phong-mode pixels of a material with texture maps (docs/shading.md,
// "Textures in the pipeline"): the pixel's perspective-correct UVs and
// their differences to the next pixel centres go to the shared map
// evaluation (shading/textured_surface.h), and the pixel is lit by the
// scalar illuminate() of reflection.h (the same formulas the SIMD kernels
// evaluate for untextured materials).
#include "raster/frame.h"
#include "shading/textured_surface.h"

#include <cstdint>

namespace valgus::raster {

using shading::TexturedPoint;

// The material's view for shading::textured_point(s).
shading::TexturedMaterial textured_material(const Frame& frame, const MaterialFrame& m);

// Whether any of the material's maps reads TEXCOORD_1 (most read only 0).
bool reads_uv1(const Material& m);

// b: barycentrics of the pixel centre in the original triangle; b_dx, b_dy:
// those of the next pixel centres along +x and +y (the same planes, one
// pixel on), whose differences give d(uv)/dx and d(uv)/dy. n: the
// interpolated unit normal on the front side; back_face: the pixel sees the
// back (double-sided), where normal, tangent and bitangent all turn over.
TexturedPoint textured_point(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                             const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy, const glm::vec3& n,
                             bool back_face);

// Returns the lit colour (unshadowed) and the pixel's alpha (as pixel_base_color's).
glm::vec4 shade_textured_pixel(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                               const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy, const glm::vec3& p,
                               const glm::vec3& n, bool back_face);

// The pixel's base colour and alpha (shading::textured_base_color).
glm::vec4 pixel_base_color(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                           const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy);

}  // namespace valgus::raster
