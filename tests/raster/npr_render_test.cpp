// Rendered non-photorealistic styles against values worked out by hand or
// from closed forms: toon band edges on a sphere, Gooch colours, outline
// widths on a cube, contour circles on a paraboloid, hatched tone.
#include "geometry/height_field.h"
#include "raster/map_scene.h"
#include "raster/pixel_scene.h"
#include "shading/gooch.h"

#include <valgus/render.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace valgus {
namespace {

Mesh uv_sphere(int slices, int stacks) {
  Mesh m;
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i <= slices; ++i) {
      const float theta = std::numbers::pi_v<float> * float(j) / float(stacks);
      const float phi = 2 * std::numbers::pi_v<float> * float(i) / float(slices);
      const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
      m.positions.push_back(p);
      m.normals.push_back(p);
    }
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = j * (slices + 1) + i, b = a + slices + 1;
      m.triangles.push_back({a, b, a + 1});
      m.triangles.push_back({a + 1, b, b + 1});
    }
  return m;
}

Scene sphere_scene(const Material& material, const glm::vec3& light_direction) {
  Scene s;
  s.width = s.height = 200;
  s.camera.eye = {0, 0, 4};
  s.camera.fov_y_deg = 40;
  Light light;
  light.direction = light_direction;
  s.lights.push_back(light);
  s.materials.push_back(material);
  s.meshes.push_back(uv_sphere(256, 128));
  Object o;
  o.shading = ShadingMode::phong;
  s.objects.push_back(o);
  return s;
}

// The unit sphere's normal seen through pixel (x, y), by intersecting the
// pixel centre's ray with the sphere (independent of the mesh).
std::optional<glm::vec3> sphere_normal(const Scene& s, int x, int y) {
  const float t = std::tan(glm::radians(s.camera.fov_y_deg) / 2);
  const glm::vec3 d = glm::normalize(glm::vec3((2 * (x + 0.5f) / s.width - 1) * t, (1 - 2 * (y + 0.5f) / s.height) * t, -1));
  const glm::vec3 o = s.camera.eye;
  const float b = glm::dot(o, d), c = glm::dot(o, o) - 1, disc = b * b - c;
  if (disc < 0) return std::nullopt;
  return o + (-b - std::sqrt(disc)) * d;
}

TEST(RasterNpr, ToonBandsChangeAtTheComputedThresholdsOnASphere) {
  Material m;
  m.ambient = glm::vec3(0);
  m.diffuse = glm::vec3(1);
  m.npr.model = NprModel::toon;
  m.npr.toon.ramp = {glm::vec3(0.25f), glm::vec3(0.5f), glm::vec3(0.75f), glm::vec3(1.0f)};
  m.npr.toon.rim_color = glm::vec3(0);
  const glm::vec3 l = glm::normalize(glm::vec3(1, 0.2f, 0.3f));
  Scene s = sphere_scene(m, -l);
  const Image image = render(s);
  // Band k for u = (1 + n.l)/2 in [k/4, (k+1)/4): thresholds n.l = -0.5, 0, 0.5.
  int checked = 0, near_threshold = 0;
  int count[4] = {};
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const auto n = sphere_normal(s, x, y);
      if (!n) continue;
      // Skip the outermost ring, where the mesh and the sphere differ by more.
      if (glm::dot(*n, glm::normalize(s.camera.eye - *n)) < 0.2f) continue;
      const float n_dot_l = glm::dot(*n, l);
      const float to_threshold = std::min({std::abs(n_dot_l + 0.5f), std::abs(n_dot_l), std::abs(n_dot_l - 0.5f)});
      if (to_threshold < 0.01f) continue;  // within the tessellation's normal error
      if (to_threshold < 0.03f) ++near_threshold;
      const int k = std::clamp(int(std::floor((1 + n_dot_l) / 2 * 4)), 0, 3);
      ++count[k];
      ASSERT_FLOAT_EQ(image.at(x, y).x, 0.25f * float(k + 1)) << x << "," << y << " n.l " << n_dot_l;
      ++checked;
    }
  for (int k = 0; k < 4; ++k) EXPECT_GT(count[k], 100) << k;
  EXPECT_GT(near_threshold, 300);  // pixels close on either side of the edges were tested
  EXPECT_GT(checked, 10000);
}

