// make_texture: codes to linear floats once, at load, so that filtering (the
// mipmaps, bilinear and trilinear sampling) averages light, not codes.
#include "texture/image_header.h"

#include <valgus/texture.h>

#include <algorithm>
#include <cstring>
#include <utility>

namespace valgus {
namespace {

bool uses_mipmaps(MinFilter min) { return min != MinFilter::nearest && min != MinFilter::linear; }

// One float per code value for each channel kind (colour, and alpha or
// linear data), so that a 16-bit image costs 2 x 65536 evaluations, not one
// per sample.
std::vector<float> code_table(unsigned max_code, bool srgb) {
  std::vector<float> table(max_code + 1);
  for (unsigned c = 0; c <= max_code; ++c) {
    table[c] = srgb ? srgb_code_to_linear(c, max_code) : static_cast<float>(static_cast<double>(c) / max_code);
  }
  return table;
}

}  // namespace

std::uint64_t texture_bytes(const ImageHeader& header, const Sampler& sampler) {
  std::uint64_t w = header.width, h = header.height;
  std::uint64_t texels = w * h;
  // The same halving as next_mip_level, level by level.
  while (uses_mipmaps(sampler.min) && (w > 1 || h > 1)) {
    w = std::max<std::uint64_t>(1, w / 2);
    h = std::max<std::uint64_t>(1, h / 2);
    texels += w * h;
  }
  return texels * std::uint64_t(header.channels) * sizeof(float);
}

Texture make_texture(const DecodedImage& image, TextureEncoding encoding, const Sampler& sampler, std::string source) {
  Texture texture;
  texture.source = std::move(source);
  texture.width = image.width;
  texture.height = image.height;
  texture.channels = image.channels;
  texture.encoding = encoding;
  texture.sampler = sampler;
  const unsigned max_code = image.bit_depth == 16 ? 65535u : 255u;
  const std::vector<float> colour = code_table(max_code, encoding == TextureEncoding::srgb);
  const std::vector<float> linear = encoding == TextureEncoding::srgb ? code_table(max_code, false) : colour;
  // Alpha is the last channel of grey+alpha and RGBA, and always linear.
  const bool has_alpha = image.channels == 2 || image.channels == 4;
  TextureLevel level;
  level.width = image.width;
  level.height = image.height;
  const std::size_t count = std::size_t(image.width) * image.height * image.channels;
  level.texels.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    unsigned code;
    if (image.bit_depth == 16) {
      std::uint16_t c16;
      std::memcpy(&c16, image.samples.data() + 2 * i, 2);
      code = c16;
    } else {
      code = image.samples[i];
    }
    const bool alpha = has_alpha && (i % image.channels) == std::size_t(image.channels - 1);
    level.texels[i] = alpha ? linear[code] : colour[code];
  }
  texture.levels.push_back(std::move(level));
  if (uses_mipmaps(sampler.min)) {
    while (texture.levels.back().width > 1 || texture.levels.back().height > 1) {
      texture.levels.push_back(next_mip_level(texture.levels.back(), texture.channels));
    }
  }
  return texture;
}

}  // namespace valgus
