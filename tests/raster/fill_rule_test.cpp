// Coverage: the top-left rule with pixel centres at (i + 1/2, j + 1/2), and
// watertightness — every pixel centre inside a union of triangles that share
// edges is drawn by exactly one of them.
#include "pixel_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace valgus {
namespace {

using testing::add_triangles;
using testing::at_pixel;
using testing::emissive;
using testing::pixel_scene;

// Renders each triangle alone and counts, per pixel, how many drew it.
std::vector<int> coverage_counts(int size, const std::vector<glm::vec3>& positions,
                                 const std::vector<glm::uvec3>& tris) {
  std::vector<int> count(size * size, 0);
  Renderer renderer;
  Image image;
  for (const glm::uvec3& t : tris) {
    Scene s = pixel_scene(size);
    s.materials = {emissive({1, 1, 1})};
    s.materials[0].double_sided = true;
    add_triangles(s, positions, {t}, 0);
    renderer.render(s, image);
    for (int i = 0; i < size * size; ++i) count[i] += image.pixels[i].x > 0.5f;
  }
  return count;
}

TEST(RasterFillRule, SquareWithCornersOnPixelCentresTakesTopAndLeftEdges) {
  // Square from centre (2.5, 2.5) to centre (6.5, 6.5), as two triangles:
  // pixel centres on its top and left edges belong to it, those on the right
  // and bottom edges do not, so exactly columns 2..5 and rows 2..5 are drawn.
  const int size = 10;
  Scene s = pixel_scene(size);
  s.materials = {emissive({1, 1, 1})};
  const std::vector<glm::vec3> p = {at_pixel(s, 2.5, 2.5), at_pixel(s, 6.5, 2.5), at_pixel(s, 6.5, 6.5),
                                    at_pixel(s, 2.5, 6.5)};
  // Counter-clockwise as seen from the camera (y up in world): 3, 2, 1 / 3, 1, 0.
  add_triangles(s, p, {{3, 2, 1}, {3, 1, 0}}, 0);
  const Image image = render(s);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool inside = x >= 2 && x <= 5 && y >= 2 && y <= 5;
      EXPECT_EQ(image.at(x, y).x > 0.5f, inside) << x << "," << y;
    }
}

TEST(RasterFillRule, HorizontalTopEdgeIncludedBottomExcluded) {
  // A triangle with a horizontal top edge on row 1's centres and apex on row
  // 5's centre line: row 1 is drawn (top edge), the apex pixel is not (its
  // centre lies on two non-top-left edges meeting below). Vertex order 0, 1, 2
  // is counter-clockwise as seen from the camera.
  const int size = 8;
  Scene s = pixel_scene(size);
  s.materials = {emissive({1, 1, 1})};
  add_triangles(s, {at_pixel(s, 0.5, 1.5), at_pixel(s, 4.5, 5.5), at_pixel(s, 8.5, 1.5)}, {{0, 1, 2}}, 0);
  const Image image = render(s);
  for (int x = 0; x < size; ++x) EXPECT_GT(image.at(x, 1).x, 0.5f) << x;  // top edge row
  EXPECT_LT(image.at(4, 5).x, 0.5f);  // apex on the bottom vertex
  EXPECT_GT(image.at(4, 4).x, 0.5f);
  // Row 4: centres at distance 1 from the apex, |x - 4.5| <= 1 -> x in 3.5..5.5;
  // 3.5 is on the left edge (included), 5.5 on the right edge (excluded).
  EXPECT_GT(image.at(3, 4).x, 0.5f);
  EXPECT_LT(image.at(5, 4).x, 0.5f);
}

// Independent inside test in double precision: strictly inside, strictly
// outside, or on the boundary.
int classify(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
  int sign = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double e = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    if (e == 0) return 0;
    const int s = e > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    if (s != sign) return -1;
  }
  return 1;
}

