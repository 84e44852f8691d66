// Mip levels and level 0 against values worked by hand: the sRGB formula of
// IEC 61966-2-1 in double for every code, box-filter means, odd sizes.
#include "texture/texture_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace valgus {
namespace {

// IEC 61966-2-1, written here from the standard for the test.
double srgb_to_linear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

DecodedImage codes_image(int width, int height, int channels, std::vector<std::uint8_t> codes) {
  DecodedImage image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.bit_depth = 8;
  image.samples = std::move(codes);
  return image;
}

TEST(TextureMipmap, SrgbDecodeOfEveryEightBitCode) {
  std::vector<std::uint8_t> codes(256);
  for (int c = 0; c < 256; ++c) codes[c] = static_cast<std::uint8_t>(c);
  const Texture t = make_texture(codes_image(256, 1, 1, codes), TextureEncoding::srgb, Sampler{}, "codes");
  for (int c = 0; c < 256; ++c) {
    const float want = static_cast<float>(srgb_to_linear(c / 255.0));
    // The rgba8 level keeps the code; the 256-entry table decodes it.
    EXPECT_EQ(t.levels[0].rgba8[c], 0xff000000u | 0x010101u * c) << c;
    EXPECT_EQ(texel(t, 0, c, 0), glm::vec4(want, want, want, 1.0f)) << c;
    EXPECT_EQ(srgb_code_to_linear(c, 255), want) << c;
  }
  // Spot values from the formula worked by hand: 10/255 lies on the linear
  // segment (0.0392157 / 12.92), 128/255 on the power one.
  EXPECT_NEAR(texel(t, 0, 10, 0).x, 0.0030353, 1e-7);
  EXPECT_NEAR(texel(t, 0, 128, 0).x, 0.2158605, 1e-7);
  // Linear data is only scaled.
  const Texture data = make_texture(codes_image(256, 1, 1, codes), TextureEncoding::linear, Sampler{}, "codes");
  for (int c = 0; c < 256; ++c) EXPECT_EQ(texel(data, 0, c, 0).z, static_cast<float>(c / 255.0)) << c;
}

TEST(TextureMipmap, AlphaStaysLinearInSrgbTextures) {
  const Texture t = make_texture(codes_image(1, 1, 4, {128, 128, 128, 128}), TextureEncoding::srgb, Sampler{}, "x");
  EXPECT_EQ(texel(t, 0, 0, 0).x, static_cast<float>(srgb_to_linear(128 / 255.0)));
  EXPECT_EQ(texel(t, 0, 0, 0).w, static_cast<float>(128 / 255.0));
}

TEST(TextureMipmap, SixteenBitCodes) {
  DecodedImage image;
  image.width = 2;
  image.height = 1;
  image.channels = 1;
  image.bit_depth = 16;
  const std::uint16_t codes[2] = {0, 32768};
  image.samples.resize(4);
  std::memcpy(image.samples.data(), codes, 4);
  const Texture t = make_texture(image, TextureEncoding::srgb, Sampler{}, "x");
  EXPECT_EQ(t.storage, TexelStorage::float32);  // 16 bits do not fit 8-bit codes
  EXPECT_EQ(t.levels[0].texels[1], static_cast<float>(srgb_to_linear(32768 / 65535.0)));
}

TEST(TextureMipmap, ChainDownToOneByOneInLinearLight) {
  // 4 x 2 sRGB: codes 0 and 255 alternate; level 1 (2 x 1) averages light:
  // 0.5, not the code-space mean 127.5 (which would be linear 0.2122).
  // Stored as the nearest sRGB code: 255 (1.055 0.5^(1 / 2.4) - 0.055) =
  // 255 x 0.735357 = 187.52, code 188, which decodes to 0.502886.
  const Texture t = make_texture(codes_image(4, 2, 1, {0, 255, 0, 255, 255, 0, 255, 0}), TextureEncoding::srgb,
                                 Sampler{}, "x");
  ASSERT_EQ(t.levels.size(), 3u);  // 4x2, 2x1, 1x1
  EXPECT_EQ(t.levels[1].width, 2);
  EXPECT_EQ(t.levels[1].height, 1);
  EXPECT_EQ(t.levels[1].rgba8[0], 0xff000000u | 0x010101u * 188);
  EXPECT_EQ(t.levels[1].rgba8[1], 0xff000000u | 0x010101u * 188);
  EXPECT_NEAR(texel(t, 1, 0, 0).x, 0.502886, 1e-6);
  EXPECT_EQ(t.levels[2].width, 1);
  EXPECT_EQ(t.levels[2].rgba8[0], 0xff000000u | 0x010101u * 188);
  // No chain when the sampler never minifies through mipmaps.
  Sampler plain;
  plain.min = MinFilter::linear;
  EXPECT_EQ(make_texture(codes_image(4, 2, 1, std::vector<std::uint8_t>(8)), TextureEncoding::srgb, plain, "x")
                .levels.size(), 1u);
}

// An sRGB RGBA level whose 2 x 2 block has codes (R) 0, 64, 128, 255 and
// alpha 0, 100, 200, 255: the next level's R is the mean of the four
// decoded values, worked by hand from the formula, re-encoded to the
// nearest code; alpha is the mean of the codes / 255, rounded; G and B
// (linear data in a linear texture: codes 10, 20, 30, 40 -> 25) too.
TEST(TextureMipmap, EightBitLevelIsTheLinearLightMeanReEncoded) {
  const Texture t = make_texture(codes_image(2, 2, 4, {0, 10, 10, 0, 64, 20, 20, 100, 128, 30, 30, 200, 255, 40, 40, 255}),
                                 TextureEncoding::srgb, Sampler{}, "x");
  ASSERT_EQ(t.levels.size(), 2u);
  // decode: 0, ((64/255 + 0.055) / 1.055)^2.4 = 0.0512695, 0.2158605, 1;
  // mean 0.3167825; encode: 1.055 x 0.3167825^(1/2.4) - 0.055 = 0.598486,
  // x 255 = 152.61: code 153.
  const double mean = (srgb_to_linear(0) + srgb_to_linear(64 / 255.0) + srgb_to_linear(128 / 255.0) + 1) / 4;
  EXPECT_NEAR(mean, 0.3167825, 1e-6);
  const std::uint32_t code = t.levels[1].rgba8[0];
  EXPECT_EQ(code & 0xff, 153u);
  // alpha: (0 + 100 + 200 + 255) / 4 = 138.75 -> 139.
  EXPECT_EQ(code >> 24, 139u);
  // G (sRGB too here): codes 10, 20, 30, 40 decode to 0.0030353,
  // 0.0069954, 0.0129830, 0.0212190; mean 0.0110582 encodes to
  // 0.106481 x 255 = 27.15: code 27 (not the code mean 25).
  EXPECT_EQ((code >> 8) & 0xff, 27u);
  const Texture data = make_texture(codes_image(2, 2, 4, {0, 10, 10, 0, 64, 20, 20, 100, 128, 30, 30, 200, 255, 40, 40, 255}),
                                    TextureEncoding::linear, Sampler{}, "x");
  // Linear: the code mean, (0 + 64 + 128 + 255) / 4 = 111.75 -> 112; 25.
  EXPECT_EQ(data.levels[1].rgba8[0] & 0xff, 112u);
  EXPECT_EQ((data.levels[1].rgba8[0] >> 8) & 0xff, 25u);
}

TEST(TextureMipmap, OddSizesKeepEveryTexel) {
  // 3 x 3 -> 1 x 1: the mean of all nine.
  TextureLevel l3{3, 3, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
  const TextureLevel n3 = next_mip_level(l3, 1);
  EXPECT_EQ(n3.width, 1);
  EXPECT_EQ(n3.height, 1);
  EXPECT_FLOAT_EQ(n3.texels[0], 5.0f);
  // 5 x 1 -> 2 x 1: footprints [0, 2.5) and [2.5, 5): weights 0.4 0.4 0.2 / 0.2 0.4 0.4.
  TextureLevel l5{5, 1, {10, 20, 30, 40, 50}};
  const TextureLevel n5 = next_mip_level(l5, 1);
  ASSERT_EQ(n5.width, 2);
  EXPECT_FLOAT_EQ(n5.texels[0], 0.4f * 10 + 0.4f * 20 + 0.2f * 30);  // 18
  EXPECT_FLOAT_EQ(n5.texels[1], 0.2f * 30 + 0.4f * 40 + 0.4f * 50);  // 42
  // 2 x 2 two channels: per-channel means.
  TextureLevel l2{2, 2, {1, 10, 2, 20, 3, 30, 4, 40}};
  const TextureLevel n2 = next_mip_level(l2, 2);
  EXPECT_FLOAT_EQ(n2.texels[0], 2.5f);
  EXPECT_FLOAT_EQ(n2.texels[1], 25.0f);
  // 1 x 3 -> 1 x 1.
  TextureLevel l13{1, 3, {3, 6, 9}};
  EXPECT_FLOAT_EQ(next_mip_level(l13, 1).texels[0], 6.0f);
}

// rgba8 levels in 4 x 4 blocks of one cache line (include/valgus/texture.h,
// rgba8_index): positions worked by hand, then a 16 x 16 image whose codes
// name their texel (each 2 x 2 square one code, so that its level 1, 8 x 8
// and also blocked, holds exactly those codes): each code sits at its
// block position in the vector, and texel() reads it back at (i, j).
TEST(TextureMipmap, Rgba8LevelsInFourByFourBlocks) {
  EXPECT_EQ(rgba8_index(8, 8, 3, 0), 3u);
  EXPECT_EQ(rgba8_index(8, 8, 0, 1), 4u);
  EXPECT_EQ(rgba8_index(8, 8, 4, 0), 16u);   // the second block
  EXPECT_EQ(rgba8_index(8, 8, 0, 4), 32u);   // the third: the second block row
  EXPECT_EQ(rgba8_index(8, 8, 5, 6), 57u);   // block 3, row 2, column 1: 48 + 8 + 1
  EXPECT_EQ(rgba8_index(12, 8, 9, 5), 85u);  // 3 blocks a row: block 5 = 80, + 4 + 1
  EXPECT_EQ(rgba8_index(6, 4, 5, 3), 23u);   // 6 wide: row-major
  EXPECT_EQ(rgba8_index(8, 2, 7, 1), 15u);   // 2 high: row-major
  const auto code = [](int i, int j) { return 3 * ((i >> 1) + 8 * (j >> 1)); };
  std::vector<std::uint8_t> codes(16 * 16);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) codes[std::size_t(j) * 16 + i] = static_cast<std::uint8_t>(code(i, j));
  Sampler mipmapped;
  mipmapped.min = MinFilter::linear_mipmap_linear;
  const Texture t = make_texture(codes_image(16, 16, 1, codes), TextureEncoding::linear, mipmapped, "blocks");
  ASSERT_EQ(t.storage, TexelStorage::rgba8);
  ASSERT_GE(t.levels.size(), 2u);
  for (int level = 0; level < 2; ++level) {
    const int size = 16 >> level;
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) {
        const int c = level == 0 ? code(i, j) : code(2 * i, 2 * j);
        EXPECT_EQ(t.levels[level].rgba8[rgba8_index(size, size, i, j)] & 0xffu, unsigned(c)) << level << " " << i << " " << j;
        EXPECT_EQ(texel(t, level, i, j).x, float(c / 255.0)) << level << " " << i << " " << j;
      }
  }
}

}  // namespace
}  // namespace valgus
