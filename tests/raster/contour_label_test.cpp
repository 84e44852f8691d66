// Labelled index contours on a tilted plane seen from straight above, whose
// contour lines are straight lines at hand-computed places: the label sits
// on the index line with the line taken away around it, reads upright along
// the line, and index contours are wider than the others.
#include "image/font.h"
#include "raster/map_scene.h"

#include <valgus/render.h>

#include <gtest/gtest.h>

#include <cmath>

namespace valgus {
namespace {

constexpr int kWidth = 300, kHeight = 200;
constexpr float kLabelSize = 12;

// The plane h = 0.5 + 0.5 (z cos a - x sin a) - 0.0025 over the view; an
// orthographic camera above it shows 100 pixels per world unit with window
// X = 100 x + 150, Y = 100 z + 100, so h = 0.5 + ((Y - 100) cos a - (X - 150)
// sin a) / 200 - 0.0025. At a = 0 the contour of height 0.1 k runs along the
// centres of row 20 k.
Scene tilted_plane(float angle_deg) {
  Scene s = testing::top_view_map(kWidth, kHeight, 0.1f);
  s.background = glm::vec3(1);
  MapStyle& map = s.materials[0].npr.map;
  map.contour_width_px = 1;
  map.index_every = 5;
  map.index_width_px = 3;
  map.label_size_px = kLabelSize;
  map.label_spacing_px = 10000;  // one label per contour
  const float a = glm::radians(angle_deg);
  auto height = [&](float x, float z) { return 0.5f + 0.5f * (z * std::cos(a) - x * std::sin(a)) - 0.0025f; };
  Mesh mesh;
  for (const auto [x, z] : {std::pair{-3.0f, -3.0f}, {3.0f, -3.0f}, {3.0f, 3.0f}, {-3.0f, 3.0f}})
    mesh.positions.push_back({x, height(x, z), z});
  mesh.triangles = {{0, 2, 1}, {0, 3, 2}};
  compute_vertex_normals(mesh, NormalWeighting::unit);
  s.meshes.push_back(std::move(mesh));
  Object o;
  o.shading = ShadingMode::phong;
  s.objects.push_back(o);
  return s;
}

double ink(const Image& image, int x, int y) { return 1.0 - image.at(x, y).x; }
double column_ink(const Image& image, int x, int y0, int y1) {
  double sum = 0;
  for (int y = y0; y <= y1; ++y) sum += ink(image, x, y);
  return sum;
}

TEST(RasterContourLabels, IndexContourLabelledUprightWithAGapInTheLine) {
  const Scene s = tilted_plane(0);
  const Image image = render(s);
  // Away from the label (the right half): ordinary contours (rows 80, 120)
  // carry 1 pixel of ink per column, the index contour (row 100) 3.
  for (int x = 200; x < 290; x += 7) {
    EXPECT_NEAR(column_ink(image, x, 75, 85), 1.0, 0.05) << x;
    EXPECT_NEAR(column_ink(image, x, 115, 125), 1.0, 0.05) << x;
    EXPECT_NEAR(column_ink(image, x, 94, 107), 3.0, 0.05) << x;
  }
  // The text: ink between 3 and 6 rows from the line's centre (100.5), out
  // of the line (half width 1.5 + the pixel) but inside the digits' capital
  // height (8.7 px for DejaVu Sans at 12 px).
  int left = kWidth, right = -1;
  for (int y = 94; y <= 107; ++y) {
    if (std::abs(y + 0.5 - 100.5) < 3) continue;
    for (int x = 0; x < kWidth; ++x)
      if (ink(image, x, y) > 0.3) left = std::min(left, x), right = std::max(right, x);
  }
  ASSERT_GE(right, 0) << "no label";
  const double text_width = default_font().width("0.5", kLabelSize);
  // One label, as wide as its text, at the first place along the line
  // (from the left) where its box fits in the image: its centre lies
  // between half the text and half the text plus half an em from the edge.
  EXPECT_NEAR(right - left + 1, text_width, 2.5);
  const double centre = 0.5 * (left + right + 1);
  EXPECT_GT(centre, 0.5 * text_width);
  EXPECT_LT(centre, 0.5 * text_width + 0.5 * kLabelSize + 1);
  // The gap: past the text's right end the line is taken away for the
  // margin (0.35 em = 4.2 px), then it is back at full width.
  for (int x = right + 2; x <= right + 4; ++x) EXPECT_LT(column_ink(image, x, 94, 107), 0.05) << x;
  for (int x = right + 7; x <= right + 20; ++x) EXPECT_NEAR(column_ink(image, x, 94, 107), 3.0, 0.05) << x;
  // Upright: the decimal point, at the centre of "0.5" (digits share one
  // advance), sits on the baseline, cap/2 = 4.4 px below the line's centre:
  // ink below, none above.
  const int c = int(std::floor(centre));
  double below = 0, above = 0;
  for (int x = c - 1; x <= c; ++x) {
    below += column_ink(image, x, 102, 106);
    above += column_ink(image, x, 94, 99);
  }
  EXPECT_GT(below, 1.0);
  EXPECT_LT(above, 0.1);
}

TEST(RasterContourLabels, LabelFollowsASlantedLineAndStaysUpright) {
  for (const float angle : {30.0f, 150.0f}) {
    const Scene s = tilted_plane(angle);
    const Image image = render(s);
    // The index contour h = 0.5 passes through the image centre (150, 100)
    // (shifted by 0.0025 * 200 = 0.5 px along the gradient) in direction
    // (cos a, sin a); n is its unit normal, pointing uphill.
    const double a = glm::radians(double(angle));
    const glm::dvec2 along(std::cos(a), std::sin(a)), n(-std::sin(a), std::cos(a));
    const glm::dvec2 origin = glm::dvec2(150, 100) + 0.5 * n;
    // Ink off the line (3 to 6 px from its centre) is text: its principal
    // axis runs along the line.
    double sw = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const glm::dvec2 d = glm::dvec2(x + 0.5, y + 0.5) - origin;
        const double off = std::abs(glm::dot(d, n));
        if (off < 3 || off > 6) continue;
        const double w = ink(image, x, y);
        sw += w, sx += w * d.x, sy += w * d.y;
        sxx += w * d.x * d.x, syy += w * d.y * d.y, sxy += w * d.x * d.y;
      }
    ASSERT_GT(sw, 10) << angle;
    const glm::dvec2 mean(sx / sw, sy / sw);
    const double cxx = sxx / sw - mean.x * mean.x, cyy = syy / sw - mean.y * mean.y, cxy = sxy / sw - mean.x * mean.y;
    const double axis = 0.5 * std::atan2(2 * cxy, cxx - cyy);
    const double line = std::atan(std::tan(a));  // the line's angle in (-90, 90) degrees
    EXPECT_NEAR(glm::degrees(axis), glm::degrees(line), 5.0) << angle;
    // Upright: reading direction r has r.x > 0, and the text's down side,
    // (-r.y, r.x) in window coordinates, has the decimal point.
    const glm::dvec2 r = along.x > 0 ? along : -along, down(-r.y, r.x);
    const glm::dvec2 centre = origin + glm::dot(mean, r) * r;
    double on_down = 0, on_up = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const glm::dvec2 d = glm::dvec2(x + 0.5, y + 0.5) - centre;
        if (std::abs(glm::dot(d, r)) > 0.8) continue;
        const double v = glm::dot(d, down);
        if (v > 2 && v < 6) on_down += ink(image, x, y);
        if (v < -2 && v > -6) on_up += ink(image, x, y);
      }
    EXPECT_GT(on_down, 0.5) << angle;
    EXPECT_LT(on_up, 0.1) << angle;
  }
}

}  // namespace
}  // namespace valgus
