// sample_texture: OpenGL 4.6 sections 8.14.2 (nearest and linear within a
// level) and 8.14.3 (choosing and blending levels), split in two: the
// footprint (levels, wrapped texel indices, weights: what only the sizes and
// the sampler decide) and the texels read through it, so that maps which
// share sizes and sampler share the first half. Coordinates are scaled to
// texels in double and floored to 64-bit integers, so that large or
// negative uv wrap exactly instead of overflowing.
#include "texture/texel_codes.h"

#include <valgus/texture.h>

#include <algorithm>
#include <cmath>

namespace valgus {
namespace {

// u = s * size in texel units; beyond 2^40 texels nothing of the fraction is
// left in a float uv anyway, and the clamp keeps the floor within int64.
double texel_coordinate(float s, int size) {
  if (!std::isfinite(s)) return 0.5;
  return std::clamp(double(s) * size, -0x1p40, 0x1p40);
}

// floor(x) for |x| <= 2^40 (texel_coordinate's range): truncation, one
// less below zero where it rounded up; exact, and no call to libm's floor
// (the baseline x86-64 build has no rounding instruction).
std::int64_t floor_to_int(double x) {
  const auto i = static_cast<std::int64_t>(x);
  return i - (static_cast<double>(i) > x ? 1 : 0);
}

// wrap_texel, with repeat over a power-of-two size as a mask (the same
// value: two's complement i & (size - 1) is i mod size, also for i < 0).
int wrap(std::int64_t i, int size, TextureWrap mode) {
  if (mode == TextureWrap::repeat && (size & (size - 1)) == 0) return static_cast<int>(i & (size - 1));
  return wrap_texel(i, size, mode);
}

TexelFootprint::Taps nearest_taps(const Sampler& s, const TextureLevel& level, glm::vec2 uv) {
  const std::int64_t i = floor_to_int(texel_coordinate(uv.x, level.width));
  const std::int64_t j = floor_to_int(texel_coordinate(uv.y, level.height));
  TexelFootprint::Taps t;
  t.i0 = t.i1 = wrap(i, level.width, s.wrap_s);
  t.j0 = t.j1 = wrap(j, level.height, s.wrap_t);
  return t;
}

// Bilinear: the four texels whose centres surround u - 1/2, v - 1/2.
TexelFootprint::Taps linear_taps(const Sampler& s, const TextureLevel& level, glm::vec2 uv) {
  const double u = texel_coordinate(uv.x, level.width) - 0.5;
  const double v = texel_coordinate(uv.y, level.height) - 0.5;
  const std::int64_t i = floor_to_int(u), j = floor_to_int(v);
  TexelFootprint::Taps t;
  t.alpha = static_cast<float>(u - static_cast<double>(i));
  t.beta = static_cast<float>(v - static_cast<double>(j));
  t.i0 = wrap(i, level.width, s.wrap_s);
  t.i1 = wrap(i + 1, level.width, s.wrap_s);
  t.j0 = wrap(j, level.height, s.wrap_t);
  t.j1 = wrap(j + 1, level.height, s.wrap_t);
  return t;
}

// Where one level is read: the footprint's first level, or its second.
void set_level(TexelFootprint& f, int k, const Texture& texture, int level, bool bilinear, glm::vec2 uv) {
  f.level[k] = level;
  f.bilinear = bilinear;
  const TextureLevel& l = texture.levels[level];
  f.taps[k] = bilinear ? linear_taps(texture.sampler, l, uv) : nearest_taps(texture.sampler, l, uv);
}

// One level through its taps, the texels read by Fetch(i, j) as linear RGBA.
// glm::mix(a, b, t) = a (1 - t) + b t, as GL's linear filter writes it.
template <typename Fetch>
glm::vec4 filter(const TexelFootprint::Taps& t, bool bilinear, Fetch&& fetch) {
  if (!bilinear) return fetch(t.i0, t.j0);
  const glm::vec4 top = glm::mix(fetch(t.i0, t.j0), fetch(t.i1, t.j0), t.alpha);
  const glm::vec4 bottom = glm::mix(fetch(t.i0, t.j1), fetch(t.i1, t.j1), t.alpha);
  return glm::mix(top, bottom, t.beta);
}

// The footprint's one or two levels, blended; Level(k) gives level k's fetch.
template <typename Level>
glm::vec4 sample_levels(const TexelFootprint& f, Level&& level) {
  const glm::vec4 first = filter(f.taps[0], f.bilinear, level(f.level[0]));
  if (f.levels == 1) return first;
  return glm::mix(first, filter(f.taps[1], f.bilinear, level(f.level[1])), f.level_weight);
}

// A float texel as linear RGBA: grey spread over RGB, alpha 1 where there is none.
template <int Channels>
glm::vec4 float_texel(const float* t) {
  if constexpr (Channels == 1) return {t[0], t[0], t[0], 1.0f};
  if constexpr (Channels == 2) return {t[0], t[0], t[0], t[1]};
  if constexpr (Channels == 3) return {t[0], t[1], t[2], 1.0f};
  if constexpr (Channels == 4) return {t[0], t[1], t[2], t[3]};
}

template <int Channels>
glm::vec4 sample_float(const Texture& texture, const TexelFootprint& f) {
  return sample_levels(f, [&](int d) {
    const TextureLevel& l = texture.levels[d];
    return [data = l.texels.data(), width = std::size_t(l.width)](int i, int j) {
      return float_texel<Channels>(data + (std::size_t(j) * width + i) * Channels);
    };
  });
}

// rgba8: one 4-byte load a texel, each code decoded by a 256-entry table
// (RGB through the texture's own: sRGB or linear; alpha always linear).
glm::vec4 sample_rgba8(const Texture& texture, const TexelFootprint& f) {
  const TexelCodeTables& tables = texel_code_tables();
  const float* rgb = texture.encoding == TextureEncoding::srgb ? tables.srgb : tables.linear;
  const float* a = tables.linear;
  return sample_levels(f, [&](int d) {
    const TextureLevel& l = texture.levels[d];
    return [data = l.rgba8.data(), width = l.width, height = l.height, rgb, a](int i, int j) {
      const std::uint32_t t = data[rgba8_index(width, height, i, j)];
      return glm::vec4(rgb[t & 0xff], rgb[(t >> 8) & 0xff], rgb[(t >> 16) & 0xff], a[t >> 24]);
    };
  });
}

}  // namespace

TexelFootprint texel_footprint(const Texture& texture, glm::vec2 uv, float lambda) {
  const Sampler& s = texture.sampler;
  TexelFootprint f;
  const bool nearest_mipmaps = s.min == MinFilter::nearest_mipmap_nearest || s.min == MinFilter::nearest_mipmap_linear;
  const float c = s.mag == MagFilter::linear && nearest_mipmaps ? 0.5f : 0.0f;
  // NaN lambda (degenerate derivatives) magnifies, like lambda = -infinity.
  if (!(lambda > c)) {
    set_level(f, 0, texture, 0, s.mag == MagFilter::linear, uv);
    return f;
  }
  const int q = static_cast<int>(texture.levels.size()) - 1;  // the last level
  switch (s.min) {
    case MinFilter::nearest: set_level(f, 0, texture, 0, false, uv); return f;
    case MinFilter::linear: set_level(f, 0, texture, 0, true, uv); return f;
    case MinFilter::nearest_mipmap_nearest:
    case MinFilter::linear_mipmap_nearest: {
      // d = ceil(lambda + 1/2) - 1 for lambda > 1/2 (else 0), at most q.
      const int d = lambda <= 0.5f || lambda > q + 0.5f ? (lambda <= 0.5f ? 0 : q)
                                                        : static_cast<int>(std::ceil(lambda + 0.5f)) - 1;
      set_level(f, 0, texture, d, s.min == MinFilter::linear_mipmap_nearest, uv);
      return f;
    }
    case MinFilter::nearest_mipmap_linear:
    case MinFilter::linear_mipmap_linear: {
      const bool bilinear = s.min == MinFilter::linear_mipmap_linear;
      if (lambda >= q) {
        set_level(f, 0, texture, q, bilinear, uv);
        return f;
      }
      const int d1 = static_cast<int>(std::floor(lambda));
      set_level(f, 0, texture, d1, bilinear, uv);
      set_level(f, 1, texture, d1 + 1, bilinear, uv);
      f.levels = 2;
      f.level_weight = lambda - static_cast<float>(d1);
      return f;
    }
  }
  set_level(f, 0, texture, 0, false, uv);
  return f;
}

glm::vec4 sample_footprint(const Texture& texture, const TexelFootprint& f) {
  if (texture.storage == TexelStorage::rgba8) return sample_rgba8(texture, f);
  switch (texture.channels) {
    case 1: return sample_float<1>(texture, f);
    case 2: return sample_float<2>(texture, f);
    case 3: return sample_float<3>(texture, f);
    default: return sample_float<4>(texture, f);
  }
}

bool shares_footprint(const Texture& a, const Texture& b) {
  return a.width == b.width && a.height == b.height && a.levels.size() == b.levels.size() &&
         a.sampler.wrap_s == b.sampler.wrap_s && a.sampler.wrap_t == b.sampler.wrap_t && a.sampler.mag == b.sampler.mag &&
         a.sampler.min == b.sampler.min;
}

glm::vec4 sample_texture(const Texture& texture, glm::vec2 uv, float lambda) {
  return sample_footprint(texture, texel_footprint(texture, uv, lambda));
}

glm::vec4 texel(const Texture& texture, int level, int i, int j) {
  TexelFootprint f;
  f.level[0] = level;
  f.taps[0].i0 = f.taps[0].i1 = i;
  f.taps[0].j0 = f.taps[0].j1 = j;
  return sample_footprint(texture, f);
}

}  // namespace valgus
