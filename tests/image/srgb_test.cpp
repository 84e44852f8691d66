// The sRGB curve against values computed by hand from IEC 61966-2-1.
#include "image/srgb_code.h"

#include <valgus/error.h>
#include <valgus/image.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

namespace valgus {

TEST(ImageSrgb, LinearSegmentAndPowerSegment) {
  EXPECT_FLOAT_EQ(srgb_encode(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgb_encode(0.002f), 0.02584f);  // 12.92 * 0.002
  // 1.055 * 0.5^(1/2.4) - 0.055 = 0.735356...
  EXPECT_NEAR(srgb_encode(0.5f), 0.7353569f, 1e-6f);
  EXPECT_FLOAT_EQ(srgb_encode(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(srgb_encode(2.0f), 1.0f);
  EXPECT_FLOAT_EQ(srgb_encode(-1.0f), 0.0f);
}

TEST(ImageSrgb, EightBitRoundsToNearest) {
  EXPECT_EQ(srgb_encode_8bit(0.5f), 188);   // 0.735357 * 255 = 187.52
  EXPECT_EQ(srgb_encode_8bit(0.18f), 118);  // 0.461356 * 255 = 117.65
  EXPECT_EQ(srgb_encode_8bit(1.5f), 255);
  EXPECT_EQ(srgb_encode_8bit(-0.1f), 0);
}

TEST(ImageSrgb, DecodeInvertsEncode) {
  for (int i = 0; i <= 255; ++i) {
    const float e = i / 255.0f;
    EXPECT_NEAR(srgb_encode(srgb_decode(e)), e, 2e-6f) << i;
  }
}

}  // namespace valgus

namespace valgus {
namespace {

// The 8-bit code from IEC 61966-2-1's formula in long double, for checking
// the float tables at their steps.
int reference_code(float linear) {
  const long double v = std::clamp<long double>(linear, 0, 1);
  const long double e = v <= 0.0031308L ? 12.92L * v : 1.055L * std::pow(v, 1 / 2.4L) - 0.055L;
  return static_cast<int>(std::floor(255 * e + 0.5L));
}

TEST(ImageSrgb, EightBitStepsSitExactlyWhereTheCurveCrossesHalfCodes) {
  const SrgbCodeTable& table = srgb_code_table();
  for (int k = 1; k <= 255; ++k) {
    const float t = table.threshold(k);
    const float below = std::nextafter(t, 0.0f);
    EXPECT_EQ(reference_code(t), k) << k;
    EXPECT_EQ(reference_code(below), k - 1) << k;
    EXPECT_EQ(srgb_encode_8bit(t), k) << k;
    EXPECT_EQ(srgb_encode_8bit(below), k - 1) << k;
  }
  // Code 188 starts at decode(187.5 / 255) = ((0.7352941 + 0.055) / 1.055)^2.4
  // = 0.7490940^2.4 = 0.4999046.
  EXPECT_NEAR(table.threshold(188), 0.4999046, 1e-7);
}

TEST(ImageSrgb, EightBitTableHasAtMostOneStepPerRange) {
  // The lookup adds at most one to a range's starting code, so the last
  // float of every range may be at most one code above the first.
  const SrgbCodeTable& table = srgb_code_table();
  for (std::uint32_t r = 0; r < (0x3F800000u >> SrgbCodeTable::kShift); ++r) {
    const float first = std::bit_cast<float>(r << SrgbCodeTable::kShift);
    const float last = std::bit_cast<float>(((r + 1) << SrgbCodeTable::kShift) - 1);
    ASSERT_LE(reference_code(last) - reference_code(first), 1) << first;
    ASSERT_EQ(static_cast<int>(table.ranges()[r] >> SrgbCodeTable::kCodeShift), reference_code(first)) << first;
  }
}

TEST(ImageSrgb, EightBitMatchesTheFormulaAcrossTheRange) {
  int checked = 0;
  for (std::uint32_t bits = 0; bits <= 0x3F800000u; bits += 4099) {
    const float v = std::bit_cast<float>(bits);
    ASSERT_EQ(srgb_encode_8bit(v), reference_code(v)) << v;
    ++checked;
  }
  EXPECT_GT(checked, 250000);
  EXPECT_EQ(srgb_encode_8bit(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(srgb_encode_8bit(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(srgb_encode_8bit(-std::numeric_limits<float>::infinity()), 0);
}

}  // namespace
}  // namespace valgus

namespace valgus {
namespace {

TEST(ImageSrgb, EightBitImagesAreNotWrittenAsExr) {
  const std::string path = ::testing::TempDir() + "valgus-srgb-image.exr";
  std::remove(path.c_str());
  try {
    write_image(path, SrgbImage(4, 4));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("EXR holds linear light"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::ifstream(path).good());
}

}  // namespace
}  // namespace valgus
