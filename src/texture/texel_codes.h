#pragma once
// 8-bit texel codes (TexelStorage::rgba8, docs/design.md "Texel formats"):
// the tables that decode them as they are sampled, and the packing of a
// float level back into codes for the mip chain.
#include <valgus/texture.h>

#include <cstdint>
#include <vector>

namespace valgus {

// Every 8-bit code's value: srgb[c] = srgb_code_to_linear(c, 255) (the exact
// IEC 61966-2-1 curve, rounded once to float), linear[c] = float(c / 255).
// What GL's SRGB8_ALPHA8 and RGBA8 formats return for each code. (The
// scalar sampler makes four table loads a texel; the lanes sampler,
// sample_lanes.h, gathers sRGB codes from `srgb` and divides linear codes by
// 255 in float, which gives `linear` exactly.)
struct TexelCodeTables {
  float srgb[256];
  float linear[256];
};
const TexelCodeTables& texel_code_tables();

// One texel's four codes in a word, R in the lowest byte.
inline std::uint32_t pack_rgba8(unsigned r, unsigned g, unsigned b, unsigned a) {
  return r | g << 8 | b << 16 | a << 24;
}

// `count` words for a level's codes, asked to be backed by 2 MiB pages
// where the system allows it (Linux: madvise(MADV_HUGEPAGE) before the
// first touch): a 2048-wide level's rows of 4 x 4 blocks are 32 KiB apart,
// so with 4 KiB pages a footprint that crosses a block row is two TLB
// entries, and a tile's walk down the texture a new one every 4 texels.
// A hint: the codes are the same either way.
std::vector<std::uint32_t> code_storage(std::size_t count);

// A float level's texels (`channels` floats a texel, linear light) as rgba8
// codes in rgba8_index() order: RGB of sRGB textures encoded exactly
// (srgb_encode_8bit: the nearest code of the curve), linear RGB and alpha
// as round(255 clamp(v, 0, 1)); grey spread over RGB, alpha 255 where there
// is none.
std::vector<std::uint32_t> encode_rgba8(const TextureLevel& level, int channels, TextureEncoding encoding);

}  // namespace valgus
