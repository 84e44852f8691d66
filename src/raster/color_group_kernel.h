// The colour group kernel (color_group.h), written once with Highway and
// compiled once per instruction set by the color_group_*.cpp files (with
// -ffp-contract=off, as gouraud_color() rounds); VALGUS_COLOR_GROUP_ENTRY
// names this copy's entry point.
// No include guard: each including file compiles it for its own target.
#include <hwy/highway.h>

#include "raster/color_group.h"
#include "raster/transpose_kernel.h"

HWY_BEFORE_NAMESPACE();
namespace valgus::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

constexpr int kGroup = 16;

// One pixel's planes' values (Q r, Q g, Q b, Q) at (fx, fy): (c + gx fx) +
// gy fy, gouraud_color()'s order.
HWY_INLINE float PlaneAt(const ColorPlanes& p, int k, float fx, float fy) {
  return p.c[k] + p.gx[k] * fx + p.gy[k] * fy;
}

#if HWY_TARGET != HWY_SCALAR
// Row r of ColorGroup's transposition: pixel lo's (Q r, Q g, Q b, Q) at
// (fx, fy), and with two 128-bit blocks pixel hi's (4 pixels on) in the
// upper one. (A template, so that only the branch for the target's width
// is compiled.)
template <class D, class V = hn::Vec<D>>
HWY_INLINE V PlaneRow(D d, const ColorPlanes& lo, const ColorPlanes& hi, float fx, V fy) {
  if constexpr (hn::MaxLanes(D()) == 8) {
    const hn::FixedTag<float, 4> d4;
    const auto two = [&](const float* a, const float* b) { return hn::Combine(d, hn::LoadU(d4, b), hn::LoadU(d4, a)); };
    const V vfx = hn::Combine(d, hn::Set(d4, fx + 4.0f), hn::Set(d4, fx));
    return hn::Add(hn::Add(two(lo.c, hi.c), hn::Mul(two(lo.gx, hi.gx), vfx)), hn::Mul(two(lo.gy, hi.gy), fy));
  } else {
    const V vfx = hn::Set(d, fx);
    return hn::Add(hn::Add(hn::LoadU(d, lo.c), hn::Mul(hn::LoadU(d, lo.gx), vfx)), hn::Mul(hn::LoadU(d, lo.gy), fy));
  }
}
#endif

// Pixels lx .. lx + 15 of the row (lx a multiple of 16), ids[0 .. 15] their
// ids: their colours to rgb[0 .. 47], or false as soon as an id names an
// entry of another kind. An empty pixel reads entry 0 (there is one: the
// caller has entries), its colour unspecified.
//
// Each pixel's planes are loaded as three 4-float vectors (r g b Q), two
// pixels to a 256-bit vector (pixels i and i + 4 of the eight, one per
// 128-bit block), evaluated, then transposed within the blocks into R, G,
// B and Q of eight pixels, which take one division. Gathering each plane
// lane by lane instead, twelve gathers of eight, took three times its
// share of the instructions in time on AMD's Zen 2 (docs/performance.md,
// row 69).
HWY_INLINE bool ColorGroup(const TileEntry* entries, const std::uint32_t* ids, int lx, int ly, float* rgb,
                           bool all_plain) {
  const auto entry = [&](int i) -> const TileEntry& {
    return entries[ids[i] == TileBuffers::kEmpty ? 0 : ids[i]];
  };
  if (!all_plain)
    for (int i = 0; i < kGroup; ++i)
      if (ids[i] != TileBuffers::kEmpty && !entries[ids[i]].plain_color) return false;
  const float fy = float(ly);
#if HWY_TARGET == HWY_SCALAR
  for (int i = 0; i < kGroup; ++i) {
    const ColorPlanes& p = entry(i).color;
    const float fx = float(lx + i), inv_q = 1.0f / PlaneAt(p, 3, fx, fy);
    for (int k = 0; k < 3; ++k) rgb[3 * i + k] = PlaneAt(p, k, fx, fy) * inv_q;
  }
#else
  const hn::CappedTag<float, 8> d;
  const hn::RebindToUnsigned<decltype(d)> du;
  constexpr int N = static_cast<int>(hn::MaxLanes(d));
  static_assert(N == 4 || N == 8, "one or two 128-bit blocks");
  const auto empty_id = hn::Set(du, TileBuffers::kEmpty);
  const auto vfy = hn::Set(d, fy), one = hn::Set(d, 1.0f);
  for (int j = 0; j < kGroup; j += N) {
    if (hn::AllTrue(du, hn::Eq(hn::LoadU(du, ids + j), empty_id))) continue;
    // Row r: pixel j + r's (Q r, Q g, Q b, Q), and pixel j + r + 4's in the
    // upper block.
    hn::Vec<decltype(d)> row[4];
    for (int r = 0; r < 4; ++r)
      row[r] = PlaneRow(d, entry(j + r).color, entry(N == 8 ? j + r + 4 : j + r).color, float(lx + j + r), vfy);
    hn::Vec<decltype(d)> rgbq[4];
    TransposeBlocks4(d, row, rgbq);
    const auto inv_q = hn::Div(one, rgbq[3]);
    hn::StoreInterleaved3(hn::Mul(rgbq[0], inv_q), hn::Mul(rgbq[1], inv_q), hn::Mul(rgbq[2], inv_q), d, rgb + 3 * j);
  }
#endif
  return true;
}

std::uint32_t ColorGroups(const TileEntry* entries, const std::uint32_t* ids, int width, int ly, float* rgb,
                          bool all_plain) {
  std::uint32_t coloured = 0;
  for (int lx = 0; lx < width; lx += kGroup)
    if (ColorGroup(entries, ids + lx, lx, ly, rgb + 3 * lx, all_plain)) coloured |= 1u << (lx / kGroup);
  return coloured;
}

}  // namespace valgus::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

namespace valgus::raster {

std::uint32_t VALGUS_COLOR_GROUP_ENTRY(const TileEntry* entries, const std::uint32_t* ids, int width, int ly,
                                       float* rgb, bool all_plain) {
  return HWY_NAMESPACE::ColorGroups(entries, ids, width, ly, rgb, all_plain);
}

}  // namespace valgus::raster
