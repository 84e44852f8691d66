// The colour group kernel (color_group.h), written once with Highway and
// compiled once per instruction set by the color_group_*.cpp files (with
// -ffp-contract=off, as gouraud_color() rounds); VALGUS_COLOR_GROUP_ENTRY
// names this copy's entry point.
// No include guard: each including file compiles it for its own target.
#include <hwy/highway.h>

#include "raster/color_group.h"

#include <cstddef>

HWY_BEFORE_NAMESPACE();
namespace valgus::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

constexpr int kGroup = 16;
constexpr std::int32_t kEntryWords = sizeof(TileEntry) / 4;
static_assert(sizeof(TileEntry) % 4 == 0 && offsetof(TileEntry, plain_color) % 4 == 1);

// Pixels lx .. lx + 15 of the row (lx a multiple of 16), ids[0 .. 15] their
// ids: their colours to rgb[0 .. 47], or false as soon as an id names an
// entry of another kind.
HWY_INLINE bool ColorGroup(const TileEntry* entries, const std::uint32_t* ids, int lx, int ly, float* rgb,
                           bool all_plain) {
  const hn::CappedTag<float, kGroup> d;
  const hn::RebindToSigned<decltype(d)> di;
  const hn::RebindToUnsigned<decltype(d)> du;
  const int N = static_cast<int>(hn::Lanes(d));
  const auto* words = reinterpret_cast<const std::int32_t*>(entries);
  const auto* floats = reinterpret_cast<const float*>(entries);
  // The word holding plain_color (its second byte; the others are
  // back_face and padding).
  const std::int32_t* kind_word = words + offsetof(TileEntry, plain_color) / 4;
  const float* plane = floats + offsetof(TileEntry, color) / 4;
  constexpr int kC = offsetof(ColorPlanes, c) / 4, kGx = offsetof(ColorPlanes, gx) / 4, kGy = offsetof(ColorPlanes, gy) / 4;
  const auto empty_id = hn::Set(du, TileBuffers::kEmpty);
  const auto plain = hn::Set(di, 0x100), plain_mask = hn::Set(di, 0xFF00);
  const auto fy = hn::Set(d, float(ly)), one = hn::Set(d, 1.0f);
  for (int j = 0; j < kGroup; j += N) {
    const auto id = hn::LoadU(du, ids + j);
    const auto empty = hn::Eq(id, empty_id);
    if (hn::AllTrue(du, empty)) continue;
    const auto covered = hn::RebindMask(di, hn::Not(empty));
    // Empty lanes read entry 0 (there is one: some lane is covered).
    const auto base = hn::Mul(hn::IfThenElseZero(covered, hn::BitCast(di, id)), hn::Set(di, kEntryWords));
    if (!all_plain) {
      const auto kind = hn::And(hn::GatherIndex(di, kind_word, base), plain_mask);
      if (!hn::AllTrue(di, hn::Or(hn::RebindMask(di, empty), hn::Eq(kind, plain)))) return false;
    }
    const auto fx = hn::Iota(d, float(lx + j));  // exact: small integers
    // (c + gx fx) + gy fy, gouraud_color()'s order.
    const auto at = [&](int k) {
      const auto c = hn::GatherIndex(d, plane + kC + k, base);
      const auto gx = hn::GatherIndex(d, plane + kGx + k, base);
      const auto gy = hn::GatherIndex(d, plane + kGy + k, base);
      return hn::Add(hn::Add(c, hn::Mul(gx, fx)), hn::Mul(gy, fy));
    };
    const auto inv_q = hn::Div(one, at(3));
    hn::StoreInterleaved3(hn::Mul(at(0), inv_q), hn::Mul(at(1), inv_q), hn::Mul(at(2), inv_q), d, rgb + 3 * j);
  }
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
