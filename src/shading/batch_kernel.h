// The batch-lighting kernel, written once with Highway and compiled once per
// instruction set by the batch_*.cpp files (static dispatch: each file is
// built with its own -m flags, and batch.cpp picks one at run time). We do
// not use Highway's own dynamic dispatch because libhwy's start-up code runs
// rdtscp, which valgrind cannot execute, and callgrind is our profiler.
// No include guard: each including file compiles it for its own target and
// names its entry point with VALGUS_BATCH_ENTRY.
#include <hwy/highway.h>
#include <hwy/contrib/math/math-inl.h>

#include "shading/batch.h"

HWY_BEFORE_NAMESPACE();
namespace valgus::shading::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<float>;
using V = hn::Vec<D>;

// max(x, 0)^e for e >= 0, with 0^0 = 1 as std::pow has it.
HWY_INLINE V PowClamped(D d, V x, float e) {
  if (e == 0.0f) return hn::Set(d, 1.0f);
  const V positive = hn::Max(x, hn::Set(d, 1e-30f));  // Log wants (0, inf)
  const V p = hn::Exp(d, hn::Mul(hn::Set(d, e), hn::Log(d, positive)));
  return hn::IfThenElseZero(hn::Gt(x, hn::Zero(d)), p);
}

HWY_INLINE V Dot(V ax, V ay, V az, V bx, V by, V bz) { return hn::MulAdd(ax, bx, hn::MulAdd(ay, by, hn::Mul(az, bz))); }

template <bool kBlinn>
void Illuminate(const SurfaceTerms& s, const PreparedLight* lights, std::size_t light_count, const glm::vec3& eye,
                const PointBatch& batch) {
  const D d;
  const std::size_t N = hn::Lanes(d);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f), two = hn::Set(d, 2.0f);
  for (std::size_t i = 0; i < batch.count; i += N) {
    const V px = hn::LoadU(d, batch.px + i), py = hn::LoadU(d, batch.py + i), pz = hn::LoadU(d, batch.pz + i);
    const V nx = hn::LoadU(d, batch.nx + i), ny = hn::LoadU(d, batch.ny + i), nz = hn::LoadU(d, batch.nz + i);
    // v = normalize(eye - p)
    V vx = hn::Sub(hn::Set(d, eye.x), px), vy = hn::Sub(hn::Set(d, eye.y), py), vz = hn::Sub(hn::Set(d, eye.z), pz);
    const V inv_v = hn::Div(one, hn::Sqrt(Dot(vx, vy, vz, vx, vy, vz)));
    vx = hn::Mul(vx, inv_v);
    vy = hn::Mul(vy, inv_v);
    vz = hn::Mul(vz, inv_v);
    V r = hn::Set(d, s.base.x), g = hn::Set(d, s.base.y), b = hn::Set(d, s.base.z);
    for (std::size_t k = 0; k < light_count; ++k) {
      const PreparedLight& light = lights[k];
      V lx, ly, lz, scale;
      if (light.type == LightType::directional) {
        lx = hn::Set(d, light.to_light.x);
        ly = hn::Set(d, light.to_light.y);
        lz = hn::Set(d, light.to_light.z);
        scale = one;
      } else {
        lx = hn::Sub(hn::Set(d, light.position.x), px);
        ly = hn::Sub(hn::Set(d, light.position.y), py);
        lz = hn::Sub(hn::Set(d, light.position.z), pz);
        const V dist = hn::Sqrt(Dot(lx, ly, lz, lx, ly, lz));
        const auto at_light = hn::Eq(dist, zero);
        const V inv = hn::Div(one, dist);
        lx = hn::Mul(lx, inv);
        ly = hn::Mul(ly, inv);
        lz = hn::Mul(lz, inv);
        if (light.gltf) {
          // gltf_distance_falloff and gltf_cone_falloff (light.h).
          const V d2 = hn::Mul(dist, dist);
          const V window = hn::Min(one, hn::Max(zero, hn::NegMulAdd(hn::Mul(d2, d2), hn::Set(d, light.inv_range4), one)));
          scale = hn::IfThenZeroElse(at_light, hn::Div(window, d2));
          if (light.type == LightType::spot) {
            const V cos_angle = hn::Neg(Dot(lx, ly, lz, hn::Set(d, light.spot_axis.x), hn::Set(d, light.spot_axis.y),
                                            hn::Set(d, light.spot_axis.z)));
            const V t = hn::Min(one, hn::Max(zero, hn::MulAdd(cos_angle, hn::Set(d, light.cone_scale),
                                                               hn::Set(d, light.cone_offset))));
            scale = hn::Mul(scale, hn::Mul(t, t));
          }
        } else {
          const glm::vec3 c = light.attenuation;
          const V denominator = hn::MulAdd(dist, hn::MulAdd(dist, hn::Set(d, c.z), hn::Set(d, c.y)), hn::Set(d, c.x));
          scale = hn::IfThenElse(hn::Le(denominator, one), one, hn::Div(one, denominator));
          scale = hn::IfThenZeroElse(at_light, scale);
          if (light.type == LightType::spot) {
            const V cos_angle = hn::Neg(Dot(lx, ly, lz, hn::Set(d, light.spot_axis.x), hn::Set(d, light.spot_axis.y),
                                            hn::Set(d, light.spot_axis.z)));
            const V spot = hn::IfThenElseZero(hn::Ge(cos_angle, hn::Set(d, light.cos_cutoff)),
                                              light.exponent == 0.0f ? one : PowClamped(d, cos_angle, light.exponent));
            scale = hn::Mul(scale, spot);
          }
        }
      }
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
      const V spec = PowClamped(d, cos_spec, s.n);
      // Lit only where n.l > 0 and the light reaches the point.
      const auto lit = hn::And(hn::Gt(n_dot_l, zero), hn::Gt(scale, zero));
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

}  // namespace valgus::shading::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

// The entry point of this instruction set's copy, named by the includer.
namespace valgus::shading {

void VALGUS_BATCH_ENTRY(bool blinn, const SurfaceTerms& s, std::span<const PreparedLight> lights,
                        const glm::vec3& eye, const PointBatch& batch) {
  if (blinn)
    HWY_NAMESPACE::Illuminate<true>(s, lights.data(), lights.size(), eye, batch);
  else
    HWY_NAMESPACE::Illuminate<false>(s, lights.data(), lights.size(), eye, batch);
}

}  // namespace valgus::shading
