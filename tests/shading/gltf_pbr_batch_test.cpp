// The SIMD gltf-pbr kernel (gltf_pbr_lanes-inl.h, batch_kernel.h), every
// instruction-set copy the CPU runs, against
//  - glTF 2.0 Appendix B evaluated in double precision from the same inputs
//    (tests/raster/sphere_scene.h: GGX D, Smith G2 from Lambda, Schlick),
//    with the lights' falloffs written out here from KHR_lights_punctual and
//    the lecture;
//  - the scalar illuminate<gltf_pbr> (reflection.h), also where the double
//    reference does not apply (normals turned away from the eye);
//  - values worked out by hand for three configurations.
//
// Tolerance: the kernel works in float, so each of its inputs to the BRDF
// (n.l, n.v, n.h, the distance, the cone cosine) carries a few ulp of
// rounding; the output's error is that times the output's condition number
// with respect to each input (first-order error propagation). Per light term
// T = visible f_att spot L (n.l) f and its specular part S = visible f_att
// spot |L| (n.l) D V, the error budget is
//   c u (T (1 + 4 / (n.l) + 4 / (n.v) + 32 / window + 16 cone_scale / t + 8 e) + S kappa_D)
// with u = 2^-24 and c = 16 (each input within 16 ulp), where
//   kappa_D = 4 (n.h)^2 (1 - alpha^2) / t_D,  t_D = 1 - (n.h)^2 (1 - alpha^2)
// is the condition number of GGX D with respect to n.h: near the peak of a
// smooth surface (roughness 0.05, alpha^2 = 6.25e-6) it is ~6e5, i.e. the
// float formula itself, scalar or SIMD, is only good to a few per cent
// there; elsewhere the budget is ~1e-6 relative. The other terms are the
// condition numbers of n.l (T ~ n.l), of V in n.v, of the range window
// 1 - (d / range)^4, of the cone's t^2 and of the lecture spot's cos^e.
#include "raster/sphere_scene.h"
#include "shading/batch.h"
#include "shading/batch_copies.h"
#include "shading/simd_level.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace valgus::shading {
namespace {

using testing::dvec3;
constexpr double kU = 1.0 / (1 << 24);
constexpr double kUlps = 16;

struct Copy {
  const char* name;
  BatchCopy run;
};

std::vector<Copy> copies() {
  std::vector<Copy> c{{"baseline", illuminate_batch_baseline}};
  if (simd_level() >= SimdLevel::avx2) c.push_back({"avx2", illuminate_batch_avx2});
  if (simd_level() >= SimdLevel::avx512) c.push_back({"avx512", illuminate_batch_avx512});
  return c;
}

// One point's material as the glTF file gives it.
struct PbrMaterial {
  dvec3 base_color;
  double metallic, roughness;
  dvec3 constant;  // k_a A + E
};

struct Expected {
  dvec3 I;         // valid when n.v > 0
  dvec3 budget;    // error budget of a float evaluation (see the top)
  bool valid;
};

// What a light delivers at p, in double: the direction, f_att * spot and
// the condition terms of the falloff.
struct DoubleIncidence {
  dvec3 l;
  double scale, condition;
};

DoubleIncidence double_incidence(const Light& light, const dvec3& p) {
  if (light.type == LightType::directional) return {-glm::normalize(dvec3(light.direction)), 1, 0};
  const dvec3 offset = dvec3(light.position) - p;
  const double d = glm::length(offset);
  if (d == 0) return {dvec3(0), 0, 0};
  const dvec3 l = offset / d;
  const dvec3 s = glm::normalize(dvec3(light.direction));
  const double cos_angle = -glm::dot(l, s);
  const double cos_outer = std::cos(light.cutoff_deg * testing::kPi / 180);
  DoubleIncidence in{l, 1, 0};
  if (light.falloff == LightFalloff::gltf) {
    // KHR_lights_punctual: inverse square with the range window, smooth cone.
    const double window =
        light.range > 0 ? std::clamp(1 - std::pow(d / light.range, 4), 0.0, 1.0) : 1.0;
    in.scale = window / (d * d);
    if (window > 0) in.condition += 32 / window;
    if (light.type == LightType::spot) {
      const double cos_inner = std::cos(light.inner_cone_deg * testing::kPi / 180);
      const double cone_scale = 1 / std::max(0.001, cos_inner - cos_outer);
      const double t = std::clamp((cos_angle - cos_outer) * cone_scale, 0.0, 1.0);
      in.scale *= t * t;
      if (t > 0) in.condition += 16 * cone_scale / t;
    }
    return in;
  }
  // The lecture: f_att = min(1 / (c0 + c1 d + c2 d^2), 1), spot cos^e inside the cutoff.
  const dvec3 c(light.attenuation);
  in.scale = std::min(1.0, 1 / (c.x + c.y * d + c.z * d * d));
  if (light.type == LightType::spot) {
    in.scale *= cos_angle >= cos_outer ? std::pow(cos_angle, light.exponent) : 0.0;
    in.condition += 8 * light.exponent;
  }
  return in;
}

Expected expected(const PbrMaterial& m, const std::vector<Light>& lights, const std::vector<double>& visible,
                  const dvec3& p, const dvec3& n, const dvec3& eye) {
  const dvec3 v = glm::normalize(eye - p);
  const double n_dot_v = glm::dot(n, v);
  Expected e{m.constant, 4 * kU * glm::abs(m.constant), n_dot_v > 0};
  const double alpha = m.roughness * m.roughness, a2 = alpha * alpha;
  for (std::size_t k = 0; k < lights.size(); ++k) {
    const DoubleIncidence in = double_incidence(lights[k], p);
    const double n_dot_l = glm::dot(n, in.l);
    if (!(in.scale > 0 && n_dot_l > 0) || visible[k] == 0) continue;
    const dvec3 L(lights[k].color);
    const double weight = visible[k] * in.scale * n_dot_l;
    const dvec3 h = glm::normalize(in.l + v);
    const double n_dot_h = std::clamp(glm::dot(n, h), 0.0, 1.0), t_d = 1 - n_dot_h * n_dot_h * (1 - a2);
    double kappa_d = 0, specular = 0;
    if (alpha > 0 && t_d > 0) {
      kappa_d = 4 * n_dot_h * n_dot_h * (1 - a2) / t_d;
      specular = testing::ggx_d(n_dot_h, alpha) * (n_dot_v > 0 ? testing::ggx_g2(n_dot_l, n_dot_v, alpha) /
                                                                      (4 * n_dot_l * n_dot_v)
                                                                : 0.5 / (n_dot_l * alpha));
    }
    dvec3 T(0);
    if (e.valid) {
      T = weight * L * testing::gltf_pbr_brdf(m.base_color, m.metallic, m.roughness, n, in.l, v);
      e.I += T;
    } else {
      T = weight * L * (m.base_color / testing::kPi + specular);  // a bound on f for the budget
    }
    const double condition = 1 + 4 / n_dot_l + (n_dot_v > 0 ? 4 / n_dot_v : 0) + in.condition;
    e.budget += kUlps * kU * (T * condition + weight * glm::abs(L) * specular * kappa_d);
  }
  return e;
}

SurfaceTerms terms_of(const PbrMaterial& pm) {
  Material m;
  m.model = ReflectionModel::gltf_pbr;
  m.base_color = glm::vec3(pm.base_color);
  m.metallic = float(pm.metallic);
  m.roughness = float(pm.roughness);
  m.ambient = glm::vec3(0);
  m.emission = glm::vec3(pm.constant);
  return surface_terms(m, glm::vec3(0));
}

// The lights of every test: each type, both falloffs, a range and a cone
// that some of the points lie beyond and outside.
std::vector<Light> test_lights() {
  Light dir;
  dir.direction = glm::normalize(glm::vec3(-0.3f, -0.5f, -1));
  dir.color = {1.2f, 1.1f, 1.0f};
  Light point;
  point.type = LightType::point;
  point.falloff = LightFalloff::gltf;
  point.position = {0.8f, 0.6f, 1.0f};
  point.range = 1.6f;
  point.color = {3, 2.5f, 2};
  Light spot;
  spot.type = LightType::spot;
  spot.falloff = LightFalloff::gltf;
  spot.position = {-0.5f, 0.4f, 1.5f};
  spot.direction = glm::normalize(glm::vec3(0.3f, -0.2f, -1));
  spot.inner_cone_deg = 10;
  spot.cutoff_deg = 25;
  spot.color = {4, 4, 5};
  Light lecture_point;
  lecture_point.type = LightType::point;
  lecture_point.position = {0, -1, 1};
  lecture_point.attenuation = {0.5f, 0.3f, 0.2f};
  lecture_point.color = {0.5f, 0.4f, 0.3f};
  Light lecture_spot;
  lecture_spot.type = LightType::spot;
  lecture_spot.position = {0.5f, -0.5f, 2};
  lecture_spot.direction = {0, 0, -1};
  lecture_spot.exponent = 7;
  lecture_spot.cutoff_deg = 30;
  lecture_spot.color = {0.6f, 0.6f, 0.6f};
  return {dir, point, spot, lecture_point, lecture_spot};
}

const glm::vec3 kEye(0.1f, -0.2f, 4);

// Random points and normals that visit the hard cases: grazing views,
// normals at the directional light's half vector (GGX's peak), grazing
// light, normals turned away from the eye, a point at a light's position.
struct Points {
  std::vector<float> px, py, pz, nx, ny, nz;
  std::size_t count;
};

Points random_points(std::size_t count, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const auto unit = [&] {
    for (;;) {
      const dvec3 d(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1);
      if (const double len = glm::length(d); len > 0.1 && len <= 1) return d / len;
    }
  };
  const auto perpendicular = [&](const dvec3& a) { return glm::normalize(glm::cross(a, unit())); };
  const std::size_t cap = round_up_to_batch(count);
  Points pts{std::vector<float>(cap), std::vector<float>(cap), std::vector<float>(cap), std::vector<float>(cap),
             std::vector<float>(cap), std::vector<float>(cap), count};
  const dvec3 to_sun = -glm::normalize(dvec3(test_lights()[0].direction));
  for (std::size_t i = 0; i < cap; ++i) {
    dvec3 p(2 * u(rng) - 1, 2 * u(rng) - 1, 0.6 * u(rng) - 0.3);
    if (i % 97 == 5) p = dvec3(test_lights()[1].position);  // at the light: no direction, no light
    const dvec3 v = glm::normalize(dvec3(kEye) - p);
    const double kind = u(rng);
    dvec3 n;
    if (kind < 0.35) {  // any front-facing normal
      const double n_dot_v = u(rng);
      n = n_dot_v * v + std::sqrt(1 - n_dot_v * n_dot_v) * perpendicular(v);
    } else if (kind < 0.5) {  // grazing view
      const double n_dot_v = 1e-4 + 0.02 * u(rng);
      n = n_dot_v * v + std::sqrt(1 - n_dot_v * n_dot_v) * perpendicular(v);
    } else if (kind < 0.7) {  // near the half vector of the directional light
      n = glm::normalize(glm::normalize(to_sun + v) + 0.05 * u(rng) * unit());
    } else if (kind < 0.85) {  // grazing light (either side)
      const double s = 0.03 * u(rng) - 0.01;
      n = s * to_sun + std::sqrt(1 - s * s) * perpendicular(to_sun);
      if (glm::dot(n, v) <= 1e-4) n = glm::reflect(n, v);  // keep it facing the eye
    } else {  // turned away from the eye
      const double n_dot_v = -0.5 * u(rng);
      n = n_dot_v * v + std::sqrt(1 - n_dot_v * n_dot_v) * perpendicular(v);
    }
    pts.px[i] = float(p.x), pts.py[i] = float(p.y), pts.pz[i] = float(p.z);
    const glm::vec3 nf = glm::normalize(glm::vec3(n));
    pts.nx[i] = nf.x, pts.ny[i] = nf.y, pts.nz[i] = nf.z;
  }
  return pts;
}

// Light k at point i is scaled by visible[k * stride + i]: random, a fifth 0.
std::vector<float> random_visibility(std::size_t lights, std::size_t stride, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<float> v(lights * stride);
  for (float& x : v) x = u(rng) < 0.2f ? 0.0f : u(rng) < 0.3f ? 1.0f : u(rng);
  return v;
}

struct Tally {
  std::size_t against_double = 0, against_scalar = 0, beyond_range = 0, outside_cone = 0, near_peak = 0;
};

// Checks point i's colour from the kernel against the double reference (if
// n.v > 0) and against the scalar illuminate<gltf_pbr>.
void check_point(const std::string& what, const Points& pts, std::size_t i, const glm::vec3& got,
                 const PbrMaterial& m, const SurfaceTerms& s, const std::vector<Light>& lights,
                 const std::vector<PreparedLight>& prepared, const std::vector<float>* visible, std::size_t stride,
                 Tally& tally) {
  const glm::vec3 pf(pts.px[i], pts.py[i], pts.pz[i]), nf(pts.nx[i], pts.ny[i], pts.nz[i]);
  std::vector<double> seen(lights.size(), 1.0);
  if (visible)
    for (std::size_t k = 0; k < lights.size(); ++k) seen[k] = (*visible)[k * stride + i];
  const Expected e = expected(m, lights, seen, dvec3(pf), dvec3(nf), dvec3(kEye));
  const auto scalar_visibility = [&](std::size_t k, const Incidence&) { return float(seen[k]); };
  const glm::vec3 scalar =
      illuminate<ReflectionModel::gltf_pbr>(s, prepared, pf, nf, glm::normalize(kEye - pf), scalar_visibility);
  for (int c = 0; c < 3; ++c) {
    ASSERT_TRUE(std::isfinite(got[c])) << what << " point " << i;
    const double budget = e.budget[c] + 1e-12;
    if (e.valid) {
      const double error = std::abs(got[c] - e.I[c]);
      EXPECT_LE(error, budget) << what << " point " << i << " channel " << c << ": " << got[c] << " vs " << e.I[c];
    }
    // Both float evaluations are within the budget of the exact value.
    EXPECT_LE(std::abs(got[c] - scalar[c]), 2 * budget)
        << what << " point " << i << " channel " << c << ": " << got[c] << " vs scalar " << scalar[c];
  }
  tally.against_double += e.valid;
  ++tally.against_scalar;
  const dvec3 p(pf);
  tally.beyond_range += glm::length(dvec3(lights[1].position) - p) > lights[1].range;
  tally.outside_cone += double_incidence(lights[2], p).scale == 0;
  const dvec3 v = glm::normalize(dvec3(kEye) - p), h = glm::normalize(double_incidence(lights[0], p).l + v);
  tally.near_peak += glm::dot(dvec3(nf), h) > 0.9999;
}

void expect_visited_every_case(const Tally& t, std::size_t count) {
  EXPECT_GT(t.against_double, count / 2);
  EXPECT_GT(t.beyond_range, count / 10);
  EXPECT_GT(t.outside_cone, count / 10);
  EXPECT_GT(t.near_peak, count / 50);
}

// One material for the whole batch (SurfaceTerms), at the corners of the
// parameter square and inside it, with and without shadows.
TEST(GltfPbrBatch, BatchMaterialMatchesDoubleAndScalar) {
  std::mt19937 rng(10);
  const std::vector<Light> lights = test_lights();
  const std::vector<PreparedLight> prepared = prepare(lights);
  const Points pts = random_points(2000, rng);
  const std::size_t cap = round_up_to_batch(pts.count);
  const std::vector<float> visible = random_visibility(lights.size(), cap, rng);
  for (const Copy& copy : copies())
    for (const double roughness : {0.0, 0.05, 0.5, 1.0})
      for (const double metallic : {0.0, 0.3, 1.0})
        for (const bool shadows : {false, true}) {
          const PbrMaterial m{{0.9, 0.6, 0.2}, metallic, roughness, {0.02, 0.01, 0.03}};
          const SurfaceTerms s = terms_of(m);
          std::vector<float> r(cap), g(cap), b(cap);
          PointBatch batch{pts.px.data(), pts.py.data(), pts.pz.data(), pts.nx.data(), pts.ny.data(),
                           pts.nz.data(), r.data(),      g.data(),      b.data(),      pts.count};
          if (shadows) batch.visible = visible.data(), batch.visible_stride = cap;
          copy.run(ReflectionModel::gltf_pbr, s, prepared, kEye, batch);
          const std::string what = std::string(copy.name) + " roughness " + std::to_string(roughness) +
                                   " metallic " + std::to_string(metallic) + (shadows ? " shadowed" : "");
          Tally tally;
          for (std::size_t i = 0; i < pts.count; ++i)
            check_point(what, pts, i, {r[i], g[i], b[i]}, m, s, lights, prepared, shadows ? &visible : nullptr,
                        cap, tally);
          expect_visited_every_case(tally, pts.count);
          if (::testing::Test::HasFailure()) return;  // one report, not thousands
        }
}

// Each point its own material (GltfPointMaterial), as textured pixels feed
// it: random base colour, metallic and roughness, corners included.
TEST(GltfPbrBatch, PerPointMaterialMatchesDoubleAndScalar) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const std::vector<Light> lights = test_lights();
  const std::vector<PreparedLight> prepared = prepare(lights);
  constexpr int kCount = 1500;
  const Points pts = random_points(kCount, rng);
  const std::size_t cap = round_up_to_batch(kCount);
  const std::vector<float> visible = random_visibility(lights.size(), cap, rng);
  std::vector<PbrMaterial> materials(cap);
  auto arrays = std::make_unique<GltfPointArrays<kCount>>();
  const auto corner_or_random = [&] {
    const double x = u(rng);
    return x < 0.15 ? 0.0 : x < 0.3 ? 1.0 : u(rng);
  };
  for (std::size_t i = 0; i < cap; ++i) {
    materials[i] = {{u(rng), u(rng), u(rng)}, corner_or_random(), corner_or_random(), {0.1 * u(rng), 0.1 * u(rng), 0}};
    arrays->set(int(i), terms_of(materials[i]));
  }
  const GltfPointMaterial view = arrays->view();
  const PbrMaterial unused{{1, 0, 1}, 0.5, 0.5, {7, 7, 7}};  // the batch's own terms must not be read
  for (const Copy& copy : copies()) {
    std::vector<float> r(cap), g(cap), b(cap);
    PointBatch batch{pts.px.data(), pts.py.data(), pts.pz.data(), pts.nx.data(), pts.ny.data(), pts.nz.data(),
                     r.data(),      g.data(),      b.data(),      pts.count,     visible.data(), cap, &view};
    copy.run(ReflectionModel::gltf_pbr, terms_of(unused), prepared, kEye, batch);
    Tally tally;
    for (std::size_t i = 0; i < pts.count; ++i)
      check_point(copy.name, pts, i, {r[i], g[i], b[i]}, materials[i], terms_of(materials[i]), lights, prepared,
                  &visible, cap, tally);
    expect_visited_every_case(tally, pts.count);
    if (::testing::Test::HasFailure()) return;
  }
}

