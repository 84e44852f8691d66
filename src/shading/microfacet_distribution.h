#pragma once
// Microfacet normal distributions D(h) over the half vector's angle theta to
// the normal, normalised so that the projected microfacet area is the
// macro-surface's: integral over the hemisphere of D(h) (n.h) d omega = 1.
//   Beckmann (1963), rms slope m:  D = exp(-tan^2 theta / m^2) / (pi m^2 cos^4 theta)
//   GGX / Trowbridge-Reitz (1975), alpha:  D = alpha^2 / (pi (cos^2 theta (alpha^2 - 1) + 1)^2)
// Cook and Torrance (1982) write Beckmann's D without the 1/pi (their
// rho_s carries 1/pi instead): beckmann_slope_distribution below.
// Each comes with its Smith shadowing term Lambda (Walter et al. 2007,
// "Microfacet models for refraction through rough surfaces") and a sampling
// routine of h with density D(h) (n.h), for a future path tracer.
#include <glm/glm.hpp>

#include <cmath>
#include <numbers>

namespace valgus::shading {

inline constexpr float kPi = std::numbers::pi_v<float>;

// The 1982 paper's D: exp(-(tan theta / m)^2) / (m^2 cos^4 theta), whose
// projected integral over the hemisphere is pi. 0 for cos <= 0.
inline float beckmann_slope_distribution(float cos_h, float m) {
  if (cos_h <= 0.0f) return 0.0f;
  const float cos2 = cos_h * cos_h;
  const float tan2 = (1.0f - cos2) / cos2;
  const float m2 = m * m;
  return std::exp(-tan2 / m2) / (m2 * cos2 * cos2);
}

inline float beckmann_d(float cos_h, float m) { return beckmann_slope_distribution(cos_h, m) / kPi; }

inline float ggx_d(float cos_h, float alpha) {
  if (cos_h <= 0.0f) return 0.0f;
  const float a2 = alpha * alpha;
  const float t = cos_h * cos_h * (a2 - 1.0f) + 1.0f;
  // alpha = 0 is a perfect mirror: a delta no finite value represents; 0
  // away from h = n, and 0 (not 0/0) at it.
  return t > 0.0f ? a2 / (kPi * t * t) : 0.0f;
}

// Smith's Lambda(omega) for a direction at cos theta to the normal.
// Beckmann (exact): a = 1 / (m tan theta), Lambda = (erf(a) - 1) / 2 + exp(-a^2) / (2 a sqrt(pi)).
inline float beckmann_lambda(float cos_theta, float m) {
  if (cos_theta >= 1.0f) return 0.0f;
  const float tan_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta)) / cos_theta;
  const float a = 1.0f / (m * tan_theta);
  return 0.5f * (std::erf(a) - 1.0f) + std::exp(-a * a) / (2.0f * a * std::sqrt(kPi));
}

// GGX: Lambda = (sqrt(1 + alpha^2 tan^2 theta) - 1) / 2.
inline float ggx_lambda(float cos_theta, float alpha) {
  const float cos2 = cos_theta * cos_theta;
  const float tan2 = std::max(0.0f, 1.0f - cos2) / cos2;
  return 0.5f * (std::sqrt(1.0f + alpha * alpha * tan2) - 1.0f);
}

// A half vector with density D(h) (n.h) in the frame where n = +z, from two
// uniform numbers in [0, 1): phi = 2 pi u2 and
//   Beckmann: tan^2 theta = -m^2 ln(1 - u1)
//   GGX:      tan^2 theta = alpha^2 u1 / (1 - u1)
// (inverting the cumulative distribution of theta).
inline glm::vec3 half_vector_from_tan2(float tan2, float u2) {
  const float cos_theta = 1.0f / std::sqrt(1.0f + tan2);
  const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
  const float phi = 2.0f * kPi * u2;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

inline glm::vec3 sample_beckmann_h(float m, float u1, float u2) {
  return half_vector_from_tan2(-m * m * std::log(1.0f - u1), u2);
}

inline glm::vec3 sample_ggx_h(float alpha, float u1, float u2) {
  return half_vector_from_tan2(alpha * alpha * u1 / (1.0f - u1), u2);
}

}  // namespace valgus::shading
