// The microfacet models against closed forms and integrals over the
// hemisphere: normalisation of D, the white furnace, reciprocity, Fresnel.
#include "shading/cook_torrance.h"
#include "shading/cook_torrance_1982.h"
#include "shading/gltf_pbr.h"
#include "shading/metal.h"
#include "shading/reflection.h"

#include <valgus/color/data.h>
#include <valgus/color/spectral_csv.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace valgus::shading {
namespace {

constexpr double kPiD = std::numbers::pi;

// 2 pi * integral over mu = cos theta in [0, 1] of D(mu) mu, by the midpoint
// rule on a grid fine enough for the narrowest lobe tested (alpha = 0.05
// puts GGX's half width near mu = 1 - alpha^2 / 2).
template <typename D>
double projected_integral(D d) {
  constexpr int kSteps = 400000;
  double sum = 0;
  for (int i = 0; i < kSteps; ++i) {
    const double mu = (i + 0.5) / kSteps;
    sum += double(d(float(mu))) * mu;
  }
  return 2 * kPiD * sum / kSteps;
}

TEST(Microfacet, DistributionsIntegrateToOne) {
  for (float alpha : {0.05f, 0.1f, 0.3f, 0.6f, 1.0f}) {
    SCOPED_TRACE(alpha);
    EXPECT_NEAR(projected_integral([&](float mu) { return ggx_d(mu, alpha); }), 1.0, 2e-3);
    EXPECT_NEAR(projected_integral([&](float mu) { return beckmann_d(mu, alpha); }), 1.0, 2e-3);
    // The 1982 paper's D has no 1/pi: its integral is pi.
    EXPECT_NEAR(projected_integral([&](float mu) { return beckmann_slope_distribution(mu, alpha); }), kPiD, 7e-3);
  }
}

TEST(Microfacet, GgxAtNormalIncidenceByHand) {
  // D(h = n) = alpha^2 / (pi alpha^4) = 1 / (pi alpha^2).
  EXPECT_NEAR(ggx_d(1.0f, 0.5f), 1.0 / (kPiD * 0.25), 1e-5);
  // Beckmann at theta = 45 degrees, m = 0.5: exp(-1 / 0.25) / (pi 0.25 0.25).
  const float c = float(std::sqrt(0.5));
  EXPECT_NEAR(beckmann_d(c, 0.5f), std::exp(-4.0) / (kPiD * 0.25 * 0.25), 1e-5);
}

MicrofacetTerms specular_only(MicrofacetDistribution d, MaskingShadowing g, float alpha) {
  MicrofacetTerms t;
  t.k_s = 1;
  t.alpha = alpha;
  t.distribution = d;
  t.masking = g;
  t.fresnel.model = FresnelModel::schlick;
  t.fresnel.f0 = glm::vec3(1);  // F = 1
  return t;
}

// The specular lobe's directional albedo for a view at cos theta_v, by
// sampling h with density D(h)(n.h) on a fixed stratified grid: l is v
// mirrored about h, with density D (n.h) / (4 v.h).
double albedo(const MicrofacetTerms& t, float cos_v) {
  const glm::vec3 n(0, 0, 1);
  const glm::vec3 v(std::sqrt(1 - cos_v * cos_v), 0, cos_v);
  constexpr int kGrid = 256;
  double sum = 0;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const float u1 = (i + 0.5f) / kGrid, u2 = (j + 0.5f) / kGrid;
      const glm::vec3 h = t.distribution == MicrofacetDistribution::ggx ? sample_ggx_h(t.alpha, u1, u2)
                                                                         : sample_beckmann_h(t.alpha, u1, u2);
      const float v_dot_h = glm::dot(v, h);
      if (v_dot_h <= 0) continue;
      const glm::vec3 l = 2 * v_dot_h * h - v;
      if (l.z <= 0) continue;
      const double pdf = double(microfacet_d(t.distribution, h.z, t.alpha)) * h.z / (4 * v_dot_h);
      sum += double(cook_torrance(t, n, l, v).x) * l.z / pdf;
    }
  return sum / (kGrid * kGrid);
}

