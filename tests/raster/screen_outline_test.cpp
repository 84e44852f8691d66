// Screen-space outlines (method "screen") on scenes whose z = 0 plane maps
// onto pixels by a known affine map (pixel_scene.h: X = (x + 1) W / 2,
// Y = (1 - y) W / 2; a point at depth z projects as x / (1 - z)).
#include "raster/pixel_scene.h"

#include <valgus/render.h>

#include <gtest/gtest.h>

#include <cmath>

namespace valgus {
namespace {

constexpr int kSize = 64;

OutlineStyle screen_outline() {
  OutlineStyle o;
  o.enabled = true;
  o.method = OutlineMethod::screen;
  o.width_px = 2;
  return o;
}

// A quad [x0, x1] x [y0, y1] at depth z as two triangles (its diagonal is
// no edge: both halves share the plane and the normal).
void add_quad(std::vector<glm::vec3>& p, std::vector<glm::uvec3>& t, float x0, float x1, float y0, float y1, float z) {
  const auto b = static_cast<std::uint32_t>(p.size());
  p.insert(p.end(), {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}});
  t.push_back({b, b + 1, b + 2});
  t.push_back({b, b + 2, b + 3});
}

TEST(RasterScreenOutline, EdgeBetweenTwoObjectsAtTheComputedColumns) {
  Scene s = testing::pixel_scene(kSize);
  s.materials.push_back(testing::emissive(glm::vec3(1)));
  // Two objects side by side filling the view, meeting at x = 0: window X =
  // 32, between columns 31 and 32. A 2-pixel line centred there covers both
  // fully (the centres are 0.5 from it) and nothing else.
  for (const auto [x0, x1] : {std::pair{-2.0f, 0.0f}, {0.0f, 2.0f}}) {
    std::vector<glm::vec3> p;
    std::vector<glm::uvec3> t;
    add_quad(p, t, x0, x1, -2, 2, 0);
    testing::add_triangles(s, p, t, 0);
    s.objects.back().outline = screen_outline();
  }
  const Image image = render(s);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float expected = x == 31 || x == 32 ? 0.0f : 1.0f;  // flat faces elsewhere: no line
      ASSERT_FLOAT_EQ(image.at(x, y).x, expected) << x << "," << y;
    }
}

TEST(RasterScreenOutline, DepthStepWithinOneObjectOutlinedFlatFacesNot) {
  Scene s = testing::pixel_scene(kSize);
  s.materials.push_back(testing::emissive(glm::vec3(1)));
  // One object: a wall at z = 0 filling the view and a square at z = 0.5,
  // |x|, |y| <= 0.25, which projects to |x / (1 - 0.5)| <= 0.5: window
  // X, Y from 16 to 48. Its border is a depth step: columns (rows) 15, 16
  // and 47, 48 inked along it.
  std::vector<glm::vec3> p;
  std::vector<glm::uvec3> t;
  add_quad(p, t, -2, 2, -2, 2, 0);
  add_quad(p, t, -0.25f, 0.25f, -0.25f, 0.25f, 0.5f);
  testing::add_triangles(s, p, t, 0);
  s.objects.back().outline = screen_outline();
  const Image image = render(s);
  auto line = [](int v) { return v == 15 || v == 16 || v == 47 || v == 48; };
  auto inside = [](int v) { return v >= 15 && v <= 48; };
  auto outer = [](int v) { return v == 15 || v == 48; };
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      // The four outer corner pixels are partly covered: their nearest
      // crossing is (16, 16.5) from (15.5, 15.5), 1.118 away (coverage 0.38).
      if (outer(x) && outer(y)) {
        ASSERT_NEAR(image.at(x, y).x, 1 - (1.5 - std::hypot(0.5, 1.0)), 1e-5) << x << "," << y;
        continue;
      }
      const bool inked = (line(x) && inside(y)) || (line(y) && inside(x));
      ASSERT_FLOAT_EQ(image.at(x, y).x, inked ? 0.0f : 1.0f) << x << "," << y;
    }
}

}  // namespace
}  // namespace valgus