TEST(RasterNpr, GoochPixelsEqualThePaperFormulaInEveryShadingMode) {
  const glm::vec3 k_d(0.5f, 0.25f, 1.0f);
  // By hand (b = y = 0.4, alpha = 0.2, beta = 0.6): k_cool = (0.1, 0.05, 0.6), k_warm = (0.7, 0.55, 0.6).
  const glm::vec3 cool(0.1f, 0.05f, 0.6f), warm(0.7f, 0.55f, 0.6f);
  struct Case {
    glm::vec3 direction;  // the light travels this way; the quad's normal is +z
    glm::vec3 expected;
  };
  for (const Case c : {Case{{0, 0, 1}, cool}, Case{{1, 0, 0}, 0.5f * (cool + warm)}, Case{{0, 0, -1}, warm}})
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
      Scene s = testing::pixel_scene(16);
      Material m;
      m.diffuse = k_d;
      m.npr.model = NprModel::gooch;
      s.materials.push_back(m);
      Light light;
      light.direction = c.direction;
      s.lights.push_back(light);
      testing::add_triangles(s, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}, 0, mode);
      const Image image = render(s);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(image.at(8, 8)[i], c.expected[i], 1e-6f) << int(mode);
    }
}

// A cube of side 1 about the origin, 24 vertices (each face its own corners).
Mesh cube() {
  Mesh m;
  const glm::vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& f : n) {
    const glm::vec3 u = std::abs(f.x) > 0 ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 v = glm::cross(f, u);
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      m.positions.push_back(0.5f * (f + float(a) * u + float(b) * v));
      m.normals.push_back(f);
    }
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
  }
  return m;
}

Scene cube_scene(float width, bool dashed) {
  Scene s;
  s.width = s.height = 200;
  s.background = glm::vec3(1);
  s.camera.eye = {0, 0, 3};
  s.camera.fov_y_deg = 30;
  Material white;
  white.ambient = white.diffuse = glm::vec3(0);
  white.emission = glm::vec3(1);
  s.materials.push_back(white);
  s.meshes.push_back(cube());
  compute_edge_adjacency(s.meshes[0]);
  Object o;
  o.outline.enabled = true;
  o.outline.width_px = width;
  o.outline.hidden_dashed = dashed;
  s.objects.push_back(o);
  return s;
}

TEST(RasterNpr, OutlineWidthMeasuredOnACube) {
  for (const float width : {1.0f, 2.0f, 3.5f}) {
    const Scene s = cube_scene(width, false);
    const Image image = render(s);
    // The front face (z = 0.5, 2.5 from the eye) spans x = +-0.5; its left
    // edge is at window X = (1 - 0.5 / (2.5 tan 15deg)) * 100.
    const double edge = (1 - 0.5 / (2.5 * std::tan(glm::radians(15.0)))) * 100;
    // Ink across the edge on the middle row: the sum of (1 - value) is the
    // line's width for a box-filtered line (the integral of its coverage).
    double ink = 0;
    for (int x = int(edge) - 6; x <= int(edge) + 6; ++x) ink += 1.0 - image.at(x, 100).x;
    EXPECT_NEAR(ink, width, 0.1) << width;
    // The back face's edges (hidden behind the front face) leave no ink:
    // they project at X = (1 - 0.5 / (3.5 tan 15deg)) * 100.
    const double back = (1 - 0.5 / (3.5 * std::tan(glm::radians(15.0)))) * 100;
    for (int x = int(back) - 3; x <= int(back) + 3; ++x) EXPECT_NEAR(image.at(x, 100).x, 1.0f, 1e-5f) << x;
  }
}