TEST(Microfacet, WhiteFurnaceHeightCorrelatedSmith) {
  for (auto d : {MicrofacetDistribution::ggx, MicrofacetDistribution::beckmann}) {
    for (float cos_v : {1.0f, 0.7f, 0.3f}) {
      SCOPED_TRACE(testing::Message() << "beckmann " << (d == MicrofacetDistribution::beckmann) << " cos_v " << cos_v);
      double previous = 1.0;
      for (float alpha : {0.02f, 0.2f, 0.5f, 1.0f}) {
        const double a = albedo(specular_only(d, MaskingShadowing::smith_height_correlated, alpha), cos_v);
        EXPECT_LE(a, 1.0 + 2e-3) << alpha;  // energy is never created
        EXPECT_LE(a, previous + 2e-3) << alpha;  // rougher loses more to multiple scattering
        if (alpha == 0.02f) EXPECT_GT(a, 0.99) << alpha;  // a smooth mirror reflects everything
        previous = a;
      }
    }
  }
}

TEST(Microfacet, VCavityNeverAboveOne) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.01f, 1.0f);
  for (int i = 0; i < 1000; ++i) {
    const float nh = u(rng), nv = u(rng), nl = u(rng), vh = u(rng);
    const float g = v_cavity_g(nh, nv, nl, vh);
    EXPECT_LE(g, 1.0f);
    EXPECT_GE(g, 0.0f);
  }
}

TEST(Microfacet, GltfVisibilityIsHeightCorrelatedSmithOverFourNlNv) {
  // Two closed forms of the same quantity: the Sample Viewer's V and
  // G2 / (4 (n.l)(n.v)) with GGX's Lambda.
  for (float alpha : {0.1f, 0.5f, 0.9f})
    for (float nl : {0.2f, 0.6f, 1.0f})
      for (float nv : {0.15f, 0.5f, 0.95f}) {
        const float g = masking_shadowing(MaskingShadowing::smith_height_correlated, MicrofacetDistribution::ggx,
                                          alpha, 1, nv, nl, 1, 1);
        EXPECT_NEAR(gltf_visibility(nl, nv, alpha), g / (4 * nl * nv), 1e-4f * g / (4 * nl * nv));
      }
}

glm::vec3 random_upper(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1, 1);
  for (;;) {
    glm::vec3 d(u(rng), u(rng), u(rng));
    const float len = glm::length(d);
    if (len > 0.1f && len <= 1 && d.z > 0.05f * len) return d / len;
  }
}

// f(l, v) = f(v, l) for one random pair of directions.
template <typename Brdf>
void expect_reciprocal(Brdf f, const MicrofacetTerms& t, std::mt19937& rng) {
  const glm::vec3 n(0, 0, 1), l = random_upper(rng), v = random_upper(rng);
  const glm::vec3 a = f(t, n, l, v), b = f(t, n, v, l);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-4f * std::max(1.0f, a[c]));
}

