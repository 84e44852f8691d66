// A sphere under one directional light, rendered with each microfacet model:
// chosen pixels against the model's BRDF evaluated by hand in double for
// that pixel's exact sphere normal (ray through the pixel centre). The mesh
// is fine enough (192 x 96 quads) that Phong shading's interpolated normal is
// the sphere's to about 1e-4, far below the tolerance.
#include "raster/sphere_scene.h"

#include <valgus/render.h>
#include <valgus/scene.h>

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <optional>

namespace valgus {
namespace {

using namespace testing;
using Brdf = std::function<dvec3(const dvec3& n, const dvec3& l, const dvec3& v)>;
constexpr int kSize = kSphereImage;
const dvec3 kEye = kSphereEye, kLightDirection = kSphereLightDirection, kLightColor = kSphereLightColor;

void expect_pixels(const Material& m, const Brdf& f) {
  const Image image = render(sphere_scene(m), {1});
  int checked = 0;
  for (int y = 8; y < kSize; y += 11)
    for (int x = 8; x < kSize; x += 11) {
      const auto p = sphere_hit(x, y);
      // Pixels whose centre hits the sphere well inside its outline, where
      // the tessellated silhouette cannot differ.
      if (!p || glm::dot(*p, glm::normalize(kEye - *p)) < 0.3) continue;
      const dvec3 n = *p, v = glm::normalize(kEye - *p), l = -kLightDirection;
      const double n_dot_l = glm::dot(n, l);
      const dvec3 want = n_dot_l > 0 ? kLightColor * n_dot_l * f(n, l, v) : dvec3(0);
      const glm::vec3 got = image.at(x, y);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], want[c], 0.01 * want[c] + 2e-4) << "pixel " << x << "," << y << " channel " << c;
      ++checked;
    }
  EXPECT_GT(checked, 20);
}

TEST(MicrofacetSphere, CookTorrance1982) {
  Material m;
  m.model = ReflectionModel::cook_torrance_1982;
  m.ambient = glm::vec3(0);
  m.diffuse = {0.7f, 0.4f, 0.2f};
  m.k_d = 0.6f, m.k_s = 0.4f, m.slope = 0.35f;
  m.f0 = glm::vec3(0.5f, 0.5f, 0.5f);
  expect_pixels(m, [&](const dvec3& n, const dvec3& l, const dvec3& v) {
    const dvec3 h = glm::normalize(l + v);
    const double nh = glm::dot(n, h), nv = glm::dot(n, v), nl = glm::dot(n, l), vh = glm::dot(v, h);
    const double tan2 = (1 - nh * nh) / (nh * nh), m2 = 0.35 * 0.35;
    const double D = std::exp(-tan2 / m2) / (m2 * nh * nh * nh * nh);
    const double G = std::min({1.0, 2 * nh * nv / vh, 2 * nh * nl / vh});
    const double rho_s = schlick(0.5, vh) / kPi * D * G / (nl * nv);
    return 0.6 * dvec3(0.7, 0.4, 0.2) / kPi + dvec3(0.4 * rho_s);
  });
}

TEST(MicrofacetSphere, CookTorranceGgxConductor) {
  Material m;
  m.model = ReflectionModel::cook_torrance;
  m.ambient = glm::vec3(0);
  m.diffuse = {0.2f, 0.3f, 0.4f};
  m.k_d = 0.25f, m.k_s = 1;
  m.roughness = 0.6f;
  m.fresnel = FresnelModel::conductor;
  m.eta = {0.2f, 0.9f, 1.1f}, m.kappa = {3.9f, 2.4f, 2.2f};
  expect_pixels(m, [&](const dvec3& n, const dvec3& l, const dvec3& v) {
    const dvec3 h = glm::normalize(l + v);
    const double nh = glm::dot(n, h), nv = glm::dot(n, v), nl = glm::dot(n, l), vh = glm::dot(v, h);
    const double a = 0.36;
    const double eta[3] = {0.2, 0.9, 1.1}, kappa[3] = {3.9, 2.4, 2.2};
    dvec3 F;
    for (int c = 0; c < 3; ++c) {
      // The exact conductor Fresnel, complex arithmetic by hand.
      const std::complex<double> e(eta[c], kappa[c]);
      const std::complex<double> ct = std::sqrt(1.0 - (1 - vh * vh) / (e * e));
      const auto rs = (vh - e * ct) / (vh + e * ct), rp = (e * vh - ct) / (e * vh + ct);
      F[c] = 0.5 * (std::norm(rs) + std::norm(rp));
    }
    return 0.25 * dvec3(0.2, 0.3, 0.4) / kPi + F * (ggx_d(nh, a) * ggx_g2(nl, nv, a) / (4 * nl * nv));
  });
}

TEST(MicrofacetSphere, GltfPbr) {
  for (float metallic : {0.0f, 0.3f, 1.0f}) {
    SCOPED_TRACE(metallic);
    Material m;
    m.model = ReflectionModel::gltf_pbr;
    m.ambient = glm::vec3(0);
    m.base_color = {0.9f, 0.5f, 0.2f};
    m.metallic = metallic;
    m.roughness = 0.45f;
    expect_pixels(m, [&](const dvec3& n, const dvec3& l, const dvec3& v) {
      return gltf_pbr_brdf(dvec3(0.9, 0.5, 0.2), metallic, 0.45, n, l, v);
    });
  }
}

// Every microfacet model in every shading mode under every light type and
// both light conventions: finite, non-negative, lit where the light falls.
TEST(MicrofacetSphere, EveryModelModeAndLight) {
  for (auto model : {ReflectionModel::cook_torrance_1982, ReflectionModel::cook_torrance, ReflectionModel::gltf_pbr})
    for (auto mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong})
      for (auto type : {LightType::directional, LightType::point, LightType::spot})
        for (auto falloff : {LightFalloff::lecture, LightFalloff::gltf}) {
          Material m;
          m.model = model;
          m.k_d = 0.5f, m.k_s = 0.5f;
          m.ambient = glm::vec3(0);
          Scene s = sphere_scene(m, mode);
          s.meshes[0] = uv_sphere(48, 24);
          Light& l = s.lights[0];
          l.type = type;
          l.falloff = falloff;
          l.position = {0, 0, 2.5f};
          l.direction = {0, 0, -1};
          l.cutoff_deg = 30, l.inner_cone_deg = 20, l.range = 10;
          const Image image = render(s, {1});
          const glm::vec3 centre = image.at(kSize / 2, kSize / 2);
          for (int c = 0; c < 3; ++c) EXPECT_GT(centre[c], 0.01f) << int(model) << int(mode) << int(type);
          for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
              const glm::vec3 px = image.at(x, y);
              ASSERT_TRUE(std::isfinite(px.x + px.y + px.z) && px.x >= 0 && px.y >= 0 && px.z >= 0)
                  << int(model) << int(mode) << int(type) << " at " << x << "," << y;
            }
        }
}

}  // namespace
}  // namespace valgus
