// glTF 2.0 metallic-roughness (gltf_pbr.h) for N points at once: the same
// composition, the same clamps and guards, term for term (GGX D, the
// height-correlated Smith visibility V, Schlick's weight, fresnel_mix and
// conductor_fresnel), with gltf_pbr.h's constants. What differs from the
// scalar code is only rounding: h is sum * (1 / |sum|) instead of three
// divisions, and the compiler may fuse a multiply and an add, so a lane may
// differ from the scalar answer by a few ulp (batch_test.cpp bounds it).
// No include guard: each kernel file includes it once for its own target,
// after incidence_lanes-inl.h (Dot).
#include <hwy/highway.h>

#include "shading/gltf_pbr.h"

HWY_BEFORE_NAMESPACE();
namespace valgus::shading::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class V>
struct Rgb {
  V r, g, b;
};

// The material of N points: baseColor, metallic and alpha = roughness^2.
template <class V>
struct GltfMaterialLanes {
  Rgb<V> base_color;
  V metallic, alpha;
};

// schlick_weight (fresnel.h): (1 - cos)^5 with 1 - cos clamped to [0, 1].
template <class V>
HWY_INLINE V SchlickWeight(V cos_i) {
  const hn::DFromV<V> d;
  const V m = hn::Clamp(hn::Sub(hn::Set(d, 1.0f), cos_i), hn::Zero(d), hn::Set(d, 1.0f));
  const V m2 = hn::Mul(m, m);
  return hn::Mul(hn::Mul(m2, m2), m);
}

// ggx_d (microfacet_distribution.h): alpha^2 / (pi t^2), t = cos^2 (alpha^2 - 1) + 1;
// 0 for cos <= 0 and where t is 0 (alpha = 0 at h = n).
template <class V>
HWY_INLINE V GgxD(V cos_h, V alpha) {
  const hn::DFromV<V> d;
  const V a2 = hn::Mul(alpha, alpha);
  const V t = hn::MulAdd(hn::Mul(cos_h, cos_h), hn::Sub(a2, hn::Set(d, 1.0f)), hn::Set(d, 1.0f));
  const V D = hn::Div(a2, hn::Mul(hn::Set(d, kPi), hn::Mul(t, t)));
  return hn::IfThenElseZero(hn::And(hn::Gt(cos_h, hn::Zero(d)), hn::Gt(t, hn::Zero(d))), D);
}

// gltf_visibility (gltf_pbr.h): 0.5 / ((n.l) sqrt((n.v)^2 (1 - a^2) + a^2) + (n.v) sqrt((n.l)^2 (1 - a^2) + a^2)),
// 0 where the denominator is 0.
template <class V>
HWY_INLINE V GltfVisibility(V n_dot_l, V n_dot_v, V alpha) {
  const hn::DFromV<V> d;
  const V a2 = hn::Mul(alpha, alpha), one_minus_a2 = hn::Sub(hn::Set(d, 1.0f), a2);
  const V ggx_v = hn::Mul(n_dot_l, hn::Sqrt(hn::MulAdd(hn::Mul(n_dot_v, n_dot_v), one_minus_a2, a2)));
  const V ggx_l = hn::Mul(n_dot_v, hn::Sqrt(hn::MulAdd(hn::Mul(n_dot_l, n_dot_l), one_minus_a2, a2)));
  const V sum = hn::Add(ggx_v, ggx_l);
  return hn::IfThenElseZero(hn::Gt(sum, hn::Zero(d)), hn::Div(hn::Set(d, 0.5f), sum));
}

// glm::mix(x, y, a) = x (1 - a) + y a.
template <class V>
HWY_INLINE V Mix(V x, V y, V a) {
  const hn::DFromV<V> d;
  return hn::MulAdd(y, a, hn::Mul(x, hn::Sub(hn::Set(d, 1.0f), a)));
}

// gltf_pbr (gltf_pbr.h) at lit points (n.l > 0): n, l, v unit; n_dot_l the
// raw n.l, n_dot_v = clamp(n.v, 0, 1) (the same for every light).
template <class V>
HWY_INLINE Rgb<V> GltfPbr(const GltfMaterialLanes<V>& t, V nx, V ny, V nz, V lx, V ly, V lz, V vx, V vy, V vz,
                          V n_dot_l_raw, V n_dot_v) {
  const hn::DFromV<V> d;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  const V n_dot_l = hn::Clamp(n_dot_l_raw, zero, one);
  // h = normalize(l + v), n where l = -v.
  const V sx = hn::Add(lx, vx), sy = hn::Add(ly, vy), sz = hn::Add(lz, vz);
  const V len = hn::Sqrt(Dot(sx, sy, sz, sx, sy, sz));
  const auto has_h = hn::Gt(len, zero);
  const V inv_len = hn::Div(one, len);
  const V hx = hn::IfThenElse(has_h, hn::Mul(sx, inv_len), nx);
  const V hy = hn::IfThenElse(has_h, hn::Mul(sy, inv_len), ny);
  const V hz = hn::IfThenElse(has_h, hn::Mul(sz, inv_len), nz);
  const V n_dot_h = hn::Clamp(Dot(nx, ny, nz, hx, hy, hz), zero, one);
  const V v_dot_h = Dot(vx, vy, vz, hx, hy, hz);
  const V specular_brdf = hn::Mul(GltfVisibility(n_dot_l, n_dot_v, t.alpha), GgxD(n_dot_h, t.alpha));
  const V weight = SchlickWeight(hn::Abs(v_dot_h));
  // fresnel_mix's reflectance of the dielectric layer, F0 = 0.04.
  const V fr = hn::MulAdd(hn::Set(d, 1.0f - kGltfDielectricF0), weight, hn::Set(d, kGltfDielectricF0));
  auto channel = [&](V base_color) {
    // conductor_fresnel: specular_brdf (f0 + (1 - f0) weight), f0 = baseColor.
    const V metal = hn::Mul(specular_brdf, hn::MulAdd(hn::Sub(one, base_color), weight, base_color));
    const V dielectric = Mix(hn::Div(base_color, hn::Set(d, kPi)), specular_brdf, fr);
    return Mix(dielectric, metal, t.metallic);
  };
  return {channel(t.base_color.r), channel(t.base_color.g), channel(t.base_color.b)};
}

}  // namespace valgus::shading::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();
