// Shadows of the ray tracer against their closed forms. A sphere of radius r
// at c floats over the plane z = 0, seen from (0, 0, 1) with fov_y = 90
// degrees, so pixel centre (i + 1/2, j + 1/2) of a W x W image sees the plane
// point q = (2 (i + 1/2) / W - 1, 1 - 2 (j + 1/2) / W, 0). A point q is in the
// shadow of a directional light (l towards it) exactly when the line q + s l
// passes within r of c: |c - q|^2 - ((c - q).l)^2 < r^2 (the projected disc,
// an ellipse on the plane). A light of full angle alpha hides all of itself
// from q when angle(l, c - q) + alpha/2 <= asin(r / |c - q|) and none of it
// when angle(l, c - q) - alpha/2 >= asin(r / |c - q|).
// Both renderers are checked: the ray tracer, and the rasterizer in Phong
// mode with its shadows answered by Embree (trace::EmbreeVisibility).
//
// Shadow maps (raster::ShadowMaps) resolve the silhouette only to their
// texels: a plane point is required to be exactly in shadow or exactly lit
// only when the line from it to the light passes farther than delta from the
// sphere's outline, delta = 3 texels of the map at the sphere (2 for the
// 4 x 4 PCF footprint's reach, 1/2 for the silhouette rasterized at texel
// centres, 1/2 to spare), the texel's width bounded here from the geometry.
#include "raster/shadow_maps.h"
#include "trace/embree_visibility.h"
#include "trace/trace_scene.h"

#include <valgus/render.h>
#include <valgus/trace.h>

#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace valgus {
namespace {

using glm::dvec3;

constexpr int kSize = 256;
const dvec3 kCentre(-0.6, 0.0, 0.3);
constexpr double kRadius = 0.15;
const dvec3 kTravel = glm::normalize(dvec3(1, 0, -1));  // the light's direction
constexpr float kAmbient = 0.05f, kDiffuse = 0.8f;

Scene sphere_over_plane(float angle_deg, const dvec3& centre = kCentre) {
  Scene s;
  s.width = s.height = kSize;
  s.camera.eye = {0, 0, 1};
  s.camera.target = {0, 0, 0};
  s.camera.fov_y_deg = 90;
  s.camera.near = 0.1f;
  s.camera.far = 10;
  s.ambient = glm::vec3(kAmbient);
  Material white;
  white.ambient = glm::vec3(1);
  white.diffuse = glm::vec3(kDiffuse);
  const std::uint32_t plane = testing::add_material(s, white);
  Mesh quad;
  quad.positions = {{-1.5f, -1.5f, 0}, {1.5f, -1.5f, 0}, {1.5f, 1.5f, 0}, {-1.5f, 1.5f, 0}};
  quad.normals.assign(4, {0, 0, 1});
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};
  testing::add_object(s, quad, plane);
  const glm::mat4 m = glm::scale(glm::translate(glm::mat4(1), glm::vec3(centre)), glm::vec3(float(kRadius)));
  testing::add_object(s, testing::uv_sphere(128), testing::add_material(s, testing::emitting({0.3f, 0.2f, 0.1f})), m);
  Light sun;
  sun.direction = glm::vec3(kTravel);
  sun.shadows = true;
  sun.angle_deg = angle_deg;
  s.lights.push_back(sun);
  return s;
}

dvec3 plane_point(double x, double y) { return {2 * x / kSize - 1, 1 - 2 * y / kSize, 0}; }

// Does the camera ray through (x, y) meet the sphere (slightly enlarged)?
bool sees_sphere(double x, double y, const dvec3& centre = kCentre) {
  const dvec3 eye(0, 0, 1), d = glm::normalize(plane_point(x, y) - eye), oc = eye - centre;
  const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - 1.1 * 1.1 * kRadius * kRadius;
  return b * b - c >= 0;
}

// -1: the sun is wholly hidden from q, +1: wholly visible, 0: partly.
int sun_visibility(const dvec3& q, double angle_deg) {
  const dvec3 l = -kTravel, to_c = kCentre - q;
  const double dist = glm::length(to_c);
  const double gamma = std::acos(std::clamp(glm::dot(l, to_c) / dist, -1.0, 1.0));
  const double beta = std::asin(kRadius / dist), half = glm::radians(angle_deg) / 2;
  if (gamma + half <= beta) return -1;
  if (gamma - half >= beta) return 1;
  return 0;
}

