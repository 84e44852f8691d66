// Sampling against hand-computed values: texel centres, wrap indices from
// OpenGL's table 8.20 worked by hand, bilinear weights, the level chosen for
// a known minification, trilinear blends.
#include "texture/texture_test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace valgus {
namespace {

constexpr Sampler kNearest = {TextureWrap::repeat, TextureWrap::repeat, MagFilter::nearest, MinFilter::nearest};

// An 8 x 4 checkerboard whose texels also carry their index: (i + 8 j) for
// dark squares, 100 + (i + 8 j) for light ones.
Texture checkerboard(const Sampler& sampler) {
  std::vector<float> texels;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 8; ++i) texels.push_back(((i + j) % 2 ? 100.0f : 0.0f) + float(i + 8 * j));
  return grey_texture(8, 4, texels, sampler);
}

TEST(TextureSampling, TexelCentresReturnTheTexelExactly) {
  for (const MagFilter mag : {MagFilter::nearest, MagFilter::linear}) {
    const Texture t = checkerboard(sampler_of(mag, MinFilter::linear));
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 8; ++i) {
        const glm::vec2 centre((i + 0.5f) / 8, (j + 0.5f) / 4);
        const float want = ((i + j) % 2 ? 100.0f : 0.0f) + float(i + 8 * j);
        EXPECT_EQ(sample_texture(t, centre, -INFINITY).x, want) << i << "," << j;
        EXPECT_EQ(sample_texture(t, centre, -INFINITY).w, 1.0f);
      }
    }
  }
}

TEST(TextureSampling, NearestPicksTheTexelContainingTheCoordinate) {
  const Texture t = checkerboard(kNearest);
  // u = 0.374 * 8 = 2.992 -> column 2; v = 0.251 * 4 = 1.004 -> row 1.
  EXPECT_EQ(sample_texture(t, {0.374f, 0.251f}, 0).x, 100.0f + 10);
  // Exactly on the edge between columns 2 and 3 (u = 3): floor gives 3.
  EXPECT_EQ(sample_texture(t, {0.375f, 0.125f}, 0).x, 100.0f + 3);
}

TEST(TextureSampling, WrapIndicesAtAndBeyondTheBorders) {
  // Size 4. repeat: i mod 4.
  const std::pair<int, int> repeat[] = {{0, 0}, {3, 3}, {4, 0}, {5, 1}, {-1, 3}, {-4, 0}, {-5, 3}, {1001, 1}};
  for (auto [i, want] : repeat) EXPECT_EQ(wrap_texel(i, 4, TextureWrap::repeat), want) << i;
  const std::pair<int, int> clamp[] = {{0, 0}, {3, 3}, {4, 3}, {-1, 0}, {-100, 0}, {100, 3}};
  for (auto [i, want] : clamp) EXPECT_EQ(wrap_texel(i, 4, TextureWrap::clamp_to_edge), want) << i;
  // Mirrored: ... 3 2 1 0 | 0 1 2 3 | 3 2 1 0 | 0 1 2 3 ...
  const std::pair<int, int> mirrored[] = {{0, 0}, {3, 3}, {4, 3}, {5, 2}, {7, 0}, {8, 0}, {9, 1},
                                          {-1, 0}, {-2, 1}, {-4, 3}, {-5, 3}, {-8, 0}, {-9, 0}};
  for (auto [i, want] : mirrored) EXPECT_EQ(wrap_texel(i, 4, TextureWrap::mirrored_repeat), want) << i;
  // Size 1 stays 0 in every mode.
  for (const TextureWrap w : {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat})
    for (int i = -3; i <= 3; ++i) EXPECT_EQ(wrap_texel(i, 1, w), 0);
}