TEST(RasterNpr, HiddenEdgesDashedWhenAsked) {
  const Scene s = cube_scene(2, true);
  const Image image = render(s);
  // Walk down the hidden back edge's column: inked and blank runs alternate.
  const int x = int((1 - 0.5 / (3.5 * std::tan(glm::radians(15.0)))) * 100);
  int inked = 0, blank = 0, switches = 0;
  bool last = false;
  for (int y = 80; y < 120; ++y) {
    const bool on = image.at(x, y).x < 0.5f;
    (on ? inked : blank)++;
    if (y > 80 && on != last) ++switches;
    last = on;
  }
  EXPECT_GT(inked, 8);
  EXPECT_GT(blank, 8);
  EXPECT_GE(switches, 4);
}

TEST(RasterNpr, ContourCirclesOnAParaboloidAtTheRightRadii) {
  // y = a (x^2 + z^2) on a 401 x 401 grid over [-1, 1]^2 (scale 2), seen from
  // straight above by an orthographic camera: the contour at height h is the
  // circle of radius sqrt(h / a).
  const int n = 401;
  const float a = 0.5f;
  std::vector<float> samples(n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x = 2.0f * i / (n - 1) - 1, z = 2.0f * j / (n - 1) - 1;
      samples[j * n + i] = a * (x * x + z * z);
    }
  Scene s = testing::top_view_map(300, 300, 0.1f);  // 150 pixels per world unit
  s.materials[0].npr.map.contour_width_px = 1.5f;
  s.materials[0].npr.map.index_every = 0;
  Mesh mesh = height_field_mesh(n, n, samples);
  for (glm::vec3& p : mesh.positions) p.x *= 2, p.z *= 2;  // back to [-1, 1]
  compute_vertex_normals(mesh, NormalWeighting::unit);
  s.meshes.push_back(std::move(mesh));
  Object o;
  o.shading = ShadingMode::phong;
  s.objects.push_back(o);
  const Image image = render(s);
  int inked = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const float wx = (x + 0.5f - 150) / 150, wz = (y + 0.5f - 150) / 150;
      const float r = std::hypot(wx, wz);
      // The level h = 0 is a single point (the apex), where the first-order
      // distance h / |grad h| is half the true one: not a line, left out.
      if (r > 0.98f || r < 0.03f) continue;
      // Pixels from the nearest circle of radius sqrt(k 0.1 / a).
      const float k = std::round(a * r * r / 0.1f);
      const float distance_px = std::abs(r - std::sqrt(k * 0.1f / a)) * 150;
      const float ink = 1 - image.at(x, y).x;
      if (distance_px > 1.6f) ASSERT_LT(ink, 0.02f) << x << "," << y << " r " << r;  // nowhere else
      if (distance_px < 0.2f && k > 0) {
        EXPECT_GT(ink, 0.9f) << x << "," << y << " r " << r;  // on the circles
        ++inked;
      }
    }
  EXPECT_GT(inked, 200);
}

TEST(RasterNpr, HatchedFlatPatchHasTheMeanToneOfItsShading) {
  for (const float tone : {0.2f, 0.5f, 0.8f}) {
    Scene s = testing::pixel_scene(256);
    Material m = testing::emissive(glm::vec3(tone));
    m.npr.art.style = ArtStyle::hatching;
    m.npr.art.scale = 1.5f;
    s.materials.push_back(m);
    testing::add_triangles(s, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}, 0);
    const Image image = render(s);
    double sum = 0;
    for (const glm::vec3& p : image.pixels) sum += p.x;
    EXPECT_NEAR(sum / double(image.pixels.size()), tone, 0.05) << tone;
    m.npr.art.style = ArtStyle::halftone;
    s.materials[0] = m;
    const Image dots = render(s);
    sum = 0;
    for (const glm::vec3& p : dots.pixels) sum += p.x;
    EXPECT_NEAR(sum / double(dots.pixels.size()), tone, 0.05) << tone;
  }
}

}  // namespace
}  // namespace valgus