// The classification of the whole pixel: the same at its four corners, or 0.
int pixel_class(int i, int j, double angle_deg) {
  int first = 2;
  for (double dx : {0.0, 1.0})
    for (double dy : {0.0, 1.0}) {
      const int c = sun_visibility(plane_point(i + dx, j + dy), angle_deg);
      if (first == 2) first = c;
      if (c != first) return 0;
    }
  return first;
}

enum class Renderer { ray, raster };

class TraceShadows : public ::testing::TestWithParam<Renderer> {};

Image render_with(Renderer which, const Scene& scene) {
  Image image;
  if (which == Renderer::ray) {
    TraceOptions options;
    options.shadow_samples = 16;
    RayTracer(options).render(scene, image);
  } else {
    trace::EmbreeVisibility shadows(false, 16);
    shadows.update(scene);
    valgus::Renderer(RenderOptions{0, &shadows}).render(scene, image);
  }
  return image;
}

TEST_P(TraceShadows, HardShadowIsTheProjectedEllipse) {
  const Scene scene = sphere_over_plane(0);
  const Image shadowed = render_with(GetParam(), scene);
  Scene unshadowed = scene;
  unshadowed.lights[0].shadows = false;
  const Image plain = render_with(GetParam(), unshadowed);
  const float lit = kAmbient + kDiffuse * float(std::sqrt(0.5));
  int inside = 0, outside = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      if (sees_sphere(i + 0.5, j + 0.5)) continue;
      const int c = pixel_class(i, j, 0);
      if (c == -1) {
        ++inside;
        EXPECT_NEAR(shadowed.at(i, j).x, kAmbient, 1e-6) << "lit pixel inside the shadow: " << i << "," << j;
      } else if (c == 1) {
        ++outside;
        // No acne, no leak: exactly the unshadowed colour, the plane's lit value.
        ASSERT_EQ(shadowed.at(i, j), plain.at(i, j)) << "dark pixel outside the shadow: " << i << "," << j;
        EXPECT_NEAR(plain.at(i, j).x, lit, 1e-5) << i << "," << j;
      }
    }
  // The ellipse has semi-axes r / cos 45 and r: pi r^2 sqrt 2 of plane, (W/2)^2 pixels per unit area.
  const double area_px = 3.14159265 * kRadius * kRadius * std::sqrt(2.0) * (kSize / 2.0) * (kSize / 2.0);
  EXPECT_GT(inside, 0.9 * area_px);
  EXPECT_GT(outside, kSize * kSize / 2);
}

TEST_P(TraceShadows, SoftShadowHasUmbraAndPenumbraWhereTheyBelong) {
  const double angle = 8;
  const Image image = render_with(GetParam(), sphere_over_plane(float(angle)));
  const float lit = kAmbient + kDiffuse * float(std::sqrt(0.5));
  int umbra = 0, penumbra_between = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      if (sees_sphere(i + 0.5, j + 0.5)) continue;
      const float v = image.at(i, j).x;
      const int c = pixel_class(i, j, angle);
      if (c == -1) {
        ++umbra;
        EXPECT_NEAR(v, kAmbient, 1e-6) << i << "," << j;
      }
      if (c == 1) EXPECT_NEAR(v, lit, 1e-5) << i << "," << j;
      if (c == 0 && sun_visibility(plane_point(i + 0.5, j + 0.5), angle) == 0)
        penumbra_between += v > kAmbient + 0.01f && v < lit - 0.01f;
    }
  EXPECT_GT(umbra, 100);
  EXPECT_GT(penumbra_between, 100);
}

// How far from the sphere's centre c the line from plane point q towards
// the light passes (infinity if the sphere is not between them); the light
// is at `light`, or infinitely far along -kTravel when directional.
double miss_distance(const dvec3& q, const dvec3& c, const dvec3* light) {
  const dvec3 l = light ? glm::normalize(*light - q) : -kTravel, to_c = c - q;
  const double t = glm::dot(to_c, l);
  if (t <= 0 || (light && t >= glm::length(*light - q))) return 1e30;
  return std::sqrt(std::max(0.0, glm::dot(to_c, to_c) - t * t));
}

// -1: deep in the shadow at all four corners of pixel (i, j), +1: lit well
// clear of it, 0: within delta of the outline somewhere.
int map_pixel_class(int i, int j, const dvec3& c, const dvec3* light, double delta) {
  int inside = 0, outside = 0;
  for (double dx : {0.0, 1.0})
    for (double dy : {0.0, 1.0}) {
      const double m = miss_distance(plane_point(i + dx, j + dy), c, light);
      inside += m < kRadius - delta;
      outside += m > kRadius + delta;
    }
  return inside == 4 ? -1 : outside == 4 ? 1 : 0;
}

