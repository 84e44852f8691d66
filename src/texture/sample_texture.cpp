// sample_texture: OpenGL 4.6 sections 8.14.2 (nearest and linear within a
// level) and 8.14.3 (choosing and blending levels). Coordinates are scaled
// to texels in double and floored to 64-bit integers, so that large or
// negative uv wrap exactly instead of overflowing.
#include <valgus/texture.h>

#include <algorithm>
#include <cmath>

namespace valgus {
namespace {

// A texel as linear RGBA: grey spread over RGB, alpha 1 where there is none.
glm::vec4 fetch(const TextureLevel& level, int channels, int i, int j) {
  const float* t = level.texels.data() + (std::size_t(j) * level.width + i) * channels;
  switch (channels) {
    case 1: return {t[0], t[0], t[0], 1.0f};
    case 2: return {t[0], t[0], t[0], t[1]};
    case 3: return {t[0], t[1], t[2], 1.0f};
    default: return {t[0], t[1], t[2], t[3]};
  }
}

// u = s * size in texel units; beyond 2^40 texels nothing of the fraction is
// left in a float uv anyway, and the clamp keeps the floor within int64.
double texel_coordinate(float s, int size) {
  if (!std::isfinite(s)) return 0.5;
  return std::clamp(double(s) * size, -0x1p40, 0x1p40);
}

glm::vec4 nearest(const Texture& texture, const TextureLevel& level, glm::vec2 uv) {
  const Sampler& s = texture.sampler;
  const auto i = static_cast<std::int64_t>(std::floor(texel_coordinate(uv.x, level.width)));
  const auto j = static_cast<std::int64_t>(std::floor(texel_coordinate(uv.y, level.height)));
  return fetch(level, texture.channels, wrap_texel(i, level.width, s.wrap_s), wrap_texel(j, level.height, s.wrap_t));
}

// Bilinear: the four texels whose centres surround u - 1/2, v - 1/2.
glm::vec4 linear(const Texture& texture, const TextureLevel& level, glm::vec2 uv) {
  const Sampler& s = texture.sampler;
  const double u = texel_coordinate(uv.x, level.width) - 0.5;
  const double v = texel_coordinate(uv.y, level.height) - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const auto i = static_cast<std::int64_t>(fu), j = static_cast<std::int64_t>(fv);
  const float alpha = static_cast<float>(u - fu), beta = static_cast<float>(v - fv);
  const int i0 = wrap_texel(i, level.width, s.wrap_s), i1 = wrap_texel(i + 1, level.width, s.wrap_s);
  const int j0 = wrap_texel(j, level.height, s.wrap_t), j1 = wrap_texel(j + 1, level.height, s.wrap_t);
  const int n = texture.channels;
  const glm::vec4 top = glm::mix(fetch(level, n, i0, j0), fetch(level, n, i1, j0), alpha);
  const glm::vec4 bottom = glm::mix(fetch(level, n, i0, j1), fetch(level, n, i1, j1), alpha);
  return glm::mix(top, bottom, beta);
}

glm::vec4 filter(const Texture& texture, int level, bool bilinear, glm::vec2 uv) {
  const TextureLevel& l = texture.levels[level];
  return bilinear ? linear(texture, l, uv) : nearest(texture, l, uv);
}

}  // namespace

glm::vec4 sample_texture(const Texture& texture, glm::vec2 uv, float lambda) {
  const Sampler& s = texture.sampler;
  const bool nearest_mipmaps = s.min == MinFilter::nearest_mipmap_nearest || s.min == MinFilter::nearest_mipmap_linear;
  const float c = s.mag == MagFilter::linear && nearest_mipmaps ? 0.5f : 0.0f;
  // NaN lambda (degenerate derivatives) magnifies, like lambda = -infinity.
  if (!(lambda > c)) return filter(texture, 0, s.mag == MagFilter::linear, uv);
  const int q = static_cast<int>(texture.levels.size()) - 1;  // the last level
  switch (s.min) {
    case MinFilter::nearest: return filter(texture, 0, false, uv);
    case MinFilter::linear: return filter(texture, 0, true, uv);
    case MinFilter::nearest_mipmap_nearest:
    case MinFilter::linear_mipmap_nearest: {
      // d = ceil(lambda + 1/2) - 1 for lambda > 1/2 (else 0), at most q.
      const int d = lambda <= 0.5f || lambda > q + 0.5f ? (lambda <= 0.5f ? 0 : q)
                                                        : static_cast<int>(std::ceil(lambda + 0.5f)) - 1;
      return filter(texture, d, s.min == MinFilter::linear_mipmap_nearest, uv);
    }
    case MinFilter::nearest_mipmap_linear:
    case MinFilter::linear_mipmap_linear: {
      const bool bilinear = s.min == MinFilter::linear_mipmap_linear;
      if (lambda >= q) return filter(texture, q, bilinear, uv);
      const int d1 = static_cast<int>(std::floor(lambda));
      const float f = lambda - static_cast<float>(d1);
      return glm::mix(filter(texture, d1, bilinear, uv), filter(texture, d1 + 1, bilinear, uv), f);
    }
  }
  return filter(texture, 0, false, uv);
}

}  // namespace valgus
