#pragma once
// The lecture's illumination for many points at once, SIMD across points
// (Highway, dispatched at run time to the best instruction set the CPU has).
// Same formula, same float arithmetic as illuminate() in reflection.h except
// for pow, computed by products for whole exponents and as exp(n log x) for
// others (whole_power.h), and the ulp-level rounding of the
// gltf-pbr lanes (gltf_pbr_lanes-inl.h): within a few ulp. Phong,
// Blinn-Phong and gltf-pbr run in lanes; the Cook-Torrance models one point
// at a time through the scalar illuminate().
#include "shading/light.h"
#include "shading/reflection.h"

#include <cstddef>
#include <span>

namespace valgus::shading {

// A gltf-pbr material per point, for points whose parameters come from
// texture maps (textured glTF pixels): structure of arrays with the same
// length rule as PointBatch below (at least round_up_to_batch(count)
// elements; lanes past count are computed on whatever they hold and
// ignored). When PointBatch::gltf points here and the model is
// ReflectionModel::gltf_pbr, point i is lit (to the kernel's few ulp) as
// the scalar
//   illuminate<gltf_pbr>(s_i, lights, p_i, n_i, normalize(eye - p_i))
// (with the batch's `visible` factors) where s_i is
//   s_i.base                  = (constant_r, constant_g, constant_b)[i]
//   s_i.microfacet.base_color = (base_r, base_g, base_b)[i]
//   s_i.microfacet.metallic   = metallic[i]
//   s_i.microfacet.alpha      = alpha[i]
// and nothing of the batch's SurfaceTerms is read. These are exactly the
// fields textured_point() (textured_surface.h) sets in TexturedPoint::terms:
//   base colour: baseColorFactor x COLOR_0 x baseColor texel, linear RGB;
//   metallic:    metallicFactor x the metallicRoughness texel's B, in [0, 1];
//   alpha:       roughness^2 (MicrofacetTerms::alpha), roughness =
//                roughnessFactor x the texel's G;
//   constant:    what is added before the lights, k_a A x occlusion +
//                emissive, linear RGB.
// The point's normal (nx, ny, nz) is its normal-mapped, visible-side unit
// normal. Other models ignore `gltf`.
struct GltfPointMaterial {
  const float *base_r, *base_g, *base_b;
  const float *metallic, *alpha;
  const float *constant_r, *constant_g, *constant_b;
};

// Structure of arrays: point i is (px[i], py[i], pz[i]) with unit normal
// (nx[i], ny[i], nz[i]); the result goes to (r[i], g[i], b[i]). Arrays hold
// at least round_up_to_batch(count) elements; lanes past count are computed
// on whatever they contain and must be ignored by the caller.
// With `visible` (shadows, shading/visibility.h), light k's term at point i
// is scaled by visible[k * visible_stride + i].
// With `gltf` (gltf-pbr only), each point has its own material, read from
// those arrays instead of the batch's SurfaceTerms (GltfPointMaterial).
struct PointBatch {
  const float *px, *py, *pz, *nx, *ny, *nz;
  float *r, *g, *b;
  std::size_t count;
  const float* visible = nullptr;
  std::size_t visible_stride = 0;
  const GltfPointMaterial* gltf = nullptr;
};

inline constexpr std::size_t kBatchAlign = 16;  // the widest vector: 16 floats
inline std::size_t round_up_to_batch(std::size_t n) { return (n + kBatchAlign - 1) / kBatchAlign * kBatchAlign; }

// Fixed-capacity structure-of-arrays storage for up to N points, padded by
// one vector so that the kernel may read and write a whole last vector.
template <int N>
struct PointArrays {
  static constexpr int kCapacity = N + static_cast<int>(kBatchAlign);
  alignas(64) float px[kCapacity], py[kCapacity], pz[kCapacity];
  alignas(64) float nx[kCapacity], ny[kCapacity], nz[kCapacity];
  alignas(64) float r[kCapacity], g[kCapacity], b[kCapacity];

  void set(int i, const glm::vec3& p, const glm::vec3& n) {
    px[i] = p.x, py[i] = p.y, pz[i] = p.z;
    nx[i] = n.x, ny[i] = n.y, nz[i] = n.z;
  }
  PointBatch batch(int count) { return {px, py, pz, nx, ny, nz, r, g, b, static_cast<std::size_t>(count)}; }
};

// Fixed-capacity storage for the per-point gltf-pbr materials of up to N
// points, the companion of PointArrays<N>: fill with set(), then
//   PointBatch b = points.batch(count);  b.gltf = &material_view;
// where material_view = materials.view() lives as long as the call.
template <int N>
struct GltfPointArrays {
  static constexpr int kCapacity = N + static_cast<int>(kBatchAlign);
  alignas(64) float base_r[kCapacity], base_g[kCapacity], base_b[kCapacity];
  alignas(64) float metallic[kCapacity], alpha[kCapacity];
  alignas(64) float constant_r[kCapacity], constant_g[kCapacity], constant_b[kCapacity];

  // From the terms a textured point is lit with (TexturedPoint::terms).
  void set(int i, const SurfaceTerms& s) {
    base_r[i] = s.microfacet.base_color.x, base_g[i] = s.microfacet.base_color.y, base_b[i] = s.microfacet.base_color.z;
    metallic[i] = s.microfacet.metallic, alpha[i] = s.microfacet.alpha;
    constant_r[i] = s.base.x, constant_g[i] = s.base.y, constant_b[i] = s.base.z;
  }
  GltfPointMaterial view() const {
    return {base_r, base_g, base_b, metallic, alpha, constant_r, constant_g, constant_b};
  }
};

void illuminate_batch(ReflectionModel model, const SurfaceTerms& surface, std::span<const PreparedLight> lights,
                      const glm::vec3& eye, const PointBatch& batch);

}  // namespace valgus::shading