TEST(TextureSampling, WrapModesWhenSampling) {
  // Row 0 of the checkerboard: 0, 101, 2, 103, 4, 105, 6, 107.
  const float v = 0.125f;
  Sampler s = kNearest;
  // u = 1.0625 -> texel 8.5 -> column 8.
  s.wrap_s = TextureWrap::repeat;
  EXPECT_EQ(sample_texture(checkerboard(s), {1.0625f, v}, 0).x, 0.0f);       // 8 mod 8 = 0
  EXPECT_EQ(sample_texture(checkerboard(s), {-0.0625f, v}, 0).x, 107.0f);    // -1 -> 7
  s.wrap_s = TextureWrap::clamp_to_edge;
  EXPECT_EQ(sample_texture(checkerboard(s), {1.0625f, v}, 0).x, 107.0f);     // 7
  EXPECT_EQ(sample_texture(checkerboard(s), {-3.0f, v}, 0).x, 0.0f);
  s.wrap_s = TextureWrap::mirrored_repeat;
  EXPECT_EQ(sample_texture(checkerboard(s), {1.0625f, v}, 0).x, 107.0f);     // 8 -> 7
  EXPECT_EQ(sample_texture(checkerboard(s), {1.3125f, v}, 0).x, 105.0f);     // 10.5 -> 10 -> 5
  EXPECT_EQ(sample_texture(checkerboard(s), {-0.0625f, v}, 0).x, 0.0f);      // -1 -> 0
  // Bilinear at u = 0 (texel coordinate -1/2 -> columns -1 and 0, weight 1/2).
  s.mag = MagFilter::linear;
  s.wrap_s = TextureWrap::repeat;
  EXPECT_FLOAT_EQ(sample_texture(checkerboard(s), {0.0f, v}, 0).x, (107.0f + 0.0f) / 2);
  s.wrap_s = TextureWrap::clamp_to_edge;
  EXPECT_FLOAT_EQ(sample_texture(checkerboard(s), {0.0f, v}, 0).x, 0.0f);
  s.wrap_s = TextureWrap::mirrored_repeat;
  EXPECT_FLOAT_EQ(sample_texture(checkerboard(s), {0.0f, v}, 0).x, 0.0f);  // -1 mirrors to 0
}

TEST(TextureSampling, BilinearBetweenFourKnownTexels) {
  // a b / c d with clamp, sampled where u - 1/2 = 0.25 and v - 1/2 = 0.375
  // (s = 0.75 / 2, t = 0.875 / 2).
  const float a = 1, b = 3, c = 10, d = 50;
  const Texture t = grey_texture(2, 2, {a, b, c, d}, sampler_of(MagFilter::linear, MinFilter::linear,
                                                               TextureWrap::clamp_to_edge));
  const float al = 0.25f, be = 0.375f;
  const float want = (1 - al) * (1 - be) * a + al * (1 - be) * b + (1 - al) * be * c + al * be * d;
  EXPECT_FLOAT_EQ(sample_texture(t, {0.375f, 0.4375f}, -1).x, want);
  EXPECT_FLOAT_EQ(want, 8.4375f);  // 0.46875 + 0.46875 + 2.8125 + 4.6875
  EXPECT_FLOAT_EQ(sample_texture(t, {0.5f, 0.5f}, -1).x, (a + b + c + d) / 4);
}

// A 64 x 64 texture whose levels are constant: level k holds the value k.
Texture level_marked(MinFilter min) {
  Texture t = grey_texture(64, 64, std::vector<float>(64 * 64, 0.0f), sampler_of(MagFilter::linear, min));
  for (int k = 1, size = 32; size >= 1; ++k, size /= 2) {
    TextureLevel level;
    level.width = level.height = size;
    level.texels.assign(std::size_t(size) * size, float(k));
    t.levels.push_back(level);
  }
  return t;
}

TEST(TextureSampling, LevelOfDetailFromDerivatives) {
  const Texture t = level_marked(MinFilter::nearest_mipmap_nearest);
  ASSERT_EQ(t.levels.size(), 7u);  // 64, 32, ..., 1
  // 4 texels per pixel along x: rho = 4, lambda = 2.
  EXPECT_FLOAT_EQ(texture_lod(t, {4.0f / 64, 0}, {0, 1.0f / 64}), 2.0f);
  // rho is the longer of the two axes' lengths: (3, 4) texels -> 5.
  EXPECT_FLOAT_EQ(texture_lod(t, {0, 1.0f / 64}, {3.0f / 64, 4.0f / 64}), std::log2(5.0f));
  // Non-square: 128 x 32 with du/dx = 1/32 -> 4 texels along s.
  const Texture wide = grey_texture(128, 32, std::vector<float>(128 * 32), kNearest);
  EXPECT_FLOAT_EQ(texture_lod(wide, {1.0f / 32, 0}, {0, 1.0f / 32}), 2.0f);
}

