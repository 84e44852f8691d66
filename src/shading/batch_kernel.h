// The batch-lighting kernel, written once with Highway and compiled once per
// instruction set by the batch_*.cpp files (static dispatch: each file is
// built with its own -m flags, and batch.cpp picks one at run time). We do
// not use Highway's own dynamic dispatch because libhwy's start-up code runs
// rdtscp, which valgrind cannot execute, and callgrind is our profiler.
// No include guard: each including file compiles it for its own target and
// names its entry point with VALGUS_BATCH_ENTRY.
#include <hwy/highway.h>
#include <hwy/contrib/math/math-inl.h>

#include "shading/batch_copies.h"
#include "shading/incidence_lanes-inl.h"
#include "shading/gltf_pbr_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace valgus::shading::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<float>;
using V = hn::Vec<D>;

// v = normalize(eye - p) at the points (px, py, pz).
HWY_INLINE void ToEye(D d, const glm::vec3& eye, V px, V py, V pz, V& vx, V& vy, V& vz) {
  vx = hn::Sub(hn::Set(d, eye.x), px), vy = hn::Sub(hn::Set(d, eye.y), py), vz = hn::Sub(hn::Set(d, eye.z), pz);
  const V inv_v = hn::Div(hn::Set(d, 1.0f), hn::Sqrt(Dot(vx, vy, vz, vx, vy, vz)));
  vx = hn::Mul(vx, inv_v);
  vy = hn::Mul(vy, inv_v);
  vz = hn::Mul(vz, inv_v);
}

template <bool kBlinn>
void Illuminate(const SurfaceTerms& s, const PreparedLight* lights, std::size_t light_count, const glm::vec3& eye,
                const PointBatch& batch) {
  const D d;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), two = hn::Set(d, 2.0f);
  const float spec_floor = whole_power_floor(s.n);
  for (std::size_t i = 0; i < batch.count; i += N) {
    const V px = hn::LoadU(d, batch.px + i), py = hn::LoadU(d, batch.py + i), pz = hn::LoadU(d, batch.pz + i);
    const V nx = hn::LoadU(d, batch.nx + i), ny = hn::LoadU(d, batch.ny + i), nz = hn::LoadU(d, batch.nz + i);
    V vx, vy, vz;
    ToEye(d, eye, px, py, pz, vx, vy, vz);
    V r = hn::Set(d, s.base.x), g = hn::Set(d, s.base.y), b = hn::Set(d, s.base.z);
    for (std::size_t k = 0; k < light_count; ++k) {
      const PreparedLight& light = lights[k];
      V lx, ly, lz, scale;
      LightIncidence(d, light, px, py, pz, lx, ly, lz, scale);
      const V n_dot_l = Dot(nx, ny, nz, lx, ly, lz);
      V cos_spec;
      if constexpr (kBlinn) {
        const V hx = hn::Add(lx, vx), hy = hn::Add(ly, vy), hz = hn::Add(lz, vz);
        const V len = hn::Sqrt(Dot(hx, hy, hz, hx, hy, hz));
        cos_spec = hn::IfThenElseZero(hn::Gt(len, zero), hn::Div(Dot(nx, ny, nz, hx, hy, hz), len));
      } else {
        const V k2 = hn::Mul(two, n_dot_l);
        const V rx = hn::Sub(hn::Mul(k2, nx), lx), ry = hn::Sub(hn::Mul(k2, ny), ly), rz = hn::Sub(hn::Mul(k2, nz), lz);
        cos_spec = Dot(rx, ry, rz, vx, vy, vz);
      }
      const V spec = PowClamped(d, cos_spec, s.n, spec_floor);
      // Lit only where n.l > 0 and the light reaches the point.
      const auto lit = Lit(n_dot_l, scale);
      V weight = hn::IfThenElseZero(lit, scale);
      if (batch.visible) weight = hn::Mul(weight, hn::LoadU(d, batch.visible + k * batch.visible_stride + i));
      const V diffuse = hn::Mul(weight, n_dot_l), specular = hn::Mul(weight, spec);
      r = hn::MulAdd(hn::Set(d, light.L.x), hn::MulAdd(hn::Set(d, s.k_d.x), diffuse, hn::Mul(hn::Set(d, s.k_s.x), specular)), r);
      g = hn::MulAdd(hn::Set(d, light.L.y), hn::MulAdd(hn::Set(d, s.k_d.y), diffuse, hn::Mul(hn::Set(d, s.k_s.y), specular)), g);
      b = hn::MulAdd(hn::Set(d, light.L.z), hn::MulAdd(hn::Set(d, s.k_d.z), diffuse, hn::Mul(hn::Set(d, s.k_s.z), specular)), b);
    }
    hn::StoreU(r, d, batch.r + i);
    hn::StoreU(g, d, batch.g + i);
    hn::StoreU(b, d, batch.b + i);
  }
}

