// The lanes sampler (texture/sample_lanes.h) against the scalar sampler bit
// for bit over random points, samplers, wrap modes and sizes (1 x 1 and
// non-square included), and against values worked by hand from OpenGL 4.6
// section 8.14: the bilinear mean of sRGB texels decoded by the IEC
// 61966-2-1 formula before filtering, and the levels chosen for known
// minifications.
#include "texture/sample_lanes.h"
#include "texture/texel_codes.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>
#include <vector>

namespace valgus {
namespace {

Sampler sampler(MagFilter mag, MinFilter min, TextureWrap s, TextureWrap t) { return {s, t, mag, min}; }

// A width x height RGBA image of random 8-bit codes, as make_texture builds it.
Texture random_texture(int width, int height, TextureEncoding encoding, const Sampler& s, std::mt19937& rng) {
  DecodedImage image;
  image.width = width, image.height = height, image.channels = 4;
  image.samples.resize(std::size_t(width) * height * 4);
  for (auto& c : image.samples) c = static_cast<std::uint8_t>(rng() & 0xff);
  return make_texture(image, encoding, s, "random");
}

// count points' channels of maps sampled in lanes.
struct Result {
  std::vector<float> channel[2][4];
};

Result run_lanes(const Texture* t[2], int maps, const TextureTransform& transform, const std::vector<float> (&in)[6],
                 int count) {
  Result r;
  LanesMap lanes[2];
  for (int m = 0; m < maps; ++m) {
    lanes[m].texture = t[m];
    lanes[m].channels = 0xf;
    for (int c = 0; c < 4; ++c) {
      r.channel[m][c].assign(round_up_lanes(std::size_t(count)), -1.0f);
      lanes[m].out[c] = r.channel[m][c].data();
    }
  }
  sample_lanes(lanes, maps, transform, {in[0].data(), in[1].data(), in[2].data(), in[3].data(), in[4].data(), in[5].data(), count});
  return r;
}

TEST(TextureSampleLanes, SameBitsAsTheScalarSampler) {
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<float> uv(-2.5f, 3.5f), unit(0.0f, 1.0f);
  const TextureWrap wraps[] = {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat};
  const MinFilter mins[] = {MinFilter::nearest, MinFilter::linear, MinFilter::nearest_mipmap_nearest,
                            MinFilter::linear_mipmap_nearest, MinFilter::nearest_mipmap_linear,
                            MinFilter::linear_mipmap_linear};
  const std::pair<int, int> sizes[] = {{1, 1}, {2, 8}, {16, 16}, {64, 4}, {128, 256}};
  const TextureTransform transforms[] = {{}, {{0.25f, -0.5f}, 0.7f, {1.5f, 0.75f}}, {{3.0f, 0.0f}, 0.0f, {-2.0f, 1.0f}}};
  int compared = 0;
  for (const auto [w, h] : sizes)
    for (const MagFilter mag : {MagFilter::nearest, MagFilter::linear})
      for (const MinFilter min : mins)
        for (const TextureWrap ws : wraps)
          for (const TextureWrap wt : wraps) {
            const Sampler s = sampler(mag, min, ws, wt);
            const Texture colour = random_texture(w, h, TextureEncoding::srgb, s, rng);
            const Texture data = random_texture(w, h, TextureEncoding::linear, s, rng);
            ASSERT_TRUE(lanes_readable(colour));
            const Texture* maps[2] = {&colour, &data};
            const int count = 37;  // not a whole number of vectors
            std::vector<float> in[6];
            for (int i = 0; i < count; ++i) {
              in[0].push_back(uv(rng)), in[1].push_back(uv(rng));
              // Derivatives spanning magnification to beyond the last level:
              // lambda from about -4 to 9 at level 0's size.
              const float scale = std::exp2(unit(rng) * 13 - 4) / float(std::max(w, h));
              const float a = unit(rng) * 6.2832f;
              in[2].push_back(scale * std::cos(a)), in[3].push_back(scale * std::sin(a));
              in[4].push_back(-scale * std::sin(a) * unit(rng)), in[5].push_back(scale * std::cos(a) * unit(rng));
            }
            for (auto& a : in) a.resize(round_up_lanes(count), 0.0f);
            for (const TextureTransform& transform : transforms) {
              const Result r = run_lanes(maps, 2, transform, in, count);
              for (int i = 0; i < count; ++i) {
                const TexelFootprint f = transformed_footprint(colour, transform, {in[0][i], in[1][i]},
                                                               {in[2][i], in[3][i]}, {in[4][i], in[5][i]});
                for (int m = 0; m < 2; ++m) {
                  const glm::vec4 want = sample_footprint(*maps[m], f);
                  for (int c = 0; c < 4; ++c) {
                    ASSERT_EQ(r.channel[m][c][i], want[c]) << w << "x" << h << " mag " << int(mag) << " min "
                                                          << int(min) << " wrap " << int(ws) << "/" << int(wt)
                                                          << " point " << i << " map " << m << " channel " << c << " rotation " << transform.rotation;
                    ++compared;
                  }
                }
              }
            }
          }
  EXPECT_EQ(compared, 5 * 2 * 6 * 9 * 3 * 37 * 8);
}

// Points far outside the texture (texel coordinates beyond 2^22) go by the
// scalar path and still agree; non-finite uv read texel coordinate 1/2.
TEST(TextureSampleLanes, FarAndNonFiniteCoordinates) {
  std::mt19937 rng(7);
  const Texture t = random_texture(32, 32, TextureEncoding::srgb, Sampler{}, rng);
  const Texture* maps[2] = {&t, &t};
  std::vector<float> in[6];
  const float u[] = {0.3f, 1.0e6f, -3.0e5f, NAN, INFINITY, 0.7f, -INFINITY, 0.1f, 0.2f};
  for (const float x : u) {
    in[0].push_back(x), in[1].push_back(0.4f);
    in[2].push_back(0.01f), in[3].push_back(0.0f), in[4].push_back(0.0f), in[5].push_back(0.01f);
  }
  const int count = static_cast<int>(in[0].size());
  for (auto& a : in) a.resize(round_up_lanes(count), 0.0f);
  const Result r = run_lanes(maps, 1, {}, in, count);
  for (int i = 0; i < count; ++i) {
    const float lambda = texture_lod(t, {in[2][i], in[3][i]}, {in[4][i], in[5][i]});
    const glm::vec4 want = sample_texture(t, {in[0][i], in[1][i]}, lambda);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(r.channel[0][c][i], want[c]) << i << " " << c;
  }
}

double srgb_decode(int code) {
  const double c = code / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// One channel, 2 x 2 texels, read at the texture's centre with linear
// magnification: the four texels' decoded values weighted 1/4 each (OpenGL
// 4.6 equation 8.9 with alpha = beta = 1/2); sRGB decoded before the mean.
// A texture black (codes 0, alpha random) on its left half, random on its
// right: vectors of points whose every tap reads code 0 in a channel (the
// lanes sampler skips decoding those) give that channel exactly 0, and every
// point the scalar sampler's bits, also vectors that mix black and not.
TEST(TextureSampleLanes, ChannelsOfCodeZeroFilterToZero) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> black_u(0.05f, 0.4f), any(0.0f, 1.0f);
  const Sampler s = sampler(MagFilter::linear, MinFilter::linear_mipmap_linear, TextureWrap::clamp_to_edge,
                            TextureWrap::repeat);
  constexpr int kSize = 64;
  Texture maps_[2];
  for (int m = 0; m < 2; ++m) {
    DecodedImage image;
    image.width = image.height = kSize, image.channels = 4;
    image.samples.resize(std::size_t(kSize) * kSize * 4);
    for (int j = 0; j < kSize; ++j)
      for (int i = 0; i < kSize; ++i)
        for (int c = 0; c < 4; ++c)
          image.samples[(std::size_t(j) * kSize + i) * 4 + c] =
              i < kSize / 2 && c < 3 ? 0 : static_cast<std::uint8_t>(rng() & 0xff);
    maps_[m] = make_texture(image, m == 0 ? TextureEncoding::srgb : TextureEncoding::linear, s, "half black");
  }
  const Texture* maps[2] = {&maps_[0], &maps_[1]};
  // 16 points in the black half (magnified and minified up to level 2, whose
  // taps stay inside it), then 21 anywhere.
  const int count = 37;
  std::vector<float> in[6];
  for (int i = 0; i < count; ++i) {
    const bool black = i < 16;
    in[0].push_back(black ? black_u(rng) : any(rng)), in[1].push_back(any(rng));
    const float d = (black ? std::exp2(any(rng) * 3 - 1) : std::exp2(any(rng) * 6 - 1)) / kSize;
    in[2].push_back(d), in[3].push_back(0), in[4].push_back(0), in[5].push_back(d);
  }
  for (auto& a : in) a.resize(round_up_lanes(count), 0.0f);
  const Result r = run_lanes(maps, 2, {}, in, count);
  for (int i = 0; i < count; ++i) {
    const TexelFootprint f =
        transformed_footprint(*maps[0], {}, {in[0][i], in[1][i]}, {in[2][i], in[3][i]}, {in[4][i], in[5][i]});
    for (int m = 0; m < 2; ++m) {
      const glm::vec4 want = sample_footprint(*maps[m], f);
      for (int c = 0; c < 4; ++c) {
        ASSERT_EQ(r.channel[m][c][i], want[c]) << "point " << i << " map " << m << " channel " << c;
        if (i < 16 && c < 3) EXPECT_EQ(std::bit_cast<std::uint32_t>(r.channel[m][c][i]), 0u) << "point " << i;
      }
    }
  }
}

TEST(TextureSampleLanes, BilinearMeanOfDecodedSrgbTexels) {
  Texture t;
  t.width = t.height = 2, t.channels = 4, t.encoding = TextureEncoding::srgb, t.storage = TexelStorage::rgba8;
  t.sampler = sampler(MagFilter::linear, MinFilter::linear, TextureWrap::clamp_to_edge, TextureWrap::clamp_to_edge);
  t.levels.push_back({2, 2, {}, {pack_rgba8(0, 10, 0, 0), pack_rgba8(255, 20, 0, 51), pack_rgba8(128, 200, 0, 102),
                                 pack_rgba8(64, 250, 0, 255)}});
  const Texture* maps[2] = {&t, &t};
  std::vector<float> in[6] = {{0.5f}, {0.5f}, {0.1f}, {0.0f}, {0.0f}, {0.1f}};  // lambda = log2(0.2) < 0
  for (auto& a : in) a.resize(round_up_lanes(1), 0.0f);
  const Result r = run_lanes(maps, 1, {}, in, 1);
  EXPECT_NEAR(r.channel[0][0][0], (srgb_decode(0) + srgb_decode(255) + srgb_decode(128) + srgb_decode(64)) / 4, 1e-6);
  EXPECT_NEAR(r.channel[0][1][0], (srgb_decode(10) + srgb_decode(20) + srgb_decode(200) + srgb_decode(250)) / 4, 1e-6);
  EXPECT_NEAR(r.channel[0][3][0], (0 + 51 + 102 + 255) / 255.0 / 4, 1e-6);  // alpha: linear
}

// A 64 x 64 texture whose level k holds the code 10 (k + 1) everywhere (a
// linear map): with du/dx = rho / 64, lambda = log2(rho), and the sampler's
// level choice (OpenGL 4.6 section 8.14.3) is read off the value.
TEST(TextureSampleLanes, LevelChosenForKnownMinification) {
  const auto texture = [](MinFilter min) {
    Texture t;
    t.width = t.height = 64, t.channels = 4, t.encoding = TextureEncoding::linear, t.storage = TexelStorage::rgba8;
    t.sampler = sampler(MagFilter::linear, min, TextureWrap::repeat, TextureWrap::repeat);
    for (int k = 0, size = 64; size >= 1; ++k, size /= 2) {
      const unsigned code = 10u * unsigned(k + 1);
      t.levels.push_back({size, size, {}, std::vector<std::uint32_t>(std::size_t(size) * size, pack_rgba8(code, 0, 0, 255))});
    }
    return t;
  };
  const auto value = [](const Texture& t, float rho) {
    const Texture* maps[2] = {&t, &t};
    std::vector<float> in[6] = {{0.3f}, {0.6f}, {rho / 64}, {0.0f}, {0.0f}, {rho / 128}};
    for (auto& a : in) a.resize(round_up_lanes(1), 0.0f);
    return double(run_lanes(maps, 1, {}, in, 1).channel[0][0][0]) * 255;  // back to code units
  };
  const Texture trilinear = texture(MinFilter::linear_mipmap_linear);
  EXPECT_NEAR(value(trilinear, 4), 30, 1e-4);     // lambda 2: level 2 alone
  EXPECT_NEAR(value(trilinear, 0.5f), 10, 1e-4);  // magnified: level 0
  // lambda = log2 6 = 2.585: levels 2 and 3, weight 0.585 on level 3.
  EXPECT_NEAR(value(trilinear, 6), 30 + 10 * (std::log2(6.0) - 2), 1e-4);
  EXPECT_NEAR(value(trilinear, 1000), 70, 1e-4);  // beyond the last level (6: 1 x 1)
  const Texture nearest_level = texture(MinFilter::linear_mipmap_nearest);
  // d = ceil(lambda + 1/2) - 1: lambda 2.4 -> level 2, 2.6 -> level 3.
  EXPECT_NEAR(value(nearest_level, std::exp2(2.4f)), 30, 1e-4);
  EXPECT_NEAR(value(nearest_level, std::exp2(2.6f)), 40, 1e-4);
  EXPECT_NEAR(value(nearest_level, std::exp2(0.4f)), 10, 1e-4);
}

// The lanes decode linear codes as float(code) / 255 in float, the table's
// float(code / 255.0) only if the two agree for every code.
TEST(TextureSampleLanes, LinearCodeOverTwoHundredFiftyFiveInFloatIsTheTable) {
  const TexelCodeTables& tables = texel_code_tables();
  for (int c = 0; c < 256; ++c) {
    EXPECT_EQ(float(c) / 255.0f, tables.linear[c]) << c;
    EXPECT_EQ(tables.linear[c], static_cast<float>(c / 255.0)) << c;
  }
}

TEST(TextureSampleLanes, ReadsOnlyPowerOfTwoEightBitTextures) {
  std::mt19937 rng(1);
  EXPECT_TRUE(lanes_readable(random_texture(64, 2, TextureEncoding::srgb, Sampler{}, rng)));
  EXPECT_FALSE(lanes_readable(random_texture(12, 16, TextureEncoding::srgb, Sampler{}, rng)));
  Texture floats;
  floats.width = floats.height = 4, floats.storage = TexelStorage::float32;
  EXPECT_FALSE(lanes_readable(floats));
}

}  // namespace
}  // namespace valgus
