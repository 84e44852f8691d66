// texture_lod: OpenGL 4.6 equation 8.7's scale factor rho (the larger of the
// two screen axes' texel-space derivative lengths) and lambda = log2(rho),
// equation 8.6, with no bias and no clamp (the sampler clamps to its levels).
#include <valgus/texture.h>

#include <cmath>

namespace valgus {

float texture_lod(const Texture& texture, glm::vec2 duv_dx, glm::vec2 duv_dy) {
  const glm::vec2 size(static_cast<float>(texture.width), static_cast<float>(texture.height));
  const float rho = std::max(glm::length(duv_dx * size), glm::length(duv_dy * size));
  return std::log2(rho);
}

}  // namespace valgus
