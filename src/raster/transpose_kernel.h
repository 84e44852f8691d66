// The 4 x 4 transposition inside each 128-bit block, for kernels that load
// each lane's record of four 32-bit values whole (one 16-byte load, two
// records to a 256-bit vector) instead of gathering the values lane by
// lane: a gather of eight costs about 20 cycles on AMD's Zen 2.
// row[r] holds in block b the four values of record 4 b + r; on return
// col[c] holds value c of record l in lane l.
// Included by several kernel headers; each translation unit compiles one
// instruction set, so one copy a unit.
#pragma once
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace valgus::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET != HWY_SCALAR
template <class D, class V = hn::Vec<D>>
HWY_INLINE void TransposeBlocks4(D d, const V (&row)[4], V (&col)[4]) {
  const hn::Repartition<double, D> dd;
  const auto t0 = hn::BitCast(dd, hn::InterleaveLower(d, row[0], row[1]));  // a0 a1 b0 b1
  const auto t1 = hn::BitCast(dd, hn::InterleaveLower(d, row[2], row[3]));  // a2 a3 b2 b3
  const auto t2 = hn::BitCast(dd, hn::InterleaveUpper(d, row[0], row[1]));  // c0 c1 d0 d1
  const auto t3 = hn::BitCast(dd, hn::InterleaveUpper(d, row[2], row[3]));  // c2 c3 d2 d3
  col[0] = hn::BitCast(d, hn::InterleaveLower(dd, t0, t1));
  col[1] = hn::BitCast(d, hn::InterleaveUpper(dd, t0, t1));
  col[2] = hn::BitCast(d, hn::InterleaveLower(dd, t2, t3));
  col[3] = hn::BitCast(d, hn::InterleaveUpper(dd, t2, t3));
}

// Eight lanes' records, record(l) pointing at lane l's four values, loaded
// whole (two to a vector) and transposed: col[c] holds value c of each
// lane's record.
template <class D, class Record, class V = hn::Vec<D>>
HWY_INLINE void LoadRecords8(D d, Record record, V (&col)[4]) {
  static_assert(hn::MaxLanes(D()) == 8, "two 128-bit blocks");
  const hn::FixedTag<hn::TFromD<D>, 4> d4;
  V row[4];
  for (int r = 0; r < 4; ++r) row[r] = hn::Combine(d, hn::LoadU(d4, record(r + 4)), hn::LoadU(d4, record(r)));
  TransposeBlocks4(d, row, col);
}
#endif

}  // namespace valgus::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();
