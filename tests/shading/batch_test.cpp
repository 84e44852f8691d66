// The SIMD batch must give what the scalar formula gives, point for point,
// over random points, normals and all three light types (the scalar version
// is checked against hand calculation in reflection_test.cpp).
#include "shading/batch.h"

#include <gtest/gtest.h>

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
  int lit_by_spot = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 p(px[i], py[i], pz[i]), normal(nx[i], ny[i], nz[i]);
    const glm::vec3 want = illuminate(model, s, lights, p, normal, glm::normalize(eye - p));
    EXPECT_NEAR(r[i], want.x, 2e-6f * (1 + want.x)) << i;
    EXPECT_NEAR(g[i], want.y, 2e-6f * (1 + want.y)) << i;
    EXPECT_NEAR(b[i], want.z, 2e-6f * (1 + want.z)) << i;
    lit_by_spot += incidence(lights[2], p).scale > 0;
  }
  EXPECT_GT(lit_by_spot, 50);  // the cone edge is inside the sample
}

TEST(ShadingBatch, PhongMatchesScalar) { compare(ReflectionModel::phong, 32); }
TEST(ShadingBatch, BlinnPhongMatchesScalar) { compare(ReflectionModel::blinn_phong, 12.5f); }
TEST(ShadingBatch, ShininessZeroIsOne) { compare(ReflectionModel::phong, 0); }
TEST(ShadingBatch, GltfLightsMatchScalar) {
  compare(ReflectionModel::phong, 32, LightFalloff::gltf);
  compare(ReflectionModel::blinn_phong, 12.5f, LightFalloff::gltf);
}

}  // namespace
}  // namespace valgus::shading