// Whole vectors that a spot light reaches nowhere (the kernel skips the
// BRDF there) come out bit for bit as without the light, and the vectors it
// does reach get its light.
TEST(GltfPbrBatch, LightReachingNoPointOfAVectorAddsExactlyNothing) {
  Light sun;
  sun.direction = {0.2f, -0.1f, -1};
  sun.color = {1, 0.9f, 0.8f};
  Light spot;
  spot.type = LightType::spot;
  spot.falloff = LightFalloff::gltf;
  spot.position = {0, 0, 2};
  spot.direction = {0, 0, -1};
  spot.color = {5, 5, 5};
  spot.cutoff_deg = 20;
  spot.inner_cone_deg = 10;
  const auto both = prepare(std::vector<Light>{sun, spot}), sun_only = prepare(std::vector<Light>{sun});
  // 64 points on the plane z = 0 facing up: 16 under the spot (x within
  // 0.1 of its axis: cos > cos 20 degrees), 32 far outside its cone, 16 under it.
  constexpr std::size_t kCount = 64;
  alignas(64) float px[kCount], py[kCount], pz[kCount]{}, nx[kCount]{}, ny[kCount]{}, nz[kCount];
  for (std::size_t i = 0; i < kCount; ++i) {
    const bool under = i < 16 || i >= 48;
    px[i] = under ? 0.1f * float(i % 16) / 16 - 0.05f : 3 + float(i) / 64;
    py[i] = 0.01f * float(i % 7);
    nz[i] = 1;
  }
  const PbrMaterial m{{0.8, 0.5, 0.3}, 0.2, 0.4, {0.01, 0.02, 0.03}};
  for (const Copy& copy : copies()) {
    alignas(64) float r[2][kCount], g[2][kCount], b[2][kCount];
    copy.run(ReflectionModel::gltf_pbr, terms_of(m), both, kEye, {px, py, pz, nx, ny, nz, r[0], g[0], b[0], kCount});
    copy.run(ReflectionModel::gltf_pbr, terms_of(m), sun_only, kEye,
             {px, py, pz, nx, ny, nz, r[1], g[1], b[1], kCount});
    for (std::size_t i = 0; i < kCount; ++i) {
      const bool under = i < 16 || i >= 48;
      if (under) {
        EXPECT_GT(r[0][i], r[1][i] + 0.1f) << copy.name << " point " << i;
        continue;
      }
      EXPECT_EQ(r[0][i], r[1][i]) << copy.name << " point " << i;
      EXPECT_EQ(g[0][i], g[1][i]) << copy.name << " point " << i;
      EXPECT_EQ(b[0][i], b[1][i]) << copy.name << " point " << i;
    }
  }
}

