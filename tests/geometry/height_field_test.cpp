#include "geometry/height_field.h"
#include "image/height_png.h"

#include <valgus/error.h>

#include <gtest/gtest.h>

namespace valgus {
namespace {

const std::string kData = std::string(VALGUS_SOURCE_DIR) + "/tests/data/";

TEST(GeometryHeightField, SixteenBitPngCodesOver65535) {
  const HeightMap map = read_height_png(kData + "height16.png", 1u << 20);
  ASSERT_EQ(map.width, 3);
  ASSERT_EQ(map.height, 2);
  const float codes[] = {0, 1, 65535, 32768, 1000, 2};
  for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(map.samples[i], codes[i] / 65535.0f) << i;
}

TEST(GeometryHeightField, ColourPngIsRefused) {
  try {
    read_height_png(kData + "not_gray.png", 1u << 20);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), kData + "not_gray.png: a height map must be a grayscale PNG");
  }
}

TEST(GeometryHeightField, GridSpansOneAlongTheLongerSideAndFacesUp) {
  // 3 x 2 samples: x from -0.5 to 0.5 (2 cells = 1), z from -0.25 to 0.25.
  const Mesh m = height_field_mesh(3, 2, {0, 0.5f, 1, 0, 0, 0});
  ASSERT_EQ(m.positions.size(), 6u);
  EXPECT_EQ(m.positions[0], glm::vec3(-0.5f, 0, -0.25f));
  EXPECT_EQ(m.positions[2], glm::vec3(0.5f, 1, -0.25f));
  EXPECT_EQ(m.positions[4], glm::vec3(0, 0, 0.25f));
  ASSERT_EQ(m.triangles.size(), 4u);
  // Every face's normal has +y (counter-clockwise seen from above).
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 n = glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
    EXPECT_GT(n.y, 0);
  }
}

}  // namespace
}  // namespace valgus
