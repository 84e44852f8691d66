// Fresnel reflectance of a smooth dielectric against independent values:
// the normal-incidence closed form ((n - 1) / (n + 1))^2 (0.04 for n = 1.5),
// Brewster's angle (r_p = 0), total internal reflection past the critical
// angle, and energy conservation R + T = 1 with T computed separately from
// the amplitude transmission coefficients
//   t_s = 2 n1 cos_i / (n1 cos_i + n2 cos_t),  t_p = 2 n1 cos_i / (n2 cos_i + n1 cos_t),
//   T = (n2 cos_t) / (n1 cos_i) (t_s^2 + t_p^2) / 2   (Hecht, Optics, 4.6).
#include "shading/dielectric.h"

#include <gtest/gtest.h>

#include <cmath>

namespace valgus::shading {
namespace {

TEST(Dielectric, NormalIncidence) {
  EXPECT_NEAR(fresnel_dielectric(1, 1 / 1.5f), 0.04f, 1e-6);
  EXPECT_NEAR(fresnel_dielectric(1, 1.5f), 0.04f, 1e-6);  // the same from inside
  EXPECT_NEAR(fresnel_dielectric(1, 1 / 1.333f), std::pow(0.333 / 2.333, 2), 1e-6);
}

TEST(Dielectric, BrewsterAngleReflectsOnlyS) {
  const double n = 1.5, theta_b = std::atan(n), theta_t = std::asin(std::sin(theta_b) / n);
  const double r_s = std::sin(theta_b - theta_t) / std::sin(theta_b + theta_t);
  EXPECT_NEAR(fresnel_dielectric(float(std::cos(theta_b)), float(1 / n)), r_s * r_s / 2, 1e-6);
}

TEST(Dielectric, TotalInternalReflection) {
  const double critical = std::asin(1 / 1.5);
  EXPECT_EQ(fresnel_dielectric(float(std::cos(critical + 0.01)), 1.5f), 1.0f);
  EXPECT_LT(transmitted_cos(float(std::cos(critical + 0.01)), 1.5f), 0.0f);
  EXPECT_LT(fresnel_dielectric(float(std::cos(critical - 0.01)), 1.5f), 1.0f);
}

TEST(Dielectric, ReflectancePlusTransmittanceIsOne) {
  for (double n1 : {1.0, 1.5})
    for (double deg = 0; deg < 89.5; deg += 2.5) {
      const double n2 = n1 == 1.0 ? 1.5 : 1.0;
      const double cos_i = std::cos(deg * M_PI / 180), sin_t = n1 / n2 * std::sin(deg * M_PI / 180);
      if (sin_t >= 1) continue;
      const double cos_t = std::sqrt(1 - sin_t * sin_t);
      const double t_s = 2 * n1 * cos_i / (n1 * cos_i + n2 * cos_t), t_p = 2 * n1 * cos_i / (n2 * cos_i + n1 * cos_t);
      const double T = n2 * cos_t / (n1 * cos_i) * (t_s * t_s + t_p * t_p) / 2;
      const float R = fresnel_dielectric(float(cos_i), float(n1 / n2));
      EXPECT_NEAR(R + T, 1.0, 2e-6) << n1 << " -> " << n2 << " at " << deg << " degrees";
    }
}

TEST(Dielectric, RefractedDirectionObeysSnell) {
  const glm::vec3 n(0, 0, 1);
  const float eta = 1 / 1.5f;
  for (float deg : {0.0f, 20.0f, 45.0f, 80.0f}) {
    const float a = glm::radians(deg);
    const glm::vec3 d(std::sin(a), 0, -std::cos(a));
    const float cos_i = -glm::dot(d, n), cos_t = transmitted_cos(cos_i, eta);
    const glm::vec3 t = refracted_direction(d, n, eta, cos_i, cos_t);
    EXPECT_NEAR(glm::length(t), 1, 1e-6);
    EXPECT_NEAR(t.x, std::sin(a) / 1.5, 1e-6);  // sin_t = sin_i / n
    EXPECT_LT(t.z, 0);
    const glm::vec3 r = mirror_direction(d, n);
    EXPECT_NEAR(r.x, d.x, 1e-6);
    EXPECT_NEAR(r.z, -d.z, 1e-6);
  }
}

}  // namespace
}  // namespace valgus::shading
