// The frame's vertex arrays grouped by shading mode (raster/frame.h): Phong
// objects' vertices first, then flat, then Gouraud, each array only as long
// as the groups that read it. The layout is worked out by hand from the
// objects' vertex counts; the images check that every mode still reads its
// own vertices' attributes when the modes are mixed out of group order.
#include "raster/pipeline.h"
#include "raster/vertex_stage.h"

#include "pixel_scene.h"

#include <valgus/render.h>

#include <gtest/gtest.h>

namespace valgus::raster {
namespace {

using testing::add_triangles;
using testing::at_pixel;
using testing::emissive;
using testing::pixel_scene;

// An object of `n` vertices (a fan of n - 2 triangles) in mode `mode`.
void add_fan(Scene& s, int n, ShadingMode mode) {
  std::vector<glm::vec3> p;
  std::vector<glm::uvec3> t;
  for (int i = 0; i < n; ++i) p.push_back({0.01f * float(i), 0.02f * float(i * i % 7), 0});
  for (int i = 1; i + 1 < n; ++i) t.push_back({0u, std::uint32_t(i), std::uint32_t(i + 1)});
  add_triangles(s, p, t, 0, mode);
}

TEST(RasterVertexGroups, VertexBasesAndArrayLengthsFollowTheGroups) {
  Scene s = pixel_scene(8);
  s.materials.push_back(emissive(glm::vec3(1)));
  add_fan(s, 3, ShadingMode::gouraud);  // object 0
  add_fan(s, 4, ShadingMode::phong);    // object 1
  add_fan(s, 5, ShadingMode::flat);     // object 2
  add_fan(s, 6, ShadingMode::phong);    // object 3
  Frame f;
  prepare_frame(s, camera_view(s, nullptr), f);
  // Phong: object 1 at 0 (4 vertices), object 3 at 4 (6); flat: object 2 at
  // 10 (5); Gouraud: object 0 at 15 (3); 18 vertices in all.
  ASSERT_EQ(f.objects.size(), 4u);
  EXPECT_EQ(f.objects[1].vertex_base, 0u);
  EXPECT_EQ(f.objects[3].vertex_base, 4u);
  EXPECT_EQ(f.objects[2].vertex_base, 10u);
  EXPECT_EQ(f.objects[0].vertex_base, 15u);
  EXPECT_EQ(f.objects_by_vertex, (std::vector<std::uint32_t>{1, 3, 2, 0}));
  // Triangles keep the objects' order: 1, 2, 3 and 4 triangles.
  EXPECT_EQ(f.objects[0].triangle_base, 0u);
  EXPECT_EQ(f.objects[1].triangle_base, 1u);
  EXPECT_EQ(f.objects[2].triangle_base, 3u);
  EXPECT_EQ(f.objects[3].triangle_base, 6u);
  EXPECT_EQ(f.screen.size(), 18u);
  EXPECT_EQ(f.world_normal.size(), 10u);    // the Phong group
  EXPECT_EQ(f.world_position.size(), 15u);  // Phong and flat
  EXPECT_EQ(f.color_front.first, 15u);
  EXPECT_EQ(f.color_front.values.size(), 3u + VertexColors::kSpare);  // the Gouraud group, and the spare
  EXPECT_TRUE(f.color_back.empty());  // no double-sided material
}

TEST(RasterVertexGroups, DoubleSidedGouraudHasBackColoursForItsGroupOnly) {
  Scene s = pixel_scene(8);
  Material m = emissive(glm::vec3(1));
  m.double_sided = true;
  s.materials.push_back(m);
  add_fan(s, 4, ShadingMode::gouraud);
  add_fan(s, 7, ShadingMode::flat);
  Frame f;
  prepare_frame(s, camera_view(s, nullptr), f);
  EXPECT_EQ(f.objects[1].vertex_base, 0u);
  EXPECT_EQ(f.objects[0].vertex_base, 7u);
  EXPECT_TRUE(f.world_normal.empty());
  EXPECT_EQ(f.world_position.size(), 7u);
  EXPECT_EQ(f.color_back.first, 7u);
  EXPECT_EQ(f.color_back.values.size(), 4u + VertexColors::kSpare);
  EXPECT_EQ(f.color_front.values.size(), 4u + VertexColors::kSpare);
}

// Four quads side by side, submitted Gouraud (front), flat, Gouraud (back
// face, double-sided), Phong: every pixel shows its quad's emission
// exactly, the back face too (both sides of an emissive material emit E).
TEST(RasterVertexGroups, MixedModesOutOfGroupOrderShowTheirOwnColours) {
  Scene s = pixel_scene(16);
  const glm::vec3 e[4] = {{0.25f, 0.5f, 0.75f}, {0.5f, 0.125f, 0.25f}, {0.75f, 0.25f, 0.5f}, {0.125f, 0.75f, 0.375f}};
  const ShadingMode modes[4] = {ShadingMode::gouraud, ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong};
  for (int q = 0; q < 4; ++q) {
    Material m = emissive(e[q]);
    m.double_sided = true;
    s.materials.push_back(m);
    const glm::vec3 a = at_pixel(s, 4 * q, 0), b = at_pixel(s, 4 * q + 4, 0);
    const glm::vec3 c = at_pixel(s, 4 * q + 4, 16), d = at_pixel(s, 4 * q, 16);
    // Counter-clockwise seen from +z (window y down: a, d, c, b); quad 2 clockwise.
    if (q == 2)
      add_triangles(s, {a, b, c, d}, {{0, 1, 2}, {0, 2, 3}}, std::uint32_t(q), modes[q]);
    else
      add_triangles(s, {a, d, c, b}, {{0, 1, 2}, {0, 2, 3}}, std::uint32_t(q), modes[q]);
  }
  RenderOptions options;
  options.threads = 1;
  const Image image = render(s, options);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const glm::vec3 want = e[x / 4];
      const glm::vec3 got = image.at(x, y);
      ASSERT_NEAR(got.x, want.x, 1e-6f) << x << "," << y;
      ASSERT_NEAR(got.y, want.y, 1e-6f) << x << "," << y;
      ASSERT_NEAR(got.z, want.z, 1e-6f) << x << "," << y;
    }
}

}  // namespace
}  // namespace valgus::raster
