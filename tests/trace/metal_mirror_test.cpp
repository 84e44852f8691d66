// A metal of roughness 0 is a mirror in the ray tracer: a metal plane z = 0
// seen head-on from (0, 0, 3), and behind the camera a large quad at z = 5
// facing the plane that only emits E. No lights and no ambient, so a pixel
// of the plane is E times the metal's Fresnel reflectance at the angle its
// ray meets the plane, worked out here by hand:
//  - gltf-pbr, metallic 1, baseColor c: Schlick with F0 = c, so c * E at
//    the centre pixel (normal incidence) and c + (1 - c)(1 - cos)^5 at a
//    corner pixel, cos from the camera's geometry;
//  - cook-torrance, k_s 1, exact conductor of index n + ik: at normal
//    incidence ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2) (Born & Wolf);
//  - roughness above 0 is no mirror: the plane is black.
#include "trace/trace_scene.h"

#include <valgus/trace.h>

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cmath>

namespace valgus {
namespace {

constexpr int kSize = 33;  // odd: the centre pixel's ray is the axis
const glm::vec3 kEmission(0.5f, 0.8f, 1.0f);

Image render_plane(const Material& metal) {
  Scene s;
  s.width = s.height = kSize;
  // Looking down -z at the plane's centre from 3 above it.
  s.camera.eye = {0, 0, 3}, s.camera.target = {0, 0, 0}, s.camera.fov_y_deg = 60, s.camera.far = 100;
  testing::add_object(s, testing::square(50, 0), testing::add_material(s, metal));
  // Facing the plane, below it: what the plane reflects.
  testing::add_object(s, testing::square(50, 5, true), testing::add_material(s, testing::emitting(kEmission)));
  Image image;
  RayTracer(TraceOptions{}).render(s, image);
  return image;
}

Material gltf_metal(glm::vec3 base, float roughness) {
  Material m;
  m.model = ReflectionModel::gltf_pbr;
  m.ambient = glm::vec3(0);
  m.base_color = base;
  m.metallic = 1;
  m.roughness = roughness;
  return m;
}

void expect_near(const glm::vec3& got, const glm::vec3& want, const char* what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 2e-6f * std::max(1.0f, want[c])) << what << " channel " << c;
}

TEST(TraceMetalMirror, GltfMetalOfRoughnessZeroReflectsBaseColourAtNormalIncidence) {
  const glm::vec3 c(0.9f, 0.6f, 0.3f);
  const Image image = render_plane(gltf_metal(c, 0));
  expect_near(image.at(kSize / 2, kSize / 2), c * kEmission, "centre");
  // Pixel (0, 0)'s centre: view direction (x tan(30) , y tan(30), -1) with
  // x = y = 2 * 0.5 / 33 - 1; its cosine with the plane's normal.
  const double t = std::tan(30.0 * 3.14159265358979323846 / 180.0), x = 1.0 / kSize - 1.0;
  const double cos_i = 1.0 / std::sqrt(2 * x * x * t * t + 1);
  const double w = std::pow(1 - cos_i, 5);
  const glm::vec3 f(float(c.x + (1 - c.x) * w), float(c.y + (1 - c.y) * w), float(c.z + (1 - c.z) * w));
  expect_near(image.at(0, 0), f * kEmission, "corner");
  EXPECT_GT(f.z, c.z + 1e-4f);  // the corner is oblique enough to tell Schlick's rise
}

TEST(TraceMetalMirror, CookTorranceConductorOfRoughnessZeroReflectsItsNormalIncidenceFresnel) {
  Material m;
  m.model = ReflectionModel::cook_torrance;
  m.ambient = glm::vec3(0);
  m.k_d = 0;
  m.k_s = 1;
  m.roughness = 0;
  m.fresnel = FresnelModel::conductor;
  m.eta = {0.2f, 0.9f, 1.1f};
  m.kappa = {3.9f, 2.4f, 2.2f};
  glm::vec3 f0;
  for (int c = 0; c < 3; ++c) {
    const double n = m.eta[c], k = m.kappa[c];
    f0[c] = float(((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k));
  }
  // n = 0.2, k = 3.9: 15.85 / 16.65.
  EXPECT_NEAR(f0.x, 15.85 / 16.65, 1e-6);
  expect_near(render_plane(m).at(kSize / 2, kSize / 2), f0 * kEmission, "centre");
}

TEST(TraceMetalMirror, ARoughMetalIsNoMirror) {
  const Image image = render_plane(gltf_metal({0.9f, 0.6f, 0.3f}, 0.3f));
  EXPECT_EQ(image.at(kSize / 2, kSize / 2), glm::vec3(0));
}

}  // namespace
}  // namespace valgus
