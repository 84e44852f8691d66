// ScreenVertex in 16 bytes: an inside vertex keeps its snapped window
// position, an outside one is marked by x == kOutsideX and carries its
// outcode in y. Expected values by hand from the pixel scene's affine map
// (window X = (x + 1) W / 2, Y = (1 - y) W / 2) and clip.h's outcode bits.
#include "raster/clip.h"
#include "raster/pipeline.h"
#include "raster/vertex_stage.h"

#include "pixel_scene.h"

#include <gtest/gtest.h>

namespace valgus::raster {
namespace {

TEST(RasterScreenVertex, OutsideVerticesCarryTheirOutcodeInY) {
  Scene s = testing::pixel_scene(8);
  s.materials.push_back(testing::emissive(glm::vec3(1)));
  // Inside at the image centre and at window (2, 6); far beyond +x and -y of
  // the guard band (clip x = 1e6 w, clip y = -1e6 w).
  testing::add_triangles(s, {{0, 0, 0}, {-0.5f, -0.5f, 0}, {1e6f, 0, 0}, {0, -1e6f, 0}}, {{0, 1, 2}, {0, 1, 3}}, 0,
                         ShadingMode::gouraud);
  Frame f;
  prepare_frame(s, camera_view(s, nullptr), f);
  process_vertices(f, f.objects[0], 0, 4, {});
  static_assert(sizeof(ScreenVertex) == 16);
  EXPECT_EQ(f.screen[0].x, 4 * kSubpixel);
  EXPECT_EQ(f.screen[0].y, 4 * kSubpixel);
  EXPECT_EQ(f.screen[0].outcode(), 0u);
  EXPECT_EQ(f.screen[1].x, 2 * kSubpixel);
  EXPECT_EQ(f.screen[1].y, 6 * kSubpixel);
  EXPECT_EQ(f.screen[1].outcode(), 0u);
  EXPECT_EQ(f.screen[2].x, kOutsideX);
  EXPECT_EQ(f.screen[2].outcode(), 8u);  // beyond +x
  EXPECT_EQ(f.screen[2].z, 0.0f);
  EXPECT_EQ(f.screen[3].x, kOutsideX);
  EXPECT_EQ(f.screen[3].outcode(), 16u);  // beyond -y
  EXPECT_EQ(f.screen[3].inv_w, 0.0f);
}

}  // namespace
}  // namespace valgus::raster
