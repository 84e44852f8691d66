// KHR_texture_transform: the extension's matrix translation * rotation *
// scale, written out. Its rotation matrix (column-major GLSL
// mat3(cos, -sin, 0, sin, cos, 0, 0, 0, 1)) turns (u, v) into
// (cos r u + sin r v, -sin r u + cos r v).
#include <valgus/texture.h>

#include <cmath>

namespace valgus {

glm::vec2 transform_texture_derivative(const TextureTransform& transform, glm::vec2 duv) {
  const glm::vec2 s = transform.scale * duv;
  // No rotation (most maps): cos 0 = 1 and sin 0 = 0 exactly, so the matrix
  // is the identity and the sincos of every sample is skipped.
  if (transform.rotation == 0) return s;
  const float c = std::cos(transform.rotation), r = std::sin(transform.rotation);
  return {c * s.x + r * s.y, -r * s.x + c * s.y};
}

glm::vec2 apply_texture_transform(const TextureTransform& transform, glm::vec2 uv) {
  return transform.offset + transform_texture_derivative(transform, uv);
}

}  // namespace valgus
