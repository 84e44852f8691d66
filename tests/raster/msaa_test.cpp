// Multisampling and supersampling against values worked out by hand: the
// standard sample positions (written here as the published fractions of the
// pixel as OpenGL measures them, from its bottom-left corner with y up, not
// as the renderer's table of sixteenths from the centre), the fraction of them inside a half-plane,
// watertight shared edges, depth per sample, and the resolve in linear
// light. Vertices are placed on the 1/256 grid, so the test's double
// arithmetic on them is exact and equals the rasterizer's integers.
#include "pixel_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

namespace valgus {
namespace {

using testing::add_triangles;
using testing::at_pixel;
using testing::emissive;
using testing::pixel_scene;

// D3D10.1's standard patterns as OpenGL reports them (glGetMultisamplefv:
// llvmpipe's 4x), from the bottom-left corner of the pixel, y up.
const std::map<int, std::vector<glm::dvec2>> kGlPositions = {
    {1, {{0.5, 0.5}}},
    {2, {{0.75, 0.75}, {0.25, 0.25}}},
    {4, {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}}},
    {8,
     {{0.5625, 0.3125}, {0.4375, 0.6875}, {0.8125, 0.5625}, {0.3125, 0.1875}, {0.1875, 0.8125}, {0.0625, 0.4375},
      {0.6875, 0.9375}, {0.9375, 0.0625}}},
    {16, {{0.5625, 0.5625}, {0.4375, 0.3125}, {0.3125, 0.625}, {0.75, 0.4375}, {0.1875, 0.375}, {0.625, 0.8125},
          {0.8125, 0.6875}, {0.6875, 0.1875}, {0.375, 0.875}, {0.5, 0.0625}, {0.25, 0.125}, {0.125, 0.75},
          {0.0, 0.5}, {0.9375, 0.25}, {0.875, 0.9375}, {0.0625, 0.0}}},
};

// The same in window coordinates, from the top-left corner with y down.
std::vector<glm::dvec2> window_positions(int n) {
  std::vector<glm::dvec2> p;
  for (const glm::dvec2& q : kGlPositions.at(n)) p.push_back({q.x, 1.0 - q.y});
  return p;
}

// The N x N supersampling grid: the fine pixels' centres.
std::vector<glm::dvec2> grid_positions(int n) {
  std::vector<glm::dvec2> p;
  for (int b = 0; b < n; ++b)
    for (int a = 0; a < n; ++a) p.push_back({(a + 0.5) / n, (b + 0.5) / n});
  return p;
}

glm::dvec2 snapped(glm::dvec2 p) { return glm::round(p * 256.0) / 256.0; }

// Twice the signed area of (a, b, p) with window y down.
double side(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) { return (b.y - a.y) * (p.x - a.x) - (b.x - a.x) * (p.y - a.y); }

constexpr int kSize = 24;

// A white emissive triangle (both faces shown) on black: what each pixel shows.
Image render_white(const std::vector<glm::dvec2>& window, int msaa, int ssaa = 1) {
  Scene s = pixel_scene(kSize);
  s.msaa = msaa;
  s.ssaa = ssaa;
  s.materials = {emissive({1, 1, 1})};
  s.materials[0].double_sided = true;
  std::vector<glm::vec3> p;
  for (const glm::dvec2& w : window) p.push_back(at_pixel(s, w.x, w.y));
  std::vector<glm::uvec3> tris;
  for (unsigned i = 0; i + 2 < p.size(); i += 3) tris.push_back({i, i + 1, i + 2});
  add_triangles(s, p, tris, 0);
  return render(s);
}

// A half-plane's edge through P at angle theta, the triangle reaching 60
// pixels either way and 60 pixels into the side it fills, so that within
// the 24-pixel image only the edge A -> B shows. Each pixel must be the
// fraction of its sample positions strictly on the filled side (no sample
// lies on the edge: checked).
void expect_half_plane(const std::vector<glm::dvec2>& positions, int msaa, int ssaa, double tolerance) {
  const glm::dvec2 p(12 + 37.0 / 256, 11 + 201.0 / 256);
  for (double theta_deg : {30.0, 63.4, 100.0, 200.0, 333.0}) {
    const double t = glm::radians(theta_deg);
    const glm::dvec2 d(std::cos(t), std::sin(t)), n(-d.y, d.x);
    const glm::dvec2 a = snapped(p - 60.0 * d), b = snapped(p + 60.0 * d), c = snapped(p + 60.0 * n);
    const Image image = render_white({a, b, c}, msaa, ssaa);
    const double inside_sign = side(a, b, c) > 0 ? 1 : -1;
    int partial = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        int inside = 0;
        for (const glm::dvec2& s : positions) {
          const double e = side(a, b, glm::dvec2(x, y) + s) * inside_sign;
          ASSERT_NE(e, 0.0) << "a sample on the edge: pick another edge";
          inside += e > 0;
        }
        partial += inside > 0 && inside < int(positions.size());
        const double expected = double(inside) / double(positions.size());
        ASSERT_NEAR(image.at(x, y).x, expected, tolerance) << theta_deg << " deg, pixel " << x << "," << y;
        ASSERT_EQ(image.at(x, y).x, image.at(x, y).z);
      }
    EXPECT_GT(partial, 3) << theta_deg << " deg: the edge should cross pixels between their samples";
  }
}