TEST(RasterFillRule, FanIsWatertight) {
  // 24 triangles fanning around a centre that sits exactly on a pixel centre,
  // with rim vertices at awkward sub-pixel positions.
  const int size = 48;
  Scene s = pixel_scene(size);
  std::vector<glm::vec3> p = {at_pixel(s, 24.5, 24.5)};
  std::vector<glm::dvec2> rim;
  const int n = 24;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    // Snap to the rasterizer's 1/256 grid so that the reference test below
    // sees exactly the geometry the rasterizer sees.
    const double X = std::round((24.5 + 20 * std::cos(a)) * 256) / 256;
    const double Y = std::round((24.5 - 20 * std::sin(a)) * 256) / 256;
    p.push_back(at_pixel(s, X, Y));
    rim.push_back({X, Y});
  }
  std::vector<glm::uvec3> tris;
  for (int i = 0; i < n; ++i) tris.push_back({0u, 1u + i, 1u + (i + 1) % n});
  const std::vector<int> count = coverage_counts(size, p, tris);
  int inside = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const int c = count[y * size + x];
      EXPECT_LE(c, 1) << x << "," << y;
      // Rim polygon is clockwise in window coordinates (y down); classify
      // wants consistent sign only.
      const int where = classify(rim, {x + 0.5, y + 0.5});
      if (where == 1) {
        EXPECT_EQ(c, 1) << x << "," << y;
        ++inside;
      }
      if (where == -1) EXPECT_EQ(c, 0) << x << "," << y;
    }
  EXPECT_GT(inside, 1000);  // pi * 20^2 ~ 1250 pixels
}

// A grid of cells x cells quads of side `pitch` pixels from (origin,
// origin), each split into two triangles, inner vertices jittered by up to
// `jitter` / 256 pixel except every third one, which stays on the grid, so
// that some edges run exactly through pixel centres when the grid lines do.
// Every pixel centre strictly inside the grid must be drawn exactly once,
// every one outside never.
struct Grid {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
};
Grid jittered_grid(const Scene& s, int cells, double origin, double pitch, int jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> offset(-jitter, jitter);
  Grid g;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      const bool border = i == 0 || j == 0 || i == cells || j == cells;
      const bool on_grid = (i + j) % 3 == 0;
      const double X = origin + pitch * i + (border || on_grid ? 0 : offset(rng) / 256.0);
      const double Y = origin + pitch * j + (border || on_grid ? 0 : offset(rng) / 256.0);
      g.positions.push_back(at_pixel(s, X, Y));
    }
  auto idx = [&](int i, int j) { return static_cast<unsigned>(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      g.triangles.push_back({idx(i, j + 1), idx(i + 1, j + 1), idx(i + 1, j)});
      g.triangles.push_back({idx(i, j + 1), idx(i + 1, j), idx(i, j)});
    }
  return g;
}

void expect_grid_watertight(int size, int cells, double origin, double pitch, int jitter, unsigned seed) {
  const Scene s = pixel_scene(size);
  const Grid g = jittered_grid(s, cells, origin, pitch, jitter, seed);
  const std::vector<glm::vec3>& p = g.positions;
  const std::vector<glm::uvec3>& tris = g.triangles;
  const std::vector<int> count = coverage_counts(size, p, tris);
  const double lo = origin, hi = origin + pitch * cells;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const int c = count[y * size + x];
      const double cx = x + 0.5, cy = y + 0.5;
      EXPECT_LE(c, 1) << x << "," << y;
      if (cx > lo && cx < hi && cy > lo && cy < hi) EXPECT_EQ(c, 1) << x << "," << y;
      if (cx < lo || cx > hi || cy < lo || cy > hi) EXPECT_EQ(c, 0) << x << "," << y;
    }
}

TEST(RasterFillRule, GridIsWatertight) {
  // 5-pixel cells on pixel centres, vertices jittered by up to 1.2 pixels.
  expect_grid_watertight(40, 6, 4.5, 5, 300, 7);
}

