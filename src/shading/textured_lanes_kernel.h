// gltf_textured_lanes (textured_lanes.h), written once with Highway and
// compiled once per instruction set by the textured_lanes_*.cpp files (with
// -ffp-contract=off, as textured_surface.cpp rounds each product and sum);
// VALGUS_TEXTURED_LANES_ENTRY names this copy's entry point. No include
// guard: each including file compiles it for its own target.
#include <hwy/highway.h>

#include "shading/textured_lanes.h"

HWY_BEFORE_NAMESPACE();
namespace valgus::shading::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<float>;
using V = hn::Vec<D>;

// (a.x b.x + a.y b.y) + a.z b.z: glm::dot of two vec3.
HWY_INLINE V Dot(V ax, V ay, V az, V bx, V by, V bz) {
  return hn::Add(hn::Add(hn::Mul(ax, bx), hn::Mul(ay, by)), hn::Mul(az, bz));
}

void Combine(const GltfTexturedLanes& p) {
  const D d;
  const int lanes = static_cast<int>(hn::Lanes(d));
  const V one = hn::Set(d, 1.0f), zero = hn::Zero(d);
  for (int i = 0; i < p.count; i += lanes) {
    const auto at = [&](const float* a) { return hn::LoadU(d, a + i); };
    const auto put = [&](float* a, V v) { hn::StoreU(v, d, a + i); };
    // Base colour: COLOR_0 x texel, alpha x baseColorFactor.a.
    V r = at(p.color[0]), g = at(p.color[1]), b = at(p.color[2]), a = at(p.color[3]);
    if (const float* const* m = p.map[0]) {
      r = hn::Mul(r, at(m[0])), g = hn::Mul(g, at(m[1])), b = hn::Mul(b, at(m[2])), a = hn::Mul(a, at(m[3]));
    }
    put(p.coverage, hn::Mul(a, hn::Set(d, p.alpha_factor)));
    put(p.gltf[0], hn::Mul(hn::Set(d, p.base_color_factor.x), r));
    put(p.gltf[1], hn::Mul(hn::Set(d, p.base_color_factor.y), g));
    put(p.gltf[2], hn::Mul(hn::Set(d, p.base_color_factor.z), b));
    // Metallic-roughness: G roughness, B metallic.
    if (const float* const* m = p.map[1]) {
      const V roughness = hn::Mul(hn::Set(d, p.roughness), at(m[1]));
      put(p.gltf[3], hn::Mul(hn::Set(d, p.metallic), at(m[2])));
      put(p.gltf[4], hn::Mul(roughness, roughness));
    } else {
      put(p.gltf[3], hn::Set(d, p.metallic_constant));
      put(p.gltf[4], hn::Set(d, p.alpha_constant));
    }
    // k_a A x occlusion + emission.
    V occlusion = one;
    if (const float* const* m = p.map[3])
      occlusion = hn::Add(one, hn::Mul(hn::Set(d, p.occlusion_strength), hn::Sub(at(m[0]), one)));
    V er = hn::Set(d, p.emission.x), eg = hn::Set(d, p.emission.y), eb = hn::Set(d, p.emission.z);
    if (const float* const* m = p.map[4]) er = hn::Mul(er, at(m[0])), eg = hn::Mul(eg, at(m[1])), eb = hn::Mul(eb, at(m[2]));
    put(p.gltf[5], hn::Add(hn::Mul(hn::Set(d, p.ambient_term.x), occlusion), er));
    put(p.gltf[6], hn::Add(hn::Mul(hn::Set(d, p.ambient_term.y), occlusion), eg));
    put(p.gltf[7], hn::Add(hn::Mul(hn::Set(d, p.ambient_term.z), occlusion), eb));
    // The normal map (mapped_normal).
    V nx = at(p.n[0]), ny = at(p.n[1]), nz = at(p.n[2]);
    if (const float* const* m = p.map[2]) {
      const V two = hn::Set(d, 2.0f);
      const V cx = hn::Sub(hn::Mul(two, at(m[0])), one), cy = hn::Sub(hn::Mul(two, at(m[1])), one);
      const V cz = hn::Sub(hn::Mul(two, at(m[2])), one);
      const V tx0 = at(p.tangent[0]), ty0 = at(p.tangent[1]), tz0 = at(p.tangent[2]);
      const V nt = Dot(nx, ny, nz, tx0, ty0, tz0);
      const V rx = hn::Sub(tx0, hn::Mul(nx, nt)), ry = hn::Sub(ty0, hn::Mul(ny, nt)), rz = hn::Sub(tz0, hn::Mul(nz, nt));
      const V len = hn::Sqrt(Dot(rx, ry, rz, rx, ry, rz));
      const V tx = hn::Div(rx, len), ty = hn::Div(ry, len), tz = hn::Div(rz, len);
      const V sign = hn::IfThenElse(hn::Lt(at(p.tangent[3]), zero), hn::Set(d, -1.0f), one);
      const V bx = hn::Mul(sign, hn::Sub(hn::Mul(ny, tz), hn::Mul(ty, nz)));
      const V by = hn::Mul(sign, hn::Sub(hn::Mul(nz, tx), hn::Mul(tz, nx)));
      const V bz = hn::Mul(sign, hn::Sub(hn::Mul(nx, ty), hn::Mul(tx, ny)));
      const V sx = hn::Mul(cx, hn::Set(d, p.normal_scale)), sy = hn::Mul(cy, hn::Set(d, p.normal_scale));
      const V mx = hn::Add(hn::Add(hn::Mul(tx, sx), hn::Mul(bx, sy)), hn::Mul(nx, cz));
      const V my = hn::Add(hn::Add(hn::Mul(ty, sx), hn::Mul(by, sy)), hn::Mul(ny, cz));
      const V mz = hn::Add(hn::Add(hn::Mul(tz, sx), hn::Mul(bz, sy)), hn::Mul(nz, cz));
      const V m_len = hn::Sqrt(Dot(mx, my, mz, mx, my, mz));
      // No usable tangent, or a zero mapped normal: the interpolated one.
      const auto keep = hn::And(hn::Gt(len, zero), hn::Gt(m_len, zero));
      nx = hn::IfThenElse(keep, hn::Div(mx, m_len), nx);
      ny = hn::IfThenElse(keep, hn::Div(my, m_len), ny);
      nz = hn::IfThenElse(keep, hn::Div(mz, m_len), nz);
    }
    const V flip = at(p.flip);  // -n is -1 x n, bit for bit
    put(p.out_n[0], hn::Mul(nx, flip)), put(p.out_n[1], hn::Mul(ny, flip)), put(p.out_n[2], hn::Mul(nz, flip));
  }
}

}  // namespace valgus::shading::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

namespace valgus::shading {
void VALGUS_TEXTURED_LANES_ENTRY(const GltfTexturedLanes& points) { HWY_NAMESPACE::Combine(points); }
}  // namespace valgus::shading
