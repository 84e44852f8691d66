#pragma once
// Perfect specular transport at a smooth surface (Whitted 1980): the mirror
// direction, Snell's refraction and the exact Fresnel reflectance of a
// dielectric interface for unpolarised light (Born & Wolf, section 1.5):
//   r_s = (eta_i cos_i - eta_t cos_t) / (eta_i cos_i + eta_t cos_t)
//   r_p = (eta_t cos_i - eta_i cos_t) / (eta_t cos_i + eta_i cos_t)
//   R   = (r_s^2 + r_p^2) / 2,  T = 1 - R  (no absorption at the interface)
// with eta_i sin_i = eta_t sin_t. Past the critical angle there is no
// transmitted wave: total internal reflection, R = 1.
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace valgus::shading {

// d: the incoming direction (towards the surface), n: the unit normal on
// d's side (dot(d, n) < 0).
inline glm::vec3 mirror_direction(const glm::vec3& d, const glm::vec3& n) { return d - 2.0f * glm::dot(d, n) * n; }

// cos_t of the transmitted ray for cos_i = cos of the angle of incidence and
// eta = eta_i / eta_t; negative when the light is totally reflected.
inline float transmitted_cos(float cos_i, float eta) {
  const float sin2_t = eta * eta * std::max(0.0f, 1.0f - cos_i * cos_i);
  return sin2_t >= 1.0f ? -1.0f : std::sqrt(1.0f - sin2_t);
}

// Fresnel reflectance R for cos_i in [0, 1] and eta = eta_i / eta_t.
inline float fresnel_dielectric(float cos_i, float eta) {
  const float cos_t = transmitted_cos(cos_i, eta);
  if (cos_t < 0.0f) return 1.0f;
  // Divided through by eta_t: eta_i -> eta, eta_t -> 1.
  const float r_s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  const float r_p = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  return 0.5f * (r_s * r_s + r_p * r_p);
}

// Snell's law in vector form: the refracted unit direction of unit d through
// the unit normal n on d's side, given cos_i = -dot(d, n) and its cos_t >= 0.
inline glm::vec3 refracted_direction(const glm::vec3& d, const glm::vec3& n, float eta, float cos_i, float cos_t) {
  return eta * d + (eta * cos_i - cos_t) * n;
}

}  // namespace valgus::shading
