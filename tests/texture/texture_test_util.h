#pragma once
// Small textures built by hand for the sampling tests: texel values chosen so
// that each one identifies where it came from.
#include <valgus/texture.h>

#include <utility>
#include <vector>

namespace valgus {

// A one-channel texture whose level 0 holds `texels` (row-major, top row
// first), taken as linear data, with the given sampler.
inline Texture grey_texture(int width, int height, std::vector<float> texels, const Sampler& sampler) {
  Texture t;
  t.width = width;
  t.height = height;
  t.channels = 1;
  t.sampler = sampler;
  TextureLevel level;
  level.width = width;
  level.height = height;
  level.texels = std::move(texels);
  t.levels.push_back(std::move(level));
  return t;
}

inline Sampler sampler_of(MagFilter mag, MinFilter min, TextureWrap wrap = TextureWrap::repeat) {
  Sampler s;
  s.mag = mag;
  s.min = min;
  s.wrap_s = s.wrap_t = wrap;
  return s;
}

}  // namespace valgus
