#pragma once
// A unit sphere at the origin seen from (0, 0, 3) under one directional
// light, and the hand-written formulas the sphere tests compare pixels with:
// the exact sphere point behind a pixel centre (ray cast in double) and the
// glTF 2.0 Appendix B BRDF evaluated in double.
#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <cmath>
#include <numbers>
#include <optional>

namespace valgus::testing {

inline constexpr double kPi = std::numbers::pi;
using dvec3 = glm::dvec3;

// slices x stacks quads; theta from +y down, phi about y. TEXCOORD_0 is
// (u, v) = (phi / 2 pi, theta / pi): u once around, v from the top pole.
inline Mesh uv_sphere(int slices, int stacks) {
  Mesh m;
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i <= slices; ++i) {
      const double theta = kPi * j / stacks, phi = 2 * kPi * i / slices;
      const glm::vec3 p(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                        float(-std::sin(theta) * std::sin(phi)));
      m.positions.push_back(p);
      m.normals.push_back(p);
      m.uv0.emplace_back(float(double(i) / slices), float(double(j) / stacks));
    }
  const auto at = [&](int i, int j) { return std::uint32_t(j * (slices + 1) + i); };
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      m.triangles.emplace_back(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  return m;
}

inline constexpr int kSphereImage = 96;
inline const dvec3 kSphereEye(0, 0, 3);
inline const dvec3 kSphereLightDirection = glm::normalize(dvec3(-1, -1, -1.5));  // travelling
inline const dvec3 kSphereLightColor(2.0, 1.5, 1.0);

inline Scene sphere_scene(const Material& m, ShadingMode mode = ShadingMode::phong) {
  Scene s;
  s.width = s.height = kSphereImage;
  s.camera.eye = glm::vec3(kSphereEye);
  s.camera.fov_y_deg = 45;
  s.camera.near = 1;
  s.camera.far = 10;
  Light l;
  l.type = LightType::directional;
  l.direction = glm::vec3(kSphereLightDirection);
  l.color = glm::vec3(kSphereLightColor);
  s.lights.push_back(l);
  s.materials.push_back(m);
  s.meshes.push_back(uv_sphere(192, 96));
  Object o;
  o.shading = mode;
  s.objects.push_back(o);
  return s;
}

// Where the ray through pixel (x, y)'s centre meets the unit sphere.
inline std::optional<dvec3> sphere_hit(int x, int y) {
  const double t = std::tan(45.0 / 2 * kPi / 180);
  const dvec3 d = glm::normalize(
      dvec3((2 * (x + 0.5) / kSphereImage - 1) * t, (1 - 2 * (y + 0.5) / kSphereImage) * t, -1));
  const double b = glm::dot(kSphereEye, d), c = glm::dot(kSphereEye, kSphereEye) - 1, disc = b * b - c;
  if (disc < 0) return std::nullopt;
  return kSphereEye + (-b - std::sqrt(disc)) * d;
}

inline double schlick(double f0, double c) { return f0 + (1 - f0) * std::pow(1 - c, 5); }

inline double ggx_d(double nh, double a) {
  const double t = nh * nh * (a * a - 1) + 1;
  return a * a / (kPi * t * t);
}

inline double ggx_g2(double nl, double nv, double a) {
  const auto lambda = [a](double c) { return 0.5 * (std::sqrt(1 + a * a * (1 - c * c) / (c * c)) - 1); };
  return 1 / (1 + lambda(nl) + lambda(nv));
}

// glTF 2.0 Appendix B, metallic-roughness, in double: GGX D, height-correlated
// Smith G, Schlick F with F0 = 0.04 (dielectric) or the base colour (metal).
inline dvec3 gltf_pbr_brdf(const dvec3& base, double metallic, double roughness, const dvec3& n, const dvec3& l,
                           const dvec3& v) {
  const dvec3 h = glm::normalize(l + v);
  const double nh = glm::dot(n, h), nv = glm::dot(n, v), nl = glm::dot(n, l), vh = glm::dot(v, h);
  const double a = roughness * roughness;
  const double spec = ggx_d(nh, a) * ggx_g2(nl, nv, a) / (4 * nl * nv);
  const dvec3 metal = spec * (base + (1.0 - base) * std::pow(1 - vh, 5));
  const dvec3 dielectric = glm::mix(base / kPi, dvec3(spec), schlick(0.04, vh));
  return glm::mix(dielectric, metal, metallic);
}

}  // namespace valgus::testing
