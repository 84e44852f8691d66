#pragma once
// Geometry for the ray tracer's analytic tests, built here rather than read
// from the examples, so that each test knows its exact shapes.
#include <valgus/scene.h>

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace valgus::testing {

// A UV sphere of unit radius: `rings` latitude bands and 2 * rings
// longitude segments, counter-clockwise seen from outside, exact normals.
inline Mesh uv_sphere(int rings) {
  Mesh m;
  const int segments = 2 * rings;
  const double pi = glm::pi<double>();
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) {
      const double theta = pi * i / rings, phi = 2 * pi * j / segments;
      const glm::vec3 p(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                        float(-std::sin(theta) * std::sin(phi)));
      m.positions.push_back(p);
      m.normals.push_back(glm::normalize(p));
    }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (segments + 1) + j); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      if (i > 0) m.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
      if (i < rings - 1) m.triangles.push_back({at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)});
    }
  return m;
}

// The axis-aligned box [lo, hi], faces counter-clockwise from outside.
inline Mesh box(glm::vec3 lo, glm::vec3 hi) {
  Mesh m;
  const glm::vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& axis : n) {
    // Two tangents with t x b = axis.
    const glm::vec3 t = std::abs(axis.x) > 0 ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 b = glm::cross(axis, t);
    const glm::vec3 c = 0.5f * (lo + hi), h = 0.5f * (hi - lo);
    const auto corner = [&](float s, float u) { return c + h * (axis + s * t + u * b); };
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (glm::vec2 q : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
      m.positions.push_back(corner(q.x, q.y));
      m.normals.push_back(axis);
    }
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
  }
  return m;
}

// The square [-h, h]^2 in the plane z, counter-clockwise seen from +z
// (its normal +z), or from -z when facing_down.
inline Mesh square(float h, float z, bool facing_down = false) {
  Mesh m;
  m.positions = {{-h, -h, z}, {h, -h, z}, {h, h, z}, {-h, h, z}};
  m.normals.assign(4, {0, 0, facing_down ? -1.0f : 1.0f});
  m.triangles = facing_down ? std::vector<glm::uvec3>{{0, 2, 1}, {0, 3, 2}} : std::vector<glm::uvec3>{{0, 1, 2}, {0, 2, 3}};
  return m;
}

inline std::uint32_t add_object(Scene& s, Mesh mesh, std::uint32_t material, const glm::mat4& model = glm::mat4(1)) {
  s.meshes.push_back(std::move(mesh));
  Object o;
  o.mesh = static_cast<std::uint32_t>(s.meshes.size() - 1);
  o.material = material;
  o.shading = ShadingMode::phong;
  o.model = model;
  s.objects.push_back(o);
  return static_cast<std::uint32_t>(s.objects.size() - 1);
}

inline std::uint32_t add_material(Scene& s, const Material& m) {
  s.materials.push_back(m);
  return static_cast<std::uint32_t>(s.materials.size() - 1);
}

// Nothing but emission E (and whatever the global terms add).
inline Material emitting(glm::vec3 e) {
  Material m;
  m.ambient = m.diffuse = m.specular = glm::vec3(0);
  m.emission = e;
  return m;
}

}  // namespace valgus::testing