// illuminate<gltf_pbr> (reflection.h) in lanes:
//   I = base + sum_k visible_k f_att,k spot_k L_k (n.l_k) gltf_pbr(n, l_k, v)
// over the lights that reach the point in front of its surface (Lit); the
// material is the batch's (kPerPoint false) or each point's own
// (batch.gltf, GltfPointMaterial in batch.h).
template <bool kPerPoint>
void IlluminateGltfPbr(const SurfaceTerms& s, const PreparedLight* lights, std::size_t light_count,
                       const glm::vec3& eye, const PointBatch& batch) {
  const D d;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  const MicrofacetTerms& m = s.microfacet;
  for (std::size_t i = 0; i < batch.count; i += N) {
    const V px = hn::LoadU(d, batch.px + i), py = hn::LoadU(d, batch.py + i), pz = hn::LoadU(d, batch.pz + i);
    const V nx = hn::LoadU(d, batch.nx + i), ny = hn::LoadU(d, batch.ny + i), nz = hn::LoadU(d, batch.nz + i);
    V vx, vy, vz;
    ToEye(d, eye, px, py, pz, vx, vy, vz);
    GltfMaterialLanes<V> t;
    Rgb<V> I;
    if constexpr (kPerPoint) {
      const GltfPointMaterial& p = *batch.gltf;
      t = {{hn::LoadU(d, p.base_r + i), hn::LoadU(d, p.base_g + i), hn::LoadU(d, p.base_b + i)},
           hn::LoadU(d, p.metallic + i), hn::LoadU(d, p.alpha + i)};
      I = {hn::LoadU(d, p.constant_r + i), hn::LoadU(d, p.constant_g + i), hn::LoadU(d, p.constant_b + i)};
    } else {
      t = {{hn::Set(d, m.base_color.x), hn::Set(d, m.base_color.y), hn::Set(d, m.base_color.z)},
           hn::Set(d, m.metallic), hn::Set(d, m.alpha)};
      I = {hn::Set(d, s.base.x), hn::Set(d, s.base.y), hn::Set(d, s.base.z)};
    }
    const V n_dot_v = hn::Clamp(Dot(nx, ny, nz, vx, vy, vz), zero, one);
    for (std::size_t k = 0; k < light_count; ++k) {
      const PreparedLight& light = lights[k];
      V lx, ly, lz, scale;
      LightIncidence(d, light, px, py, pz, lx, ly, lz, scale);
      const V n_dot_l = Dot(nx, ny, nz, lx, ly, lz);
      V weight = hn::IfThenElseZero(Lit(n_dot_l, scale), scale);
      if (batch.visible) weight = hn::Mul(weight, hn::LoadU(d, batch.visible + k * batch.visible_stride + i));
      // Lanes the light does not reach add nothing (not 0 times a BRDF that
      // may be NaN there: l is undefined at the light itself).
      const auto contributes = hn::Gt(weight, zero);
      // A vector the light reaches nowhere skips the BRDF (three square
      // roots and three divisions): the same sums as adding its zeros
      // (sphere-grid: 3-7 % off the frame, a light's cone or the spheres'
      // far sides covering whole vectors).
      if (hn::AllFalse(d, contributes)) {
        I.r = hn::MulAdd(hn::Set(d, light.L.x), zero, I.r);
        I.g = hn::MulAdd(hn::Set(d, light.L.y), zero, I.g);
        I.b = hn::MulAdd(hn::Set(d, light.L.z), zero, I.b);
        continue;
      }
      const Rgb<V> f = GltfPbr(t, nx, ny, nz, lx, ly, lz, vx, vy, vz, n_dot_l, n_dot_v);
      const V w = hn::Mul(weight, n_dot_l);
      I.r = hn::MulAdd(hn::Set(d, light.L.x), hn::IfThenElseZero(contributes, hn::Mul(w, f.r)), I.r);
      I.g = hn::MulAdd(hn::Set(d, light.L.y), hn::IfThenElseZero(contributes, hn::Mul(w, f.g)), I.g);
      I.b = hn::MulAdd(hn::Set(d, light.L.z), hn::IfThenElseZero(contributes, hn::Mul(w, f.b)), I.b);
    }
    hn::StoreU(I.r, d, batch.r + i);
    hn::StoreU(I.g, d, batch.g + i);
    hn::StoreU(I.b, d, batch.b + i);
  }
}

}  // namespace valgus::shading::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

// The entry point of this instruction set's copy, named by the includer:
// phong, blinn_phong and gltf_pbr (batch.cpp sends no other model here).
namespace valgus::shading {

void VALGUS_BATCH_ENTRY(ReflectionModel model, const SurfaceTerms& s, std::span<const PreparedLight> lights,
                        const glm::vec3& eye, const PointBatch& batch) {
  if (model == ReflectionModel::gltf_pbr) {
    if (batch.gltf)
      HWY_NAMESPACE::IlluminateGltfPbr<true>(s, lights.data(), lights.size(), eye, batch);
    else
      HWY_NAMESPACE::IlluminateGltfPbr<false>(s, lights.data(), lights.size(), eye, batch);
  } else if (model == ReflectionModel::blinn_phong) {
    HWY_NAMESPACE::Illuminate<true>(s, lights.data(), lights.size(), eye, batch);
  } else {
    HWY_NAMESPACE::Illuminate<false>(s, lights.data(), lights.size(), eye, batch);
  }
}

}  // namespace valgus::shading
