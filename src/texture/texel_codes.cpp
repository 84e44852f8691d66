#include "texture/texel_codes.h"

#include "image/srgb_code.h"
#include "memory/huge_pages.h"

#include <tbb/parallel_for.h>

#include <algorithm>


namespace valgus {
namespace {

TexelCodeTables make_tables() {
  TexelCodeTables t;
  for (unsigned c = 0; c < 256; ++c) {
    t.srgb[c] = srgb_code_to_linear(c, 255);
    t.linear[c] = static_cast<float>(static_cast<double>(c) / 255);
  }
  return t;
}

// round(255 clamp(v, 0, 1)), halves away from zero as std::lround: x + 1/2
// is exact in double for a float x >= 0, so truncating it is the rounding.
unsigned linear_code(float v) {
  return static_cast<unsigned>(static_cast<double>(std::clamp(v, 0.0f, 1.0f) * 255) + 0.5);
}

}  // namespace

std::vector<std::uint32_t> code_storage(std::size_t count) {
  std::vector<std::uint32_t> codes;
  codes.reserve(count);  // allocated, not yet touched
  memory::advise_huge_pages(codes.data(), count * sizeof(std::uint32_t));
  codes.resize(count);
  return codes;
}

const TexelCodeTables& texel_code_tables() {
  static const TexelCodeTables tables = make_tables();
  return tables;
}

std::vector<std::uint32_t> encode_rgba8(const TextureLevel& level, int channels, TextureEncoding encoding) {
  const std::vector<float>& texels = level.texels;
  const std::size_t count = texels.size() / channels;
  std::vector<std::uint32_t> codes = code_storage(count);
  const bool srgb = encoding == TextureEncoding::srgb, has_alpha = channels == 2 || channels == 4;
  const int colour = has_alpha ? channels - 1 : channels;
  const SrgbCodeTable& srgb_code = srgb_code_table();  // srgb_encode_8bit's table, looked up once
  const auto colour_code = [&](float v) { return srgb ? unsigned(srgb_code(v)) : linear_code(v); };
  const bool blocked = rgba8_blocked(level.width, level.height);
  tbb::parallel_for(tbb::blocked_range<int>(0, level.height, 16), [&](const tbb::blocked_range<int>& rows) {
    for (int j = rows.begin(); j < rows.end(); ++j) {
      std::uint32_t* row = codes.data() + rgba8_row(level.width, level.height, j);
      for (int i = 0; i < level.width; ++i) {
        const float* t = texels.data() + (std::size_t(j) * level.width + i) * channels;
        const unsigned red = colour_code(t[0]);
        const unsigned green = colour == 3 ? colour_code(t[1]) : red, blue = colour == 3 ? colour_code(t[2]) : red;
        row[rgba8_column(blocked, i)] = pack_rgba8(red, green, blue, has_alpha ? linear_code(t[channels - 1]) : 255u);
      }
    }
  });
  return codes;
}

std::vector<float> level_texels(const Texture& texture, int level) {
  const TextureLevel& l = texture.levels[level];
  if (texture.storage == TexelStorage::float32) return l.texels;
  const int n = texture.channels;
  std::vector<float> out(l.rgba8.size() * n);
  for (int j = 0; j < l.height; ++j) {
    for (int i = 0; i < l.width; ++i) {
      const glm::vec4 t = texel(texture, level, i, j);
      float* o = out.data() + (std::size_t(j) * l.width + i) * n;
      // rgba8 spread grey over RGB, so R is the grey.
      if (n == 1) o[0] = t.x;
      else if (n == 2) o[0] = t.x, o[1] = t.w;
      else if (n == 3) o[0] = t.x, o[1] = t.y, o[2] = t.z;
      else o[0] = t.x, o[1] = t.y, o[2] = t.z, o[3] = t.w;
    }
  }
  return out;
}

}  // namespace valgus