TEST(RasterFillRule, SubPixelGridIsWatertight) {
  // Cells of 0.75 pixel, vertices jittered by up to 0.3 pixel: triangles
  // smaller than a pixel, most covering one pixel centre or none (setup
  // tests those against their few centres before binning). The grid starts
  // on a pixel centre and every fourth line runs through centres again.
  expect_grid_watertight(32, 32, 3.5, 0.75, 77, 11);
}

// Many small triangles in one draw reach the rasterizer a vector of bin
// entries at a time: each must still cover exactly its pixel centres and
// be depth-tested after the ones before it. Two coincident jittered grids
// of `pitch`-pixel cells over two tiles (red drawn first, green second:
// equal depths keep the first, LESS) and, nearer the camera, a blue
// rectangle of the same cells over part of them (wins where it covers).
// Pixels within a pixel of a rectangle's border are not judged.
void expect_small_triangles_keep_depth_order(double pitch) {
  const int size = 80;
  Scene s = pixel_scene(size);
  s.materials = {emissive({1, 0, 0}), emissive({0, 1, 0}), emissive({0, 0, 1})};
  const Grid g = jittered_grid(s, int(70 / pitch), 4.5, pitch, 150, 5);  // window 4.5 .. 74.5
  add_triangles(s, g.positions, g.triangles, 0);
  add_triangles(s, g.positions, g.triangles, 1);
  // The blue grid at z = 0.2, whose window positions scale by 1 / (1 - z)
  // about the image centre: its world x = (2X / W - 1)(1 - z) lands on X.
  const float z = 0.2f;
  Grid near = jittered_grid(s, int(30 / pitch), 20.25, pitch, 150, 9);  // window 20.25 .. 50.25
  for (glm::vec3& v : near.positions) v = {v.x * (1 - z), v.y * (1 - z), z};
  add_triangles(s, near.positions, near.triangles, 2);
  const Image image = render(s);
  const auto within = [](double c, double lo, double hi, double margin) { return c > lo + margin && c < hi - margin; };
  int red = 0, blue = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      const glm::vec3 c = image.at(x, y);
      if (within(cx, 20.25, 50.25, 1) && within(cy, 20.25, 50.25, 1)) {
        EXPECT_EQ(c, glm::vec3(0, 0, 1)) << x << "," << y;
        ++blue;
      } else if (within(cx, 4.5, 74.5, 0) && within(cy, 4.5, 74.5, 0) &&
                 !(within(cx, 20.25, 50.25, -1) && within(cy, 20.25, 50.25, -1))) {
        EXPECT_EQ(c, glm::vec3(1, 0, 0)) << x << "," << y;
        ++red;
      } else if (!within(cx, 4.5, 74.5, -1) || !within(cy, 4.5, 74.5, -1)) {
        EXPECT_EQ(c, glm::vec3(0)) << x << "," << y;
      }
    }
  EXPECT_EQ(blue, 28 * 28);  // centres 21.5 .. 48.5
  EXPECT_GT(red, 3000);      // 70^2 minus the blue square with its border
}

TEST(RasterFillRule, SmallTrianglesOfOneDrawKeepDepthOrderAndCoverage) {
  // 2.5-pixel cells: triangles of a few centres, depth-tested one by one.
  expect_small_triangles_keep_depth_order(2.5);
}

TEST(RasterFillRule, SmallTrianglesWithManyCentresKeepDepthOrderAndCoverage) {
  // 5-pixel cells: triangles of about 12 centres in boxes up to 6 x 6, whose
  // rows the AVX2 and AVX-512 batch depth-tests a vector at a time.
  expect_small_triangles_keep_depth_order(5);
}

