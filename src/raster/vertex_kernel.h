// The vertex-block kernel, written once with Highway and compiled once per
// instruction set by the vertex_block_*.cpp files (as shading/batch_kernel.h
// is); VALGUS_VERTEX_ENTRY names this copy's entry point.
// No include guard: each including file compiles it for its own target.
#include <hwy/highway.h>

#include "raster/clip.h"
#include "raster/transform.h"
#include "raster/vertex_block.h"

#include <cstring>

HWY_BEFORE_NAMESPACE();
namespace valgus::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<D>;
using V = hn::Vec<D>;

// Row r of m applied to (x, y, z, w): m[0][r] x + m[1][r] y + m[2][r] z + m[3][r] w.
template <typename M>
HWY_INLINE V Row(D d, const M& m, int r, V x, V y, V z) {
  V out = hn::Mul(hn::Set(d, m[0][r]), x);
  out = hn::MulAdd(hn::Set(d, m[1][r]), y, out);
  return hn::MulAdd(hn::Set(d, m[2][r]), z, out);
}

// Lanes [0, N) of one vector: positions p and normals n (AoS, N each) in,
// outputs written for all N lanes.
HWY_INLINE void Lanes(const VertexBlock& b, const float* p, const float* n, ScreenVertex* screen, float* world_p,
                      float* world_n, int lit_offset) {
  const D d;
  const DI di;
  V x, y, z, nx, ny, nz;
  hn::LoadInterleaved3(d, p, x, y, z);
  hn::LoadInterleaved3(d, n, nx, ny, nz);
  const glm::mat4& mvp = *b.mvp;
  const V cx = hn::Add(Row(d, mvp, 0, x, y, z), hn::Set(d, mvp[3][0]));
  const V cy = hn::Add(Row(d, mvp, 1, x, y, z), hn::Set(d, mvp[3][1]));
  const V cz = hn::Add(Row(d, mvp, 2, x, y, z), hn::Set(d, mvp[3][2]));
  const V cw = hn::Add(Row(d, mvp, 3, x, y, z), hn::Set(d, mvp[3][3]));
  // outcode(): near, far, -x, +x, -y, +y of the guard band.
  const V g = hn::Mul(hn::Set(d, kGuardBand), cw);
  auto bit = [&](auto mask, int value) { return hn::IfThenElseZero(hn::RebindMask(di, mask), hn::Set(di, value)); };
  const auto code = hn::Or(hn::Or(hn::Or(bit(hn::Lt(cz, hn::Neg(cw)), 1), bit(hn::Gt(cz, cw), 2)),
                                  hn::Or(bit(hn::Lt(cx, hn::Neg(g)), 4), bit(hn::Gt(cx, g), 8))),
                           hn::Or(bit(hn::Lt(cy, hn::Neg(g)), 16), bit(hn::Gt(cy, g), 32)));
  // project(): perspective divide, viewport, snap to 1/256 pixel.
  const V half = hn::Set(d, 0.5f);
  const V inv_w = hn::Div(hn::Set(d, 1.0f), cw);
  const V wx = hn::Mul(hn::MulAdd(hn::Mul(cx, inv_w), half, half), hn::Set(d, float(b.width)));
  const V wy = hn::Mul(hn::NegMulAdd(hn::Mul(cy, inv_w), half, half), hn::Set(d, float(b.height)));
  const V wz = hn::MulAdd(hn::Mul(cz, inv_w), half, half);
  const auto inside = hn::RebindMask(d, hn::Eq(code, hn::Zero(di)));
  const V sub = hn::Set(d, float(kSubpixel));
  // Outside vertices are clipped instead: x the marker kOutsideX, y the
  // outcode (ScreenVertex), z and 1/w zero.
  const auto X = hn::IfThenElse(hn::RebindMask(di, inside), hn::NearestInt(hn::Mul(wx, sub)), hn::Set(di, kOutsideX));
  const auto Y = hn::IfThenElse(hn::RebindMask(di, inside), hn::NearestInt(hn::IfThenElseZero(inside, hn::Mul(wy, sub))), code);
  // ScreenVertex is x, y, z, 1/w in four 32-bit words: the lanes interleaved.
  static_assert(sizeof(ScreenVertex) == 4 * sizeof(float));
  hn::StoreInterleaved4(hn::BitCast(d, X), hn::BitCast(d, Y), hn::IfThenElseZero(inside, wz),
                        hn::IfThenElseZero(inside, inv_w), d, reinterpret_cast<float*>(screen));

  const glm::mat4& m = *b.model;
  const V px = hn::Add(Row(d, m, 0, x, y, z), hn::Set(d, m[3][0]));
  const V py = hn::Add(Row(d, m, 1, x, y, z), hn::Set(d, m[3][1]));
  const V pz = hn::Add(Row(d, m, 2, x, y, z), hn::Set(d, m[3][2]));
  const glm::mat3& nm = *b.normal_matrix;
  V wnx = Row(d, nm, 0, nx, ny, nz), wny = Row(d, nm, 1, nx, ny, nz), wnz = Row(d, nm, 2, nx, ny, nz);
  const V inv_len = hn::Div(hn::Set(d, 1.0f), hn::Sqrt(hn::MulAdd(wnx, wnx, hn::MulAdd(wny, wny, hn::Mul(wnz, wnz)))));
  wnx = hn::Mul(wnx, inv_len);
  wny = hn::Mul(wny, inv_len);
  wnz = hn::Mul(wnz, inv_len);
  if (world_p) hn::StoreInterleaved3(px, py, pz, d, world_p);
  if (world_n) hn::StoreInterleaved3(wnx, wny, wnz, d, world_n);
  if (b.lit) {
    hn::StoreU(px, d, b.lit->px + lit_offset);
    hn::StoreU(py, d, b.lit->py + lit_offset);
    hn::StoreU(pz, d, b.lit->pz + lit_offset);
    hn::StoreU(wnx, d, b.lit->nx + lit_offset);
    hn::StoreU(wny, d, b.lit->ny + lit_offset);
    hn::StoreU(wnz, d, b.lit->nz + lit_offset);
  }
}