TEST(Microfacet, HelmholtzReciprocity) {
  Material m;
  m.diffuse = {0.5f, 0.3f, 0.2f};
  m.k_d = 0.4f;
  m.k_s = 0.6f;
  m.roughness = 0.4f;
  m.base_color = {0.9f, 0.6f, 0.3f};
  m.metallic = 0.5f;
  m.slope = 0.35f;
  std::mt19937 rng(11);
  for (auto fresnel : {FresnelModel::schlick, FresnelModel::dielectric, FresnelModel::conductor})
    for (auto d : {MicrofacetDistribution::beckmann, MicrofacetDistribution::ggx})
      for (auto g : {MaskingShadowing::v_cavity, MaskingShadowing::smith_separable,
                     MaskingShadowing::smith_height_correlated}) {
        m.fresnel = fresnel, m.distribution = d, m.masking = g;
        m.model = ReflectionModel::cook_torrance;
        const MicrofacetTerms ct = microfacet_terms(m);
        m.model = ReflectionModel::cook_torrance_1982;
        const MicrofacetTerms ct82 = microfacet_terms(m);
        for (int i = 0; i < 50; ++i) {
          expect_reciprocal(cook_torrance, ct, rng);
          expect_reciprocal(cook_torrance_1982, ct82, rng);
        }
      }
  m.model = ReflectionModel::gltf_pbr;
  const MicrofacetTerms gltf = microfacet_terms(m);
  for (int i = 0; i < 200; ++i) expect_reciprocal(gltf_pbr, gltf, rng);
}

TEST(Fresnel, DielectricClosedForms) {
  for (float ior : {1.33f, 1.5f, 2.4f}) {
    const float r0 = (ior - 1) / (ior + 1);
    EXPECT_NEAR(fresnel_dielectric(1.0f, 1.0f / ior), r0 * r0, 1e-6f);
    EXPECT_NEAR(fresnel_dielectric(0.0f, 1.0f / ior), 1.0f, 1e-6f);     // grazing
    EXPECT_GT(fresnel_dielectric(0.01f, 1.0f / ior), 0.9f);              // approaches 1
    // From inside (eta = ior): past the critical angle asin(1 / ior), all is reflected.
    const float cos_critical = std::sqrt(1 - 1 / (ior * ior));
    EXPECT_EQ(fresnel_dielectric(cos_critical * 0.99f, ior), 1.0f);
    EXPECT_LT(fresnel_dielectric(std::min(1.0f, cos_critical * 1.01f + 0.01f), ior), 1.0f);
  }
  // Schlick: F0 at normal incidence, 1 at grazing.
  EXPECT_NEAR(fresnel_schlick(glm::vec3(0.04f), 1.0f).x, 0.04f, 1e-7f);
  EXPECT_NEAR(fresnel_schlick(glm::vec3(0.04f), 0.0f).x, 1.0f, 1e-7f);
  // cos = 0.5: 0.04 + 0.96 / 32.
  EXPECT_NEAR(fresnel_schlick(glm::vec3(0.04f), 0.5f).x, 0.04f + 0.96f / 32, 1e-6f);
}

TEST(Fresnel, ConductorNormalIncidenceAgainstGoldTable) {
  const SpectralTable gold = load_data_table(metal_data_file(Metal::gold));
  ASSERT_GT(gold.wavelengths.size(), 10u);
  for (std::size_t row = 0; row < gold.wavelengths.size(); row += 4) {
    const double n = gold.values[0][row], k = gold.values[1][row];
    const double want = ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
    EXPECT_NEAR(fresnel_conductor(1.0, n, k), want, 1e-12) << gold.wavelengths[row];
    EXPECT_NEAR(fresnel_conductor(1.0f, float(n), float(k)), want, 1e-5) << gold.wavelengths[row];
    EXPECT_NEAR(fresnel_conductor(0.0, n, k), 1.0, 1e-12);  // grazing
  }
  // k = 0 is a dielectric: the two exact forms agree at every angle.
  for (float c : {0.1f, 0.5f, 0.9f}) EXPECT_NEAR(fresnel_conductor(c, 1.5f, 0.0f), fresnel_dielectric(c, 1 / 1.5f), 1e-5f);
}

