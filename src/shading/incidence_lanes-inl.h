// What one light delivers at N points at once, the lane version of
// shading::incidence (light.h): the unit direction l towards the light and
// f_att * spot, for every kernel that lights or shadows a batch of points
// (batch_kernel.h, raster/shadow_lookup_kernel.h). Same formulas; l is the
// offset times 1 / d (incidence divides), and pow is exp(e log x), so a lane
// may differ from the scalar answer by an ulp or two.
// No include guard: each kernel file includes it once for its own target.
#include <hwy/highway.h>
#include <hwy/contrib/math/math-inl.h>

#include "shading/light.h"
#include "shading/whole_power.h"

#include <bit>

HWY_BEFORE_NAMESPACE();
namespace valgus::shading::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// max(x, 0)^e for e >= 0, with 0^0 = 1 as std::pow has it. A whole
// exponent (whole_power.h) is raised by products over its bits, left to
// right, with bases under `floor` = whole_power_floor(e) taken as 0; any
// other by exp(e log x).
template <class D, class V = hn::Vec<D>>
HWY_INLINE V PowClamped(D d, V x, float e, float floor) {
  if (e == 0.0f) return hn::Set(d, 1.0f);
  if (whole_power(e)) {
    const unsigned n = static_cast<unsigned>(e);
    // Also 0 where x <= 0 or is NaN (the comparison is false), as below.
    const V base = hn::IfThenElseZero(hn::Ge(x, hn::Set(d, floor)), hn::Max(x, hn::Zero(d)));
    V p = base;
    for (int bit = std::bit_width(n) - 2; bit >= 0; --bit) {
      p = hn::Mul(p, p);
      if ((n >> bit) & 1u) p = hn::Mul(p, base);
    }
    return p;
  }
  const V positive = hn::Max(x, hn::Set(d, 1e-30f));  // Log wants (0, inf)
  const V p = hn::Exp(d, hn::Mul(hn::Set(d, e), hn::Log(d, positive)));
  return hn::IfThenElseZero(hn::Gt(x, hn::Zero(d)), p);
}

template <class V>
HWY_INLINE V Dot(V ax, V ay, V az, V bx, V by, V bz) { return hn::MulAdd(ax, bx, hn::MulAdd(ay, by, hn::Mul(az, bz))); }

// shading::lit (light.h) in lanes: the light reaches the point and n.l > 0.
template <class V>
HWY_INLINE auto Lit(V n_dot_l, V scale) {
  const hn::DFromV<V> d;
  return hn::And(hn::Gt(n_dot_l, hn::Zero(d)), hn::Gt(scale, hn::Zero(d)));
}

// (lx, ly, lz) and scale for `light` at the points (px, py, pz).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void LightIncidence(D d, const PreparedLight& light, V px, V py, V pz, V& lx, V& ly, V& lz, V& scale) {
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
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
                                          light.exponent == 0.0f ? one : PowClamped(d, cos_angle, light.exponent, light.exponent_floor));
        scale = hn::Mul(scale, spot);
      }
    }
  }
}

}  // namespace valgus::shading::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();