constexpr int kMapSize = 512;

Image render_with_maps(const Scene& scene) {
  raster::ShadowMaps maps(false, kMapSize, 0);
  maps.update(scene);
  Image image;
  valgus::Renderer(RenderOptions{0, &maps}).render(scene, image);
  return image;
}

// Every pixel deep in the shadow is ambient only, every one clear of it
// exactly the unshadowed render (no acne, no leak); returns how many were
// deep inside.
int check_map_shadow(const Scene& scene, const dvec3& c, const dvec3* light, double delta) {
  const Image shadowed = render_with_maps(scene);
  Scene unshadowed = scene;
  unshadowed.lights[0].shadows = false;
  const Image plain = render(unshadowed);
  int inside = 0, outside = 0, lit = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i) {
      if (sees_sphere(i + 0.5, j + 0.5, c)) continue;
      const int k = map_pixel_class(i, j, c, light, delta);
      if (k == -1) {
        ++inside;
        EXPECT_NEAR(shadowed.at(i, j).x, kAmbient, 1e-6) << "lit pixel inside the shadow: " << i << "," << j;
      } else if (k == 1) {
        ++outside;
        lit += plain.at(i, j).x > kAmbient + 0.1f;
        EXPECT_EQ(shadowed.at(i, j), plain.at(i, j)) << "dark pixel outside the shadow: " << i << "," << j;
      }
    }
  EXPECT_GT(outside, kSize * kSize / 2);
  EXPECT_GT(lit, kSize * kSize / 4);
  return inside;
}

TEST(ShadowMaps, DirectionalShadowIsTheProjectedEllipse) {
  // The map is fitted to the scene's bounds (the view sees all of them):
  // across l its sides span at most the quad's 3 units, widened by the 4
  // texels kept at each edge.
  const double texel = 3.0 / (kMapSize - 2 * raster::kMapMargin);
  const int inside = check_map_shadow(sphere_over_plane(0), kCentre, nullptr, 3 * texel);
  const double shrunk = kRadius - 3 * texel;
  EXPECT_GT(inside, 0.9 * 3.14159265 * shrunk * shrunk * std::sqrt(2.0) * (kSize / 2.0) * (kSize / 2.0));
}

// A perspective map of half-width tan_half at unit distance (before the
// margin) has texels of angular width at most 2 t / size (at its axis), t
// the half-width with the margin; at the sphere, distance |light - c| away,
// that is 2 t |light - c| / size across.
double perspective_delta(double tan_half, const dvec3& light, const dvec3& c) {
  const double t = tan_half * kMapSize / (kMapSize - 2 * raster::kMapMargin);
  return 3 * 2 * t * glm::length(light - c) / kMapSize;
}

TEST(ShadowMaps, SpotShadowIsTheProjectedDisc) {
  Scene scene = sphere_over_plane(0);
  // The shadow falls around x = -0.3, clear of the sphere's image.
  const dvec3 light(-1.3, 0, 1.0);
  Light& spot = scene.lights[0];
  spot.type = LightType::spot;
  spot.position = glm::vec3(light);
  spot.direction = glm::vec3(glm::normalize(dvec3(-0.3, 0, 0) - light));
  spot.cutoff_deg = 45;
  const double delta = perspective_delta(1.0, light, kCentre);
  const int inside = check_map_shadow(scene, kCentre, &light, delta);
  EXPECT_GT(inside, 500);
}

TEST(ShadowMaps, PointShadowCrossesCubeFaces) {
  // The sphere seen from the light spans 27 to 56 degrees from straight
  // down: its shadow (x = -0.34 ... 0.53) falls across the -Z and +X faces'
  // seam at 45 degrees (x = 0.1).
  const dvec3 centre(-0.4, 0, 0.45), light(-0.8, 0, 0.9);
  Scene scene = sphere_over_plane(0, centre);
  Light& point = scene.lights[0];
  point.type = LightType::point;
  point.position = glm::vec3(light);
  const double delta = perspective_delta(1.0, light, centre);
  raster::ShadowMaps maps(false, kMapSize, 0);
  maps.update(scene);
  ASSERT_EQ(maps.projections(0).size(), 6u);
  const int inside = check_map_shadow(scene, centre, &light, delta);
  EXPECT_GT(inside, 2000);
}

INSTANTIATE_TEST_SUITE_P(Both, TraceShadows, ::testing::Values(Renderer::ray, Renderer::raster),
                         [](const auto& info) { return info.param == Renderer::ray ? "Ray" : "Raster"; });

}  // namespace
}  // namespace valgus
