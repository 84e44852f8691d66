// Colour text: hex codes, CSS names and rgb() against CSS Color 4's own
// definitions (a hex digit pair is the 8-bit code; #rgb doubles each digit).
#include <valgus/color/color_text.h>
#include <valgus/color/css_colors.h>
#include <valgus/error.h>

#include <gtest/gtest.h>

namespace valgus {
namespace {

glm::dvec3 codes(int r, int g, int b) { return glm::dvec3(r, g, b) / 255.0; }

TEST(ColorText, HexCodes) {
  EXPECT_EQ(parse_srgb_text("#ff8040"), codes(255, 128, 64));
  EXPECT_EQ(parse_srgb_text("#FF8040"), codes(255, 128, 64));
  EXPECT_EQ(parse_srgb_text("#f84"), codes(0xff, 0x88, 0x44));
  for (const char* bad : {"#", "#12345", "#1234567", "#ggg", "#12 456"}) EXPECT_THROW(parse_srgb_text(bad), Error) << bad;
}

TEST(ColorText, CssNames) {
  EXPECT_EQ(parse_srgb_text("rebeccapurple"), codes(0x66, 0x33, 0x99));
  EXPECT_EQ(parse_srgb_text("CornflowerBlue"), codes(0x64, 0x95, 0xed));
  EXPECT_EQ(css_named_color("grey"), css_named_color("gray"));
  EXPECT_EQ(css_named_color("lightgoldenrodyellow"), glm::ivec3(0xfa, 0xfa, 0xd2));
  EXPECT_FALSE(css_named_color("notacolour"));
  EXPECT_FALSE(parse_srgb_text("0.5"));  // a number is not colour text
}

TEST(ColorText, RgbFunction) {
  EXPECT_EQ(parse_srgb_text("rgb(255, 128, 64)"), codes(255, 128, 64));
  EXPECT_EQ(parse_srgb_text("RGB(255 128 64)"), codes(255, 128, 64));
  const auto percent = parse_srgb_text("rgb(100% 50% 25%)");
  ASSERT_TRUE(percent);
  EXPECT_DOUBLE_EQ(percent->y, 0.5);
  for (const char* bad : {"rgb(1, 2)", "rgb(300, 0, 0)", "rgb(1, 2, 3", "rgb(a, b, c)", "rgb(-1, 0, 0)", "rgb(101%, 0, 0)"})
    EXPECT_THROW(parse_srgb_text(bad), Error) << bad;
}

TEST(ColorText, HexOutputRoundsAndClamps) {
  EXPECT_EQ(srgb_hex(codes(255, 128, 64)), "#ff8040");
  EXPECT_EQ(srgb_hex({1.2, -0.1, 0.5}), "#ff0080");  // 127.5 rounds up
}

}  // namespace
}  // namespace valgus