TEST(RasterMultisample, HalfPlaneCoverageIsTheFractionOfStandardSamplesInside) {
  // k of n samples weigh k/n exactly (n a power of two): no tolerance.
  for (int n : {2, 4, 8, 16}) {
    SCOPED_TRACE(n);
    expect_half_plane(window_positions(n), n, 1, 0.0);
  }
}

TEST(RasterSupersample, HalfPlaneCoverageIsTheFractionOfGridCentresInside) {
  // The mean of N^2 values, summed then scaled by 1/N^2 in float.
  for (int n : {2, 3}) {
    SCOPED_TRACE(n);
    expect_half_plane(grid_positions(n), 1, n, 1e-6);
  }
}

TEST(RasterSupersample, WithMultisamplingEachFinePixelTakesTheStandardSamples) {
  // 2 x 2 fine pixels of 4 samples each: 16 positions per image pixel.
  std::vector<glm::dvec2> positions;
  for (const glm::dvec2& fine : grid_positions(2))
    for (const glm::dvec2& s : window_positions(4)) positions.push_back(fine - 0.25 + s * 0.5);
  expect_half_plane(positions, 4, 2, 1e-6);
}

// A jittered grid of triangles over the whole image, some vertices on sample
// positions and pixel centres: drawn one triangle at a time, every sample is
// covered by exactly one triangle, so the coverages add up to 1 at every
// pixel, exactly.
TEST(RasterMultisample, SharedEdgesCoverEverySampleExactlyOnce) {
  std::vector<glm::dvec2> v;
  const int cells = 4;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      glm::dvec2 q(-2 + i * (kSize + 4.0) / cells, -2 + j * (kSize + 4.0) / cells);
      const bool inner = i > 0 && i < cells && j > 0 && j < cells;
      if (inner) q += glm::dvec2(((i * 7 + j * 3) % 5 - 2) * 0.61, ((i * 5 + j) % 7 - 3) * 0.37);
      q = snapped(q);
      if (inner && (i + j) % 3 == 0) q = glm::floor(q) + window_positions(4)[(i + j) % 4];  // on a 4x sample
      if (inner && (i + j) % 3 == 1) q = glm::floor(q) + 0.5;                           // on a pixel centre
      v.push_back(q);
    }
  std::vector<std::vector<glm::dvec2>> triangles;
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const glm::dvec2 p00 = v[j * (cells + 1) + i], p10 = v[j * (cells + 1) + i + 1];
      const glm::dvec2 p01 = v[(j + 1) * (cells + 1) + i], p11 = v[(j + 1) * (cells + 1) + i + 1];
      triangles.push_back({p00, p10, p11});
      triangles.push_back({p00, p11, p01});
    }
  for (int n : {2, 4, 8, 16}) {
    std::vector<float> sum(kSize * kSize, 0.0f);
    int partial = 0;
    for (const auto& t : triangles) {
      const Image image = render_white(t, n);
      for (int i = 0; i < kSize * kSize; ++i) {
        sum[i] += image.pixels[i].x;
        partial += image.pixels[i].x > 0 && image.pixels[i].x < 1;
      }
    }
    for (int i = 0; i < kSize * kSize; ++i) ASSERT_EQ(sum[i], 1.0f) << n << " samples, pixel " << i % kSize << "," << i / kSize;
    EXPECT_GT(partial, 100) << n;
  }
}

// Two planes crossing along the world line x = x0 on z = 0 (window column
// X0): right of it the red plane is nearer, left of it the green one. With
// depth per sample, each pixel is red in the fraction of its samples right
// of X0 and green in the rest.
TEST(RasterMultisample, DepthIsTestedPerSample) {
  const double x0_window = 9 + 93.0 / 256;  // not on the 1/16 grid of the samples
  for (int n : {4, 16}) {
    Scene s = pixel_scene(kSize);
    s.msaa = n;
    s.materials = {emissive({1, 0, 0}), emissive({0, 1, 0})};
    for (Material& m : s.materials) m.double_sided = true;
    const float x0 = at_pixel(s, x0_window, 0).x;
    for (std::uint32_t plane = 0; plane < 2; ++plane) {
      const float slope = plane == 0 ? 0.2f : -0.2f;
      std::vector<glm::vec3> p;
      for (float x : {-1.5f, 1.5f})
        for (float y : {-1.5f, 1.5f}) p.push_back({x, y, slope * (x - x0)});
      add_triangles(s, p, {{0, 2, 3}, {0, 3, 1}}, plane);
    }
    const Image image = render(s);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        int right = 0;
        for (const glm::dvec2& q : window_positions(n)) right += x + q.x > x0_window;
        EXPECT_EQ(image.at(x, y).x, float(right) / float(n)) << n << " samples, pixel " << x << "," << y;
        EXPECT_EQ(image.at(x, y).y, float(n - right) / float(n)) << n << " samples, pixel " << x << "," << y;
      }
  }
}