TEST(Fresnel, NamedMetalsLookLikeThemselves) {
  const glm::vec3 au = metal_table(Metal::gold)(1), ag = metal_table(Metal::silver)(1);
  const glm::vec3 cu = metal_table(Metal::copper)(1), al = metal_table(Metal::aluminium)(1);
  // Gold and copper reflect red far more than blue; silver and aluminium
  // are nearly neutral and bright (measured normal-incidence reflectances:
  // silver > 0.9 across the visible, aluminium ~0.9).
  EXPECT_GT(au.x, 0.85f);
  EXPECT_GT(au.x, au.y);
  EXPECT_GT(au.y, au.z);
  EXPECT_LT(au.z, 0.45f);
  EXPECT_GT(cu.x, cu.y);
  EXPECT_GT(cu.y, cu.z);
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(ag[c], 0.85f);
    EXPECT_GT(al[c], 0.85f);
    EXPECT_NEAR(metal_table(Metal::gold)(0)[c], 1.0f, 1e-3f);  // grazing
  }
  EXPECT_EQ(metal_by_symbol("Cu"), Metal::copper);
  EXPECT_EQ(metal_by_symbol("Fe"), Metal::none);
}

TEST(Microfacet, SampledHalfVectorsFollowTheirDistribution) {
  // The fraction of samples with theta_h below 30 degrees against the
  // closed-form cumulative distribution in tan^2: GGX t / (alpha^2 + t),
  // Beckmann 1 - exp(-t / m^2).
  const float alpha = 0.4f, tan2 = 1.0f / 3.0f;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  int ggx = 0, beckmann = 0;
  constexpr int kN = 100000;
  const float cos30 = std::sqrt(3.0f) / 2;
  for (int i = 0; i < kN; ++i) {
    ggx += sample_ggx_h(alpha, u(rng), u(rng)).z > cos30;
    beckmann += sample_beckmann_h(alpha, u(rng), u(rng)).z > cos30;
  }
  EXPECT_NEAR(double(ggx) / kN, tan2 / (alpha * alpha + tan2), 0.005);
  EXPECT_NEAR(double(beckmann) / kN, 1 - std::exp(-tan2 / (alpha * alpha)), 0.005);
}

}  // namespace
}  // namespace valgus::shading

namespace valgus::shading {
namespace {

TEST(GltfLightFalloff, RangeWindowAndCone) {
  Light point;
  point.type = LightType::point;
  point.falloff = LightFalloff::gltf;
  point.position = {0, 0, 2};
  point.range = 4;
  // d = 2: (1 - (2 / 4)^4) / 2^2 = 0.9375 / 4.
  EXPECT_NEAR(incidence(prepare(point), {0, 0, 0}).scale, 0.9375f / 4, 1e-6f);
  point.range = 0;  // infinite: the inverse-square law alone, not clamped at d < 1
  EXPECT_NEAR(incidence(prepare(point), {0, 0, 1.5f}).scale, 4.0f, 1e-5f);
  point.range = 1.9f;  // beyond the range: nothing
  EXPECT_EQ(incidence(prepare(point), {0, 0, 0}).scale, 0.0f);

  Light spot = point;
  spot.type = LightType::spot;
  spot.range = 0;
  spot.direction = {0, 0, -1};
  spot.inner_cone_deg = 20;
  spot.cutoff_deg = 30;
  // A point seen from the light at 25 degrees off the axis, distance 1.
  const float a = glm::radians(25.0f);
  const glm::vec3 p = spot.position + glm::vec3(std::sin(a), 0, -std::cos(a));
  const double t = (std::cos(25 * kPiD / 180) - std::cos(30 * kPiD / 180)) /
                   (std::cos(20 * kPiD / 180) - std::cos(30 * kPiD / 180));
  EXPECT_NEAR(incidence(prepare(spot), p).scale, t * t, 1e-5);
  EXPECT_NEAR(incidence(prepare(spot), spot.position + glm::vec3(0, 0, -1)).scale, 1.0f, 1e-6f);  // inside inner
  const float out = glm::radians(31.0f);
  EXPECT_EQ(incidence(prepare(spot), spot.position + glm::vec3(std::sin(out), 0, -std::cos(out))).scale, 0.0f);
}

}  // namespace
}  // namespace valgus::shading
