#pragma once
// Fresnel reflectance F(cos_i) of the microfacet models (docs/shading.md):
//  - Schlick (1994): F = F0 + (1 - F0) (1 - cos_i)^5, the approximation
//    glTF uses (F0 = 0.04 for dielectrics, the base colour for metals);
//  - an exact dielectric of index `ior` (dielectric.h, shared with the ray
//    tracer's refraction);
//  - an exact conductor of complex index eta = n + i k (Born & Wolf 1.5 with
//    a complex angle of refraction): with cos_t = sqrt(1 - sin_i^2 / eta^2),
//      r_s = (cos_i - eta cos_t) / (cos_i + eta cos_t)
//      r_p = (eta cos_i - cos_t) / (eta cos_i + cos_t)
//      R   = (|r_s|^2 + |r_p|^2) / 2,
//    at normal incidence ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2);
//  - a named measured metal: that conductor's reflectance per wavelength,
//    reduced to RGB once per angle (metal.h).
#include "shading/dielectric.h"
#include "shading/metal.h"

#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <complex>

namespace valgus::shading {

// (1 - cos)^5, Schlick's weight of the grazing reflectance.
inline float schlick_weight(float cos_i) {
  const float m = std::clamp(1.0f - cos_i, 0.0f, 1.0f);
  const float m2 = m * m;
  return m2 * m2 * m;
}

inline glm::vec3 fresnel_schlick(const glm::vec3& f0, float cos_i) {
  return f0 + (glm::vec3(1.0f) - f0) * schlick_weight(cos_i);
}

// Exact conductor reflectance for one channel or wavelength, cos_i in
// [0, 1], light arriving from a medium of index 1 (float for shading,
// double for the spectral tables).
template <typename T>
inline T fresnel_conductor(T cos_i, T n, T k) {
  using C = std::complex<T>;
  const C eta(n, k);
  const T sin2_i = std::max(T(0), T(1) - cos_i * cos_i);
  const C cos_t = std::sqrt(C(1) - sin2_i / (eta * eta));
  const C r_s = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const C r_p = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return T(0.5) * (std::norm(r_s) + std::norm(r_p));
}

// Per-frame Fresnel parameters of one material.
struct FresnelTerms {
  FresnelModel model = FresnelModel::schlick;
  glm::vec3 f0{0.04f};
  float eta = 1.0f / 1.5f;  // dielectric: eta_i / eta_t = 1 / ior
  glm::vec3 n{1.0f}, k{0.0f};
  const MetalTable* metal = nullptr;  // conductor from a named metal
};

FresnelTerms fresnel_terms(const Material& m);

inline glm::vec3 fresnel(const FresnelTerms& f, float cos_i) {
  switch (f.model) {
    case FresnelModel::schlick: return fresnel_schlick(f.f0, cos_i);
    case FresnelModel::dielectric: return glm::vec3(fresnel_dielectric(std::clamp(cos_i, 0.0f, 1.0f), f.eta));
    case FresnelModel::conductor:
      if (f.metal) return (*f.metal)(cos_i);
      return {fresnel_conductor(cos_i, f.n.x, f.k.x), fresnel_conductor(cos_i, f.n.y, f.k.y),
              fresnel_conductor(cos_i, f.n.z, f.k.z)};
  }
  return glm::vec3(1.0f);
}

}  // namespace valgus::shading