TEST(RasterFillRule, SmallTrianglesInBoxesOver8KeepDepthOrderAndCoverage) {
  // 10-pixel cells: triangles whose boxes within a tile are 9 to 12 pixels
  // across, which one-sample frames batch in 16 x 16 boxes.
  expect_small_triangles_keep_depth_order(10);
}

TEST(RasterFillRule, GridOfBoxesOver8IsWatertight) {
  // 10-pixel cells jittered by up to 1.2 pixels over four tiles.
  expect_grid_watertight(80, 7, 4.5, 10, 300, 13);
}

TEST(RasterFillRule, SmallTrianglesOfOneDrawCoverEachSampleOnce) {
  // The same with 4x multisampling (standard positions, 1/16 pixel from the
  // centre, window y down: (-2, 6), (6, 2), (-6, -2), (2, -6)): a red grid
  // and a coincident green one drawn after it over x, y in 4.5 .. 74.5.
  // Every sample inside is red (covered, ties keep the first); the pixels
  // of column 4, whose centre lies on the left border, have the two samples
  // right of it inside (x offsets 6/16 and 2/16), so resolve to red 0.5,
  // and so do those of column 74 (offsets -2/16 and -6/16 left of it).
  const int size = 80;
  Scene s = pixel_scene(size);
  s.msaa = 4;
  s.materials = {emissive({1, 0, 0}), emissive({0, 1, 0})};
  const Grid g = jittered_grid(s, 28, 4.5, 2.5, 150, 3);
  add_triangles(s, g.positions, g.triangles, 0);
  add_triangles(s, g.positions, g.triangles, 1);
  const Image image = render(s);
  for (int y = 5; y < 74; ++y) {
    for (int x = 5; x < 74; ++x) EXPECT_EQ(image.at(x, y), glm::vec3(1, 0, 0)) << x << "," << y;
    EXPECT_EQ(image.at(4, y), glm::vec3(0.5f, 0, 0)) << y;
    EXPECT_EQ(image.at(74, y), glm::vec3(0.5f, 0, 0)) << y;
    EXPECT_EQ(image.at(3, y), glm::vec3(0)) << y;
    EXPECT_EQ(image.at(75, y), glm::vec3(0)) << y;
  }
}

}  // namespace
}  // namespace valgus

namespace valgus {
namespace {

TEST(RasterFillRule, GridCrossingTheNearPlaneIsWatertight) {
  // A floor grid running from behind the eye to far in front: the triangles
  // near the camera are cut by the near plane, their neighbours are not, and
  // the edges between them must still be drawn exactly once.
  const int cells = 8;
  Scene base = testing::pixel_scene(48);
  base.camera.eye = {0, 0.5f, 0};
  base.camera.target = {0, 0.5f, -1};
  base.camera.fov_y_deg = 60;
  base.camera.near = 0.3f;
  std::vector<glm::vec3> p;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) p.push_back({-4.0f + i, 0.0f, 2.0f - j});
  std::vector<glm::uvec3> tris;
  auto idx = [&](int i, int j) { return static_cast<unsigned>(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      tris.push_back({idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)});
      tris.push_back({idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)});
    }
  std::vector<int> count(48 * 48, 0);
  Renderer renderer;
  Image image;
  for (const glm::uvec3& t : tris) {
    Scene s = base;
    s.materials = {emissive({1, 1, 1})};
    add_triangles(s, p, {t}, 0);
    renderer.render(s, image);
    for (int i = 0; i < 48 * 48; ++i) count[i] += image.pixels[i].x > 0.5f;
  }
  // The far edge (z = -6, 0.5 below the eye) is seen at row
  // 24 + 24 * (0.5 / 6) / tan 30 = 27.5; the floor spans every column below
  // it, and every row down to the bottom needs the clipped triangles.
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      EXPECT_LE(count[y * 48 + x], 1) << x << "," << y;
      if (y >= 29) EXPECT_EQ(count[y * 48 + x], 1) << x << "," << y;
    }
}

}  // namespace
}  // namespace valgus
