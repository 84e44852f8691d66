// Exact 32-bit edge functions for Highway kernels: the setup kernel's
// small-triangle test and the rasterizer's batch of small triangles make
// the same integer decisions as raster_triangle.h for triangles whose
// vertices lie within 128 pixels of each other (|E| < 2^31).
// No include guard: each kernel file compiles it for its own target.
#include <hwy/highway.h>

#include "raster/raster_triangle.h"
#include "raster/transpose_kernel.h"

#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace valgus::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DI = hn::ScalableTag<std::int32_t>;
using DU = hn::RebindToUnsigned<DI>;
using VI = hn::Vec<DI>;
using MI = hn::Mask<DI>;

// Twice the signed area, or an edge function: (by - ay)(px - ax) - (bx - ax)(py - ay).
HWY_INLINE VI EdgeFunction(VI ax, VI ay, VI bx, VI by, VI px, VI py) {
  return hn::Sub(hn::Mul(hn::Sub(by, ay), hn::Sub(px, ax)), hn::Mul(hn::Sub(bx, ax), hn::Sub(py, ay)));
}

// Edge p -> q at the centre (ox, oy) with the fill rule's bias, and its
// steps one pixel right and one down: the rasterizer's test, in 32 bits.
struct EdgeSteps {
  VI e, sx, sy;
};
HWY_INLINE EdgeSteps Steps(DI di, VI px, VI py, VI qx, VI qy, VI ox, VI oy) {
  const VI dx = hn::Sub(qx, px), dy = hn::Sub(qy, py);
  const VI zero = hn::Zero(di);
  const MI top_left = hn::Or(hn::Gt(dy, zero), hn::And(hn::Eq(dy, zero), hn::Lt(dx, zero)));
  const VI bias = hn::IfThenZeroElse(top_left, hn::Set(di, -1));
  return {hn::Add(EdgeFunction(px, py, qx, qy, ox, oy), bias), hn::ShiftLeft<kSubpixelBits>(dy),
          hn::Neg(hn::ShiftLeft<kSubpixelBits>(dx))};
}

// Window x and y of the vertices `index` (ScreenVertex is four 32-bit
// words, x and y the first two): one 64-bit gather per pair of lanes
// instead of one 32-bit gather for each.
HWY_INLINE void Corner(DI di, const std::int32_t* words, VI index, VI& x, VI& y) {
#if HWY_TARGET == HWY_SCALAR
  const VI at = hn::ShiftLeft<2>(index);
  x = hn::GatherIndex(di, words, at);
  y = hn::GatherIndex(di, words + 1, at);
#else
  const hn::Repartition<std::int64_t, DI> d64;
  const hn::Half<DI> dh;
  const auto pairs = reinterpret_cast<const std::int64_t*>(words);
  // Byte offsets 16 i, in 64 bits.
  const auto offset = [&](auto half) { return hn::ShiftLeft<4>(hn::PromoteTo(d64, half)); };
  const auto lo = hn::BitCast(di, hn::GatherOffset(d64, pairs, offset(hn::LowerHalf(dh, index))));
  const auto hi = hn::BitCast(di, hn::GatherOffset(d64, pairs, offset(hn::UpperHalf(dh, index))));
  x = hn::ConcatEven(di, hi, lo);
  y = hn::ConcatOdd(di, hi, lo);
#endif
}

#if HWY_TARGET == HWY_AVX2
// Corner() for eight lanes whose vertex indices are index[l * stride]:
// each vertex's record loaded whole and transposed (transpose_kernel.h),
// instead of gathering; x and y are its first two words.
HWY_INLINE void CornerRecords(DI di, const std::int32_t* words, const std::uint32_t* index, int stride, VI& x, VI& y) {
  VI col[4];
  LoadRecords8(di, [&](int l) { return words + 4 * index[l * stride]; }, col);
  x = col[0], y = col[1];
}
#endif

}  // namespace valgus::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();
