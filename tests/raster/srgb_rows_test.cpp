// The SIMD sRGB encoder against the exact scalar table (itself checked
// against the standard's formula in tests/image/srgb_test.cpp), for every
// float in [0, 1] and the values around it.
#include "raster/srgb_rows.h"
#include "shading/simd_level.h"

#include <valgus/image.h>

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

namespace valgus::raster {

void encode_srgb_avx512(const float*, std::size_t, std::uint8_t*);
void encode_srgb_avx2(const float*, std::size_t, std::uint8_t*);
void encode_srgb_baseline(const float*, std::size_t, std::uint8_t*);

namespace {

using Encoder = void (*)(const float*, std::size_t, std::uint8_t*);

// Every `stride`-th float from 0 to 1, in blocks of an odd length so that
// each block ends in the kernels' scalar tail.
void expect_matches_table(Encoder encode, std::uint32_t stride) {
  constexpr std::size_t kBlock = 4099;
  std::vector<float> in(kBlock);
  std::vector<std::uint8_t> out(kBlock);
  std::uint32_t bits = 0;
  bool done = false;
  while (!done) {
    std::size_t n = 0;
    for (; n < kBlock && !done; ++n, bits += stride) {
      in[n] = std::bit_cast<float>(bits);
      done = bits > 0x3F800000u - stride;
    }
    encode(in.data(), n, out.data());
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], srgb_encode_8bit(in[i])) << in[i];
  }
}

TEST(RasterSrgbRows, EveryFloatInZeroOneMatchesTheTable) { expect_matches_table(encode_srgb, 1); }

TEST(RasterSrgbRows, EachInstructionSetCopyMatchesTheTable) {
  expect_matches_table(encode_srgb_baseline, 61);
  if (shading::simd_level() >= shading::SimdLevel::avx2) expect_matches_table(encode_srgb_avx2, 61);
  if (shading::simd_level() >= shading::SimdLevel::avx512) expect_matches_table(encode_srgb_avx512, 61);
}

TEST(RasterSrgbRows, OutOfRangeValuesClampAndNanIsBlack) {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> in = {-1.0f, -0.0f, 1.0f, 1.5f, inf, -inf, std::numeric_limits<float>::quiet_NaN(), 1e-30f};
  in.resize(37, 0.5f);  // longer than a vector, with a tail
  std::vector<std::uint8_t> out(in.size());
  encode_srgb(in.data(), in.size(), out.data());
  const std::vector<std::uint8_t> head = {0, 0, 255, 255, 255, 0, 0, 0};
  for (std::size_t i = 0; i < head.size(); ++i) EXPECT_EQ(out[i], head[i]) << i;
  for (std::size_t i = head.size(); i < in.size(); ++i) EXPECT_EQ(out[i], 188) << i;  // 0.5 -> 187.52
}

}  // namespace
}  // namespace valgus::raster
