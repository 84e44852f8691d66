// The SIMD batch must give what the scalar formula gives, point for point,
// over random points, normals and all three light types (the scalar version
// is checked against hand calculation in reflection_test.cpp).
#include "shading/batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace valgus::shading {
namespace {

void compare(ReflectionModel model, float shininess, LightFalloff falloff = LightFalloff::lecture) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1, 1);
  const std::size_t n = 1000, cap = round_up_to_batch(n);
  std::vector<float> px(cap), py(cap), pz(cap), nx(cap), ny(cap), nz(cap), r(cap), g(cap), b(cap);
  for (std::size_t i = 0; i < cap; ++i) {
    px[i] = u(rng);
    py[i] = u(rng);
    pz[i] = u(rng) * 0.2f;
    glm::vec3 normal = glm::normalize(glm::vec3(u(rng), u(rng), 1.5f + u(rng)));
    nx[i] = normal.x;
    ny[i] = normal.y;
    nz[i] = normal.z;
  }
  Light dir;
  dir.direction = {0.3f, -0.4f, -1};
  dir.color = {0.5f, 0.6f, 0.7f};
  Light point;
  point.type = LightType::point;
  point.position = {0.5f, 0.5f, 1};
  point.attenuation = {0.5f, 0.3f, 0.2f};
  Light spot;
  spot.type = LightType::spot;
  spot.position = {-0.3f, 0.2f, 1.5f};
  spot.direction = {0.1f, 0, -1};
  spot.exponent = 7;
  spot.cutoff_deg = 30;
  point.falloff = spot.falloff = falloff;
  point.range = 1.5f;  // read by the gltf falloff only
  spot.inner_cone_deg = 15;
  const auto lights = prepare(std::vector<Light>{dir, point, spot});
  const SurfaceTerms s{{0.05f, 0.04f, 0.03f}, {0.7f, 0.5f, 0.3f}, {0.4f, 0.4f, 0.4f}, shininess};
  const glm::vec3 eye(0.1f, -0.2f, 2);
  illuminate_batch(model, s, lights, eye,
                   {px.data(), py.data(), pz.data(), nx.data(), ny.data(), nz.data(), r.data(), g.data(), b.data(), n});
  // The two compute cos_spec in different orders (and, depending on the
  // build's flags, with or without fused multiply-adds), so their bases may
  // differ by an ulp or two; x^e turns a relative difference d of the base
  // into e d. Hence 2 ulp (2 * 2^-24 relative) times the exponent, on top of
  // the 2e-6 that the diffuse term, the attenuation and the spot's
  // exponent 7 leave.
  const float tolerance = 2e-6f + 2 * shininess * 0x1p-24f;
  int lit_by_spot = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 p(px[i], py[i], pz[i]), normal(nx[i], ny[i], nz[i]);
    const glm::vec3 want = illuminate(model, s, lights, p, normal, glm::normalize(eye - p));
    EXPECT_NEAR(r[i], want.x, tolerance * (1 + want.x)) << i;
    EXPECT_NEAR(g[i], want.y, tolerance * (1 + want.y)) << i;
    EXPECT_NEAR(b[i], want.z, tolerance * (1 + want.z)) << i;
    lit_by_spot += incidence(lights[2], p).scale > 0;
  }
  EXPECT_GT(lit_by_spot, 50);  // the cone edge is inside the sample
}

TEST(ShadingBatch, PhongMatchesScalar) { compare(ReflectionModel::phong, 32); }
// Whole exponents are raised by products (whole_power.h), others by exp(e log x).
// (compare()'s tolerance grows with the exponent, as the ulp by which the two
// compute cos_spec does; the closed-form test below checks the products
// themselves up to e = 1024.)
TEST(ShadingBatch, WholeShininessMatchesScalar) {
  compare(ReflectionModel::phong, 40);
  compare(ReflectionModel::blinn_phong, 128);
}

// The specular term alone, cos^e against the closed form: a directional
// light along the normal (0, 0, 1) reflects into r = n, so Phong's cos_spec
// is n.v, v from the point (x, 0, 0) to the eye (0, 0, 1): 1 / sqrt(1 + x^2).
// With k_s = L = 1 and no ambient or diffuse term the colour is cos^e.
TEST(ShadingBatch, SpecularPowerIsTheClosedForm) {
  const std::vector<double> cosines = {1.0, 0.9999, 0.999, 0.99, 0.9, 0.7, 0.5, 0.2, 0.1, 0.01};
  Light light;
  light.direction = {0, 0, -1};
  light.color = {1, 1, 1};
  const auto lights = prepare(std::vector<Light>{light});
  for (const float e : {1.0f, 2.0f, 3.0f, 5.0f, 40.0f, 128.0f, 1000.0f, 1024.0f, 1025.0f, 40.5f}) {
    const std::size_t cap = round_up_to_batch(cosines.size());
    std::vector<float> px(cap, 0), py(cap, 0), pz(cap, 0), nx(cap, 0), ny(cap, 0), nz(cap, 1), r(cap), g(cap), b(cap);
    for (std::size_t i = 0; i < cosines.size(); ++i)
      px[i] = static_cast<float>(std::sqrt(1 / (cosines[i] * cosines[i]) - 1));
    const SurfaceTerms s{{0, 0, 0}, {0, 0, 0}, {1, 1, 1}, e};
    illuminate_batch(ReflectionModel::phong, s, lights, {0, 0, 1},
                     {px.data(), py.data(), pz.data(), nx.data(), ny.data(), nz.data(), r.data(), g.data(), b.data(),
                      cosines.size()});
    for (std::size_t i = 0; i < cosines.size(); ++i) {
      const double x = px[i], c = 1 / std::sqrt(1 + x * x);  // of the float point
      const double want = std::pow(c, double(e));
      // The float v is within an ulp or two, which e amplifies; powers
      // under 1e-30 may come out as 0.
      const double tolerance = (e + 8) * 4e-7 * want + 1e-30;
      EXPECT_NEAR(r[i], want, tolerance) << "e " << e << " cos " << c;
      EXPECT_EQ(r[i], g[i]);
    }
  }
}
TEST(ShadingBatch, BlinnPhongMatchesScalar) { compare(ReflectionModel::blinn_phong, 12.5f); }
TEST(ShadingBatch, ShininessZeroIsOne) { compare(ReflectionModel::phong, 0); }
TEST(ShadingBatch, GltfLightsMatchScalar) {
  compare(ReflectionModel::phong, 32, LightFalloff::gltf);
  compare(ReflectionModel::blinn_phong, 12.5f, LightFalloff::gltf);
}

}  // namespace
}  // namespace valgus::shading