// One point lit by one directional light, values worked out by hand.
glm::vec3 light_one_point(const Copy& copy, const PbrMaterial& m, const glm::vec3& n, const glm::vec3& to_light,
                          const glm::vec3& eye) {
  Light sun;
  sun.direction = -to_light;
  sun.color = {1, 1, 1};
  const std::vector<PreparedLight> prepared = prepare(std::vector<Light>{sun});
  alignas(64) float px[kBatchAlign]{}, py[kBatchAlign]{}, pz[kBatchAlign]{}, nx[kBatchAlign], ny[kBatchAlign],
      nz[kBatchAlign], r[kBatchAlign], g[kBatchAlign], b[kBatchAlign];
  std::fill_n(nx, kBatchAlign, n.x), std::fill_n(ny, kBatchAlign, n.y), std::fill_n(nz, kBatchAlign, n.z);
  copy.run(ReflectionModel::gltf_pbr, terms_of(m), prepared, eye, {px, py, pz, nx, ny, nz, r, g, b, 1});
  return {r[0], g[0], b[0]};
}

TEST(GltfPbrBatch, HandValues) {
  const float pi = std::numbers::pi_v<float>;
  const glm::vec3 up(0, 0, 1);
  for (const Copy& copy : copies()) {
    // n = l = v: h = n, n.h = 1, v.h = 1 (Schlick weight 0), V = 1/4.
    // Roughness 1 (alpha^2 = 1): D = 1/pi, specular_brdf = 1/(4 pi);
    // dielectric white: 0.96/pi + 0.04/(4 pi) = 0.97/pi.
    glm::vec3 c = light_one_point(copy, {{1, 1, 1}, 0, 1, {0, 0, 0}}, up, up, {0, 0, 5});
    EXPECT_NEAR(c.x, 0.97f / pi, 1e-6f) << copy.name;
    // Metal, base (0.9, 0.6, 0.2): specular_brdf x base colour.
    c = light_one_point(copy, {{0.9, 0.6, 0.2}, 1, 1, {0.01, 0.02, 0.03}}, up, up, {0, 0, 5});
    EXPECT_NEAR(c.x, 0.01f + 0.9f / (4 * pi), 1e-6f) << copy.name;
    EXPECT_NEAR(c.y, 0.02f + 0.6f / (4 * pi), 1e-6f) << copy.name;
    EXPECT_NEAR(c.z, 0.03f + 0.2f / (4 * pi), 1e-6f) << copy.name;
    // Roughness 0.5: alpha^2 = 1/16, D(1) = 1 / (pi alpha^2) = 16/pi,
    // specular_brdf = 4/pi; half metal, white: (0.96/pi + 0.16/pi + 4/pi) / 2.
    c = light_one_point(copy, {{1, 1, 1}, 0.5, 0.5, {0, 0, 0}}, up, up, {0, 0, 5});
    EXPECT_NEAR(c.y, (0.96f + 0.16f + 4) / (2 * pi), 2e-6f) << copy.name;
    // l and v at 60 degrees either side of n: h = n, n.l = n.v = 1/2, v.h = 1/2.
    // Roughness 1: D = 1/pi, V = 0.5 / (1/2 + 1/2) = 1/2, Schlick weight
    // (1/2)^5 = 1/32. Metal base 0.5: f = (1 / (2 pi)) (0.5 + 0.5/32);
    // I = (n.l) f = f / 2.
    const float s60 = std::sqrt(3.0f) / 2;
    c = light_one_point(copy, {{0.5, 0.5, 0.5}, 1, 1, {0, 0, 0}}, up, {s60, 0, 0.5f}, 1000.0f * glm::vec3(-s60, 0, 0.5f));
    EXPECT_NEAR(c.x, (0.5f + 0.5f / 32) / (4 * pi), 1e-5f) << copy.name;
  }
}

}  // namespace
}  // namespace valgus::shading
