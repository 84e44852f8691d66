#include "trace/whitted.h"

#include "shading/dielectric.h"
#include "trace/ray_offset.h"
#include "trace/surface_point.h"

#include <algorithm>
#include <limits>

namespace valgus::trace {

std::vector<TraceMaterial> trace_materials(const Scene& scene) {
  std::vector<TraceMaterial> out;
  auto add = [&](const Material& m) {
    out.push_back({shading::surface_terms(m, scene.ambient), m.model, m.mirror, m.transmission, m.ior});
  };
  for (const Material& m : scene.materials) add(m);
  if (out.empty()) add(Material{});
  return out;
}

glm::vec3 Whitted::radiance(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar, int depth,
                            float weight, SampleKey key, RayCounts& counts) const {
  RayHit hit;
  if (!scene_.intersect(org, dir, tnear, tfar, hit)) return background_;
  return shade(surface_point(scene_, hit, dir), dir, depth, weight, key, counts);
}

glm::vec3 Whitted::shade(const SurfacePoint& s, const glm::vec3& dir, int depth, float weight, SampleKey key,
                         RayCounts& counts, const float* visible, std::size_t stride,
                         std::vector<SecondaryRay>* deferred) const {
  const TraceMaterial& m = materials_[s.material];
  const glm::vec3 d = glm::normalize(dir);
  key.depth = static_cast<std::uint32_t>(depth);
  const auto visibility = [&](std::size_t i, const shading::Incidence& in) {
    return visible ? visible[i * stride] : shadows_.visibility(i, in, s.p, s.ng, key, counts.shadow);
  };
  glm::vec3 I = shading::illuminate(m.model, m.terms, lights_, s.p, s.n, -d, visibility);
  if (depth >= max_depth_) return I;

  constexpr float inf = std::numeric_limits<float>::infinity();
  // The radiance along `out`, which will be scaled by `k`.
  const auto trace = [&](const glm::vec3& out, const glm::vec3& k, std::uint32_t stream) {
    const float w = weight * std::max({k.x, k.y, k.z});
    if (w < kMinWeight) return glm::vec3(0);
    ++counts.secondary;
    SampleKey next = key;
    next.stream = next.stream * 3 + stream;
    const glm::vec3 org = offset_origin(s.p, s.ng, out, scene_.extent());
    if (deferred) {
      deferred->push_back({org, out, k, w, next, depth + 1, 0});
      return glm::vec3(0);
    }
    return k * radiance(org, out, 0.0f, inf, depth + 1, w, next, counts);
  };
  // k_r: the material's "mirror" and, for a microfacet model at roughness
  // 0, its specular lobe become a delta (shading::mirror_weight).
  const glm::vec3 k_r = m.mirror + shading::mirror_weight(m.model, m.terms.microfacet, s.n, -d);
  if (k_r == glm::vec3(0) && m.transmission <= 0) return I;
  const glm::vec3 reflected = shading::mirror_direction(d, s.n);
  if (m.transmission <= 0) return I + trace(reflected, k_r, 1);

  // The medium outside is air (index 1): entering through a front face,
  // eta = 1 / ior; leaving through a back face, eta = ior.
  const float eta = s.back_face ? m.ior : 1.0f / m.ior;
  const float cos_i = std::clamp(-glm::dot(d, s.n), 0.0f, 1.0f);
  const float cos_t = shading::transmitted_cos(cos_i, eta);
  const float R = shading::fresnel_dielectric(cos_i, eta);
  glm::vec3 specular = trace(reflected, k_r + m.transmission * R, 1);
  if (cos_t >= 0)  // else total internal reflection: R = 1
    specular += trace(shading::refracted_direction(d, s.n, eta, cos_i, cos_t), glm::vec3(m.transmission * (1.0f - R)), 2);
  return I + specular;
}

}  // namespace valgus::trace