// A white rectangle on black whose right edge runs through the centres of
// column 10. 4x: samples at x = 0.375 and 0.125 of the pixel lie left of it,
// 0.875 and 0.625 right: half covered. 16x: 8 of the 16 lie left of x = 0.5,
// and the one at exactly 0.5 is on a right edge, which the top-left rule
// leaves out: half again. Half of white, resolved in linear light, is 0.5,
// whose sRGB code is round(255 (1.055 * 0.5^(1/2.4) - 0.055)) = round(187.5)
// = 188, not the 128 of averaging codes.
TEST(RasterMultisample, ResolvesInLinearLightBeforeEncoding) {
  for (int n : {4, 16}) {
    Scene s = pixel_scene(kSize);
    s.msaa = n;
    s.materials = {emissive({1, 1, 1})};
    s.materials[0].double_sided = true;
    add_triangles(s,
                  {at_pixel(s, -5, -5), at_pixel(s, 10.5, -5), at_pixel(s, 10.5, kSize + 5), at_pixel(s, -5, kSize + 5)},
                  {{0, 1, 2}, {0, 2, 3}}, 0);
    Renderer renderer;
    SrgbImage codes;
    renderer.render(s, codes);
    Image linear;
    renderer.render(s, linear);
    for (int y = 0; y < kSize; ++y) {
      const std::uint8_t* row = codes.rgb.data() + 3 * std::size_t(y) * kSize;
      EXPECT_EQ(row[3 * 9], 255) << n << " row " << y;
      EXPECT_EQ(row[3 * 10], 188) << n << " row " << y;
      EXPECT_EQ(row[3 * 10 + 2], 188) << n << " row " << y;
      EXPECT_EQ(row[3 * 11], 0) << n << " row " << y;
      EXPECT_EQ(linear.at(10, y).x, 0.5f) << n << " row " << y;  // what EXR keeps
    }
  }
}

// Shading once per pixel at the centre extrapolates; --centroid does not.
// A Gouraud triangle lit by a light along its normal at vertex 0 only
// (vertices 1 and 2 have normals at 90 degrees to the light): its colour is
// lambda_0, the barycentric of vertex 0, linear on the screen (the triangle
// faces the camera, so w is constant). A partly covered pixel is
// (covered / 4) lambda_0(q) on black, with q the pixel centre (OpenGL's
// default: lambda_0 < 0 where the centre lies beyond the edge opposite
// vertex 0) or, with centroid sampling, the mean of the covered samples.
TEST(RasterMultisample, CentreShadingExtrapolatesCentroidDoesNot) {
  const std::vector<glm::dvec2> v = {snapped({12.16, 3.3}), snapped({3.05, 20.02}), snapped({21.39, 18.59})};
  const auto lambda0 = [&](glm::dvec2 q) { return side(v[1], v[2], q) / side(v[1], v[2], v[0]); };
  for (bool centroid : {false, true}) {
    Scene s = pixel_scene(kSize);
    s.msaa = 4;
    s.centroid = centroid;
    Material m;
    m.diffuse = glm::vec3(1);
    m.specular = glm::vec3(0);
    s.materials = {m};
    Light light;
    light.direction = {0, 0, -1};  // travels towards -z: l = +z
    s.lights = {light};
    std::vector<glm::vec3> p;
    for (const glm::dvec2& w : v) p.push_back(at_pixel(s, w.x, w.y));
    add_triangles(s, p, {{0, 1, 2}}, 0, ShadingMode::gouraud);
    s.meshes[0].normals = {{0, 0, 1}, {1, 0, 0}, {1, 0, 0}};
    const Image image = render(s);
    int extrapolated = 0, partial = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        glm::dvec2 sum(0);
        int covered = 0;
        for (const glm::dvec2& q : window_positions(4)) {
          const glm::dvec2 at = glm::dvec2(x, y) + q;
          bool in = true;
          for (int k = 0; k < 3; ++k) {
            const double e = side(v[(k + 1) % 3], v[(k + 2) % 3], at) * (side(v[1], v[2], v[0]) > 0 ? 1 : -1);
            ASSERT_NE(e, 0.0);
            in &= e > 0;
          }
          if (in) sum += at, ++covered;
        }
        const glm::dvec2 centre(x + 0.5, y + 0.5);
        const glm::dvec2 q = centroid && covered > 0 && covered < 4 ? sum / double(covered) : centre;
        const double expected = covered / 4.0 * lambda0(q);
        EXPECT_NEAR(image.at(x, y).x, expected, 2e-5) << (centroid ? "centroid" : "centre") << " pixel " << x << "," << y;
        partial += covered > 0 && covered < 4;
        extrapolated += covered > 0 && lambda0(q) < -0.01;
      }
    EXPECT_GT(partial, 20);
    if (centroid)
      EXPECT_EQ(extrapolated, 0);
    else
      EXPECT_GE(extrapolated, 2);  // some covered pixels have their centre beyond the edge
  }
}

}  // namespace
}  // namespace valgus
