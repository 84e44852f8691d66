// The sRGB encoding kernel, written once with Highway and compiled once per
// instruction set by the srgb_rows_*.cpp files (as vertex_kernel.h is);
// VALGUS_SRGB_ENTRY names this copy's entry point. It is the exact table
// lookup of image/srgb_code.h with gathers, N values at a time. (Computing
// the curve with Exp and Log and falling back to the table near code
// boundaries was tried and measured slower.)
// No include guard: each including file compiles it for its own target.
#include <hwy/highway.h>

#include "image/srgb_code.h"
#include "raster/srgb_rows.h"

HWY_BEFORE_NAMESPACE();
namespace valgus::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void Encode(const SrgbCodeTable& table, const float* in, std::size_t n, std::uint8_t* out) {
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  const hn::Rebind<std::uint8_t, decltype(d)> d8;
  const std::size_t N = hn::Lanes(d);
  const auto zero = hn::Zero(d);
  const auto below_one = hn::Set(d, 0x1.fffffep-1f);  // every value >= 1 has code 255
  const auto one = hn::Set(di, 1);
  const auto low_mask = hn::Set(di, SrgbCodeTable::kLowMask), step_mask = hn::Set(di, SrgbCodeTable::kStepMask);
  const auto* ranges = reinterpret_cast<const std::int32_t*>(table.ranges());
  const auto encode = [&](std::size_t i) {
    auto x = hn::LoadU(d, in + i);
    x = hn::Min(hn::IfThenElse(hn::Gt(x, zero), x, zero), below_one);  // NaN and negatives to 0
    const auto bits = hn::BitCast(di, x);
    const auto range = hn::ShiftRight<SrgbCodeTable::kShift>(bits);
#if HWY_TARGET == HWY_AVX2
    // Eight scalar loads instead of a gather: on AMD's Zen 2 a gather of
    // eight costs more than its loads (docs/performance.md, rows 74-75).
    alignas(32) std::int32_t at[8];
    hn::Store(range, di, at);
    const auto entry = hn::Vec<decltype(di)>{_mm256_setr_epi32(
        ranges[at[0]], ranges[at[1]], ranges[at[2]], ranges[at[3]], ranges[at[4]], ranges[at[5]], ranges[at[6]], ranges[at[7]])};
#else
    const auto entry = hn::GatherIndex(di, ranges, range);
#endif
    const auto before_step = hn::Lt(hn::And(bits, low_mask), hn::And(entry, step_mask));  // both below 2^17
    const auto code = hn::Add(hn::ShiftRight<SrgbCodeTable::kCodeShift>(entry), hn::IfThenZeroElse(before_step, one));
    hn::StoreU(hn::DemoteTo(d8, code), d8, out + i);
  };
  if (n < N) {
    for (std::size_t i = 0; i < n; ++i) out[i] = table(in[i]);
    return;
  }
  for (std::size_t i = 0; i + N <= n; i += N) encode(i);
  // The last N values again, overlapping the vector before (the same codes
  // rewritten): a tile row's span is a few dozen values, and a scalar tail
  // of up to N - 1 table lookups cost as much as the vectors before it.
  if (n % N) encode(n - N);
}

}  // namespace valgus::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

namespace valgus::raster {

void VALGUS_SRGB_ENTRY(const float* in, std::size_t n, std::uint8_t* out) {
  HWY_NAMESPACE::Encode(srgb_code_table(), in, n, out);
}

}  // namespace valgus::raster
