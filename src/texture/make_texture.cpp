// make_texture: 8-bit images keep their codes (rgba8, decoded by table when
// sampled), others become linear floats once, at load. Either way filtering
// (the mipmaps, bilinear and trilinear sampling) averages light, not codes:
// the mip chain is built from linear floats and, for rgba8, re-encoded.
#include "texture/image_header.h"
#include "texture/texel_codes.h"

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
  const std::uint64_t level0_floats = std::uint64_t(header.width) * header.height * header.channels * sizeof(float);
  // rgba8 for 8-bit images: one 4-byte word a texel whatever the channels,
  // and while the chain is built, the float level 0 it is built from.
  if (header.bit_depth == 8) return texels * sizeof(std::uint32_t) + (uses_mipmaps(sampler.min) ? level0_floats : 0);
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
  // Level 0 in float: the texture itself for 16-bit images, what an 8-bit
  // image's mip chain is built from (not made when it has no chain).
  const bool floats = image.bit_depth == 16 || uses_mipmaps(sampler.min);
  const std::size_t count = floats ? std::size_t(image.width) * image.height * image.channels : 0;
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
  if (image.bit_depth == 16) {
    texture.levels.push_back(std::move(level));
    if (uses_mipmaps(sampler.min)) {
      while (texture.levels.back().width > 1 || texture.levels.back().height > 1) {
        texture.levels.push_back(next_mip_level(texture.levels.back(), texture.channels));
      }
    }
    return texture;
  }
  // 8-bit: level 0 holds the file's codes; each further level is the float
  // box filter of the float level above (never of re-encoded codes, so that
  // rounding does not accumulate down the chain), rounded to codes.
  texture.storage = TexelStorage::rgba8;
  TextureLevel codes{level.width, level.height, {}, {}};
  codes.rgba8 = code_storage(std::size_t(image.width) * image.height);
  const int n = image.channels;
  const std::uint8_t* c = image.samples.data();
  const bool blocked = rgba8_blocked(image.width, image.height);
  for (int j = 0; j < image.height; ++j) {
    std::uint32_t* row = codes.rgba8.data() + rgba8_row(image.width, image.height, j);
    for (int i = 0; i < image.width; ++i, c += n) {
      std::uint32_t& code = row[rgba8_column(blocked, i)];
      if (n == 1) code = pack_rgba8(c[0], c[0], c[0], 255);
      else if (n == 2) code = pack_rgba8(c[0], c[0], c[0], c[1]);
      else if (n == 3) code = pack_rgba8(c[0], c[1], c[2], 255);
      else code = pack_rgba8(c[0], c[1], c[2], c[3]);
    }
  }
  texture.levels.push_back(std::move(codes));
  if (uses_mipmaps(sampler.min)) {
    while (level.width > 1 || level.height > 1) {
      level = next_mip_level(level, n);
      texture.levels.push_back({level.width, level.height, {}, encode_rgba8(level, n, encoding)});
    }
  }
  return texture;
}

}  // namespace valgus