TEST(TextureSampling, MipmapNearestLevelChoice) {
  const Texture t = level_marked(MinFilter::nearest_mipmap_nearest);
  const glm::vec2 uv(0.3f, 0.6f);
  const float lambda = texture_lod(t, {4.0f / 64, 0}, {0, 4.0f / 64});
  EXPECT_EQ(sample_texture(t, uv, lambda).x, 2.0f);  // d = ceil(2.5) - 1
  // Linear magnification with *_mipmap_nearest: c = 1/2, so lambda = 0.5
  // still magnifies (level 0) and 0.6 minifies at level ceil(1.1) - 1 = 1.
  EXPECT_EQ(sample_texture(t, uv, 0.5f).x, 0.0f);
  EXPECT_EQ(sample_texture(t, uv, 0.6f).x, 1.0f);
  EXPECT_EQ(sample_texture(t, uv, 1.49f).x, 1.0f);
  EXPECT_EQ(sample_texture(t, uv, 1.51f).x, 2.0f);
  EXPECT_EQ(sample_texture(t, uv, 40.0f).x, 6.0f);  // clamped to the last level
}

TEST(TextureSampling, TrilinearBlendsTheTwoNearestLevels) {
  const Texture t = level_marked(MinFilter::linear_mipmap_linear);
  const glm::vec2 uv(0.3f, 0.6f);
  EXPECT_FLOAT_EQ(sample_texture(t, uv, 2.25f).x, 2.25f);  // 0.75 * 2 + 0.25 * 3
  EXPECT_FLOAT_EQ(sample_texture(t, uv, 5.5f).x, 5.5f);
  EXPECT_FLOAT_EQ(sample_texture(t, uv, 7.0f).x, 6.0f);  // beyond the last level
  // lambda <= 0 magnifies: level 0.
  EXPECT_FLOAT_EQ(sample_texture(t, uv, 0.0f).x, 0.0f);
  EXPECT_FLOAT_EQ(sample_texture(t, uv, NAN).x, 0.0f);
}

TEST(TextureSampling, NonMipmappedMinificationStaysOnLevelZero) {
  Texture t = level_marked(MinFilter::linear);
  EXPECT_FLOAT_EQ(sample_texture(t, {0.3f, 0.6f}, 3.0f).x, 0.0f);
}

TEST(TextureSampling, GreyAndAlphaExpandToRgba) {
  Texture t = grey_texture(1, 1, {0.25f, 0.5f}, kNearest);
  t.channels = 2;
  const glm::vec4 c = sample_texture(t, {0.5f, 0.5f}, 0);
  EXPECT_EQ(c, glm::vec4(0.25f, 0.25f, 0.25f, 0.5f));
}

TEST(TextureSampling, KhrTextureTransformMatrix) {
  // The extension's example: offset (0.5, 0), rotation pi/2, scale (2, 1).
  TextureTransform tr;
  tr.offset = {0.5f, 0.0f};
  tr.rotation = float(M_PI / 2);
  tr.scale = {2.0f, 1.0f};
  // (1, 0) -> scale (2, 0) -> rotate (cos*2 + sin*0, -sin*2 + cos*0) = (0, -2) -> (0.5, -2).
  const glm::vec2 a = apply_texture_transform(tr, {1.0f, 0.0f});
  EXPECT_NEAR(a.x, 0.5f, 1e-6f);
  EXPECT_NEAR(a.y, -2.0f, 1e-6f);
  // (0, 1) -> (0, 1) -> (1, 0) -> (1.5, 0).
  const glm::vec2 b = apply_texture_transform(tr, {0.0f, 1.0f});
  EXPECT_NEAR(b.x, 1.5f, 1e-6f);
  EXPECT_NEAR(b.y, 0.0f, 1e-6f);
  // Derivatives take no offset.
  const glm::vec2 d = transform_texture_derivative(tr, {0.0f, 1.0f});
  EXPECT_NEAR(d.x, 1.0f, 1e-6f);
  EXPECT_NEAR(d.y, 0.0f, 1e-6f);
  EXPECT_EQ(apply_texture_transform(TextureTransform{}, {0.3f, 0.7f}), glm::vec2(0.3f, 0.7f));
}

}  // namespace
}  // namespace valgus

