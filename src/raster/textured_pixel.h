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
glm::vec3 shade_textured_pixel(const Frame& frame, const MaterialFrame& material, const std::uint32_t (&vertex)[3],
                               const glm::vec3& b, const glm::vec3& b_dx, const glm::vec3& b_dy, const glm::vec3& p,
                               const glm::vec3& n, bool back_face);

}  // namespace valgus::raster