void Transform(const VertexBlock& b) {
  const D d;
  const int N = static_cast<int>(hn::Lanes(d));
  const float* p = &b.positions[0].x;
  const float* n = &b.normals[0].x;
  int i = 0;
  for (; i + N <= b.count; i += N)
    Lanes(b, p + 3 * i, n + 3 * i, b.screen + i, b.world_position ? &b.world_position[i].x : nullptr,
          b.world_normal ? &b.world_normal[i].x : nullptr, i);
  if (i == b.count) return;
  // The last, partial vector: run on padded copies, keep the valid lanes.
  const int rest = b.count - i;
  alignas(64) float tp[16 * 3] = {}, tn[16 * 3] = {}, twp[16 * 3] = {}, twn[16 * 3] = {};
  for (int k = 0; k < 3 * rest; ++k) tp[k] = p[3 * i + k], tn[k] = n[3 * i + k];
  for (int k = rest; k < N; ++k) tn[3 * k + 2] = 1.0f;  // unit normals in the padding
  ScreenVertex ts[16] = {};  // written through a float pointer by Lanes()
  Lanes(b, tp, tn, ts, twp, twn, i);
  for (int k = 0; k < rest; ++k) {
    b.screen[i + k] = ts[k];
    if (b.world_position) b.world_position[i + k] = {twp[3 * k], twp[3 * k + 1], twp[3 * k + 2]};
    if (b.world_normal) b.world_normal[i + k] = {twn[3 * k], twn[3 * k + 1], twn[3 * k + 2]};
  }
}

}  // namespace valgus::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

namespace valgus::raster {

void VALGUS_VERTEX_ENTRY(const VertexBlock& block) { HWY_NAMESPACE::Transform(block); }

}  // namespace valgus::raster