namespace valgus {
namespace {

// A 16 x 8 RGBA texture of 8-bit codes (rgba8) whose texels vary in every
// channel, with the given sampler and encoding.
Texture code_texture(const Sampler& sampler, TextureEncoding encoding, int seed) {
  DecodedImage image;
  image.width = 16;
  image.height = 8;
  image.channels = 4;
  for (int k = 0; k < 16 * 8 * 4; ++k) image.samples.push_back(static_cast<std::uint8_t>((k * 37 + seed * 101) % 256));
  return make_texture(image, encoding, sampler, "codes");
}

// The footprint of one texture read through another of the same sizes and
// sampler gives exactly that texture's own sample_texture, for every
// filter, wrap mode, level of detail and storage; and a footprint is not
// shared across sizes or samplers.
TEST(TextureSampling, SharedFootprintEqualsSeparateSampling) {
  const MinFilter mins[] = {MinFilter::nearest, MinFilter::linear, MinFilter::nearest_mipmap_nearest,
                            MinFilter::linear_mipmap_nearest, MinFilter::nearest_mipmap_linear,
                            MinFilter::linear_mipmap_linear};
  for (const MinFilter min : mins) {
    for (const MagFilter mag : {MagFilter::nearest, MagFilter::linear}) {
      for (const TextureWrap wrap : {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat}) {
        const Sampler s = sampler_of(mag, min, wrap);
        const Texture a = code_texture(s, TextureEncoding::srgb, 1);
        const Texture b = code_texture(s, TextureEncoding::linear, 2);
        ASSERT_TRUE(shares_footprint(a, b));
        for (int k = 0; k < 200; ++k) {
          const glm::vec2 uv(-1.3f + 0.0371f * k, 2.1f - 0.0213f * k);
          const float lambda = -1.0f + 0.031f * k;
          const TexelFootprint f = texel_footprint(a, uv, lambda);
          EXPECT_EQ(sample_footprint(b, f), sample_texture(b, uv, lambda)) << k;
          EXPECT_EQ(sample_footprint(a, f), sample_texture(a, uv, lambda)) << k;
        }
      }
    }
  }
  const Sampler trilinear = sampler_of(MagFilter::linear, MinFilter::linear_mipmap_linear);
  const Texture a = code_texture(trilinear, TextureEncoding::srgb, 1);
  EXPECT_FALSE(shares_footprint(a, code_texture(sampler_of(MagFilter::linear, MinFilter::linear), TextureEncoding::srgb, 1)));
  EXPECT_FALSE(shares_footprint(a, code_texture(sampler_of(MagFilter::nearest, MinFilter::linear_mipmap_linear), TextureEncoding::srgb, 1)));
  EXPECT_FALSE(shares_footprint(a, checkerboard(trilinear)));  // 8 x 4
}

// Bilinear between four rgba8 texels worked by hand: sRGB codes are decoded
// first (GL filters SRGB8_ALPHA8 after decoding), so the midpoint of codes
// 0 and 255 is linear 0.5, not the code 127.5.
TEST(TextureSampling, EightBitCodesAreFilteredAfterDecoding) {
  DecodedImage image;
  image.width = 2;
  image.height = 1;
  image.channels = 4;
  image.samples = {0, 0, 0, 0, 255, 255, 255, 255};
  const Sampler s = sampler_of(MagFilter::linear, MinFilter::linear, TextureWrap::clamp_to_edge);
  const Texture t = make_texture(image, TextureEncoding::srgb, s, "x");
  ASSERT_EQ(t.storage, TexelStorage::rgba8);
  const glm::vec4 mid = sample_texture(t, {0.5f, 0.5f}, -INFINITY);
  EXPECT_EQ(mid, glm::vec4(0.5f));
  // A quarter of the way from texel 0's centre (u = 0.25) to texel 1's (0.75).
  EXPECT_FLOAT_EQ(sample_texture(t, {0.375f, 0.5f}, -INFINITY).x, 0.25f);
}

}  // namespace
}  // namespace valgus
