// A sphere under one directional light, rendered with each microfacet model:
// chosen pixels against the model's BRDF evaluated by hand in double for
// that pixel's exact sphere normal (ray through the pixel centre). The mesh
// is fine enough (192 x 96 quads) that Phong shading's interpolated normal is
// the sphere's to about 1e-4, far below the tolerance.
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

constexpr double kPi = std::numbers::pi;
using dvec3 = glm::dvec3;

Mesh uv_sphere(int slices, int stacks) {
  Mesh m;
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i <= slices; ++i) {
      const double theta = kPi * j / stacks, phi = 2 * kPi * i / slices;
      const glm::vec3 p(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                        float(-std::sin(theta) * std::sin(phi)));
      m.positions.push_back(p);
      m.normals.push_back(p);
    }
  const auto at = [&](int i, int j) { return std::uint32_t(j * (slices + 1) + i); };
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      m.triangles.emplace_back(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  return m;
}

constexpr int kSize = 96;
const dvec3 kEye(0, 0, 3);
const dvec3 kLightDirection = glm::normalize(dvec3(-1, -1, -1.5));  // travelling
const dvec3 kLightColor(2.0, 1.5, 1.0);

Scene sphere_scene(const Material& m, ShadingMode mode = ShadingMode::phong) {
  Scene s;
  s.width = s.height = kSize;
  s.camera.eye = glm::vec3(kEye);
  s.camera.fov_y_deg = 45;
  s.camera.near = 1;
  s.camera.far = 10;
  Light l;
  l.type = LightType::directional;
  l.direction = glm::vec3(kLightDirection);
  l.color = glm::vec3(kLightColor);
  s.lights.push_back(l);
  s.materials.push_back(m);
  s.meshes.push_back(uv_sphere(192, 96));
  Object o;
  o.shading = mode;
  s.objects.push_back(o);
  return s;
}

// Where the ray through pixel (x, y)'s centre meets the unit sphere.
std::optional<dvec3> sphere_hit(int x, int y) {
  const double t = std::tan(45.0 / 2 * kPi / 180);
  const dvec3 d = glm::normalize(dvec3((2 * (x + 0.5) / kSize - 1) * t, (1 - 2 * (y + 0.5) / kSize) * t, -1));
  const double b = glm::dot(kEye, d), c = glm::dot(kEye, kEye) - 1, disc = b * b - c;
  if (disc < 0) return std::nullopt;
  return kEye + (-b - std::sqrt(disc)) * d;
}

using Brdf = std::function<dvec3(const dvec3& n, const dvec3& l, const dvec3& v)>;

double schlick(double f0, double c) { return f0 + (1 - f0) * std::pow(1 - c, 5); }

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

double ggx_d(double nh, double a) {
  const double t = nh * nh * (a * a - 1) + 1;
  return a * a / (kPi * t * t);
}

double ggx_g2(double nl, double nv, double a) {
  const auto lambda = [a](double c) { return 0.5 * (std::sqrt(1 + a * a * (1 - c * c) / (c * c)) - 1); };
  return 1 / (1 + lambda(nl) + lambda(nv));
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
      const dvec3 h = glm::normalize(l + v), base(0.9, 0.5, 0.2);
      const double nh = glm::dot(n, h), nv = glm::dot(n, v), nl = glm::dot(n, l), vh = glm::dot(v, h);
      const double a = 0.45 * 0.45;
      const double spec = ggx_d(nh, a) * ggx_g2(nl, nv, a) / (4 * nl * nv);
      const dvec3 metal = spec * (base + (1.0 - base) * std::pow(1 - vh, 5));
      const dvec3 dielectric = glm::mix(base / kPi, dvec3(spec), schlick(0.04, vh));
      return glm::mix(dielectric, metal, double(metallic));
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
