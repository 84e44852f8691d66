// The triangle-setup kernel, written once with Highway and compiled once per
// instruction set by the setup_block_*.cpp files (as vertex_kernel.h is);
// VALGUS_SETUP_ENTRY names this copy's entry point. It makes exactly the
// scalar path's decisions (setup.cpp, raster_triangle.h, transform.h) for
// triangles whose vertices lie within 128 pixels of each other: their edge
// functions relative to a vertex, |E| < 2^31, are exact in 32-bit lanes.
// No include guard: each including file compiles it for its own target.
#include <hwy/highway.h>

#include "raster/edge_kernel.h"
#include "raster/setup_block.h"

#include <bit>
#include <cstring>

HWY_BEFORE_NAMESPACE();
namespace valgus::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void Setup(SetupBlock& b) {
  const DI di;
  [[maybe_unused]] const DU du;  // not on AVX2 (CornerRecords, the bit loop)
  const int N = static_cast<int>(hn::Lanes(di));
  const std::int32_t* words = reinterpret_cast<const std::int32_t*>(b.screen);
  static_assert(sizeof(ScreenVertex) == 4 * sizeof(std::int32_t));
  const VI zero = hn::Zero(di), minus_one = hn::Set(di, -1);
  const VI round_up = hn::Set(di, kSubpixel - 1), half = hn::Set(di, kSubpixel / 2);
  const VI outside_x = hn::Set(di, kOutsideX);
  const VI last_x = hn::Set(di, b.width - 1), last_y = hn::Set(di, b.height - 1);
  const VI near_limit = hn::Set(di, 128 * kSubpixel), small_limit = hn::Set(di, 2 * kSubpixel);
  int kept = 0, i = 0;
  for (; i + N <= b.count; i += N) {
    VI x0, y0, x1, y1, x2, y2;
#if HWY_TARGET == HWY_AVX2
    const std::uint32_t* index = &b.triangles[i].x;
    CornerRecords(di, words, index, 3, x0, y0);
    CornerRecords(di, words, index + 1, 3, x1, y1);
    CornerRecords(di, words, index + 2, 3, x2, y2);
#else
    hn::Vec<DU> t0, t1, t2;
    hn::LoadInterleaved3(du, &b.triangles[i].x, t0, t1, t2);
    Corner(di, words, hn::BitCast(di, t0), x0, y0);
    Corner(di, words, hn::BitCast(di, t1), x1, y1);
    Corner(di, words, hn::BitCast(di, t2), x2, y2);
#endif
    // A vertex outside the view volume (x == kOutsideX) sends the triangle
    // to the scalar path, which culls or clips it by its outcodes.
    const MI crossing = hn::Or(hn::Or(hn::Eq(x0, outside_x), hn::Eq(x1, outside_x)), hn::Eq(x2, outside_x));
    const VI lo_x = hn::Min(hn::Min(x0, x1), x2), hi_x = hn::Max(hn::Max(x0, x1), x2);
    const VI lo_y = hn::Min(hn::Min(y0, y1), y2), hi_y = hn::Max(hn::Max(y0, y1), y2);
    const VI span_x = hn::Sub(hi_x, lo_x), span_y = hn::Sub(hi_y, lo_y);
    const MI near = hn::And(hn::Lt(span_x, near_limit), hn::Lt(span_y, near_limit));
    // Left to the scalar path: clipping, or too large for 32 bits.
    const MI scalar = hn::Or(crossing, hn::Not(near));
    const MI decide = hn::Not(scalar);
    // Area relative to vertex 0 (exact for near lanes).
    const VI area = EdgeFunction(x0, y0, x1, y1, x2, y2);
    const MI back = hn::Lt(area, zero);
    MI keep = hn::And(decide, hn::Ne(area, zero));
    if (b.cull_back) keep = hn::AndNot(back, keep);
    // pixel_box(): centres within the bounds, clamped to the image;
    // multisampled, sample_box(): pixels whose closed squares meet the bounds.
    const VI start_shift = b.multisample ? minus_one : hn::Sub(round_up, half), end_shift = b.multisample ? zero : half;
    const VI bx0 = hn::Max(zero, hn::ShiftRight<kSubpixelBits>(hn::Add(lo_x, start_shift)));
    const VI by0 = hn::Max(zero, hn::ShiftRight<kSubpixelBits>(hn::Add(lo_y, start_shift)));
    const VI bx1 = hn::Min(last_x, hn::ShiftRight<kSubpixelBits>(hn::Sub(hi_x, end_shift)));
    const VI by1 = hn::Min(last_y, hn::ShiftRight<kSubpixelBits>(hn::Sub(hi_y, end_shift)));
    keep = hn::AndNot(hn::Or(hn::Gt(bx0, bx1), hn::Gt(by0, by1)), keep);
    // Under 2 pixels across: at most 2 x 2 centres, tested here (multisampled,
    // the rasterizer tests the samples).
    const MI small = b.multisample ? hn::FirstN(di, 0)
                                   : hn::And(keep, hn::And(hn::Lt(span_x, small_limit), hn::Lt(span_y, small_limit)));
    if (!hn::AllFalse(di, small)) {
      // Raster order: a back face swaps vertices 1 and 2.
      const VI rx1 = hn::IfThenElse(back, x2, x1), ry1 = hn::IfThenElse(back, y2, y1);
      const VI rx2 = hn::IfThenElse(back, x1, x2), ry2 = hn::IfThenElse(back, y1, y2);
      const VI ox = hn::Add(hn::ShiftLeft<kSubpixelBits>(bx0), half), oy = hn::Add(hn::ShiftLeft<kSubpixelBits>(by0), half);
      const EdgeSteps e0 = Steps(di, rx1, ry1, rx2, ry2, ox, oy);
      const EdgeSteps e1 = Steps(di, rx2, ry2, x0, y0, ox, oy);
      const EdgeSteps e2 = Steps(di, x0, y0, rx1, ry1, ox, oy);
      const VI no_right = hn::IfThenElseZero(hn::Eq(bx0, bx1), minus_one);
      const VI no_below = hn::IfThenElseZero(hn::Eq(by0, by1), minus_one);
      const VI at00 = hn::Or(hn::Or(e0.e, e1.e), e2.e);
      const VI at10 = hn::Or(hn::Or(hn::Or(hn::Add(e0.e, e0.sx), hn::Add(e1.e, e1.sx)), hn::Add(e2.e, e2.sx)), no_right);
      const VI at01 = hn::Or(hn::Or(hn::Or(hn::Add(e0.e, e0.sy), hn::Add(e1.e, e1.sy)), hn::Add(e2.e, e2.sy)), no_below);
      const VI at11 = hn::Or(hn::Or(hn::Or(hn::Add(hn::Add(e0.e, e0.sx), e0.sy), hn::Add(hn::Add(e1.e, e1.sx), e1.sy)),
                                    hn::Add(hn::Add(e2.e, e2.sx), e2.sy)),
                             hn::Or(no_right, no_below));
      const MI none = hn::Lt(hn::And(hn::And(at00, at10), hn::And(at01, at11)), zero);
      keep = hn::AndNot(hn::And(small, none), keep);
    }
    // The boxes are stored for every lane, the offsets of the kept ones
    // listed: AVX-512 compresses them in a register (one full store at
    // b.offset + kept, within the block since kept <= i); elsewhere from
    // the mask's bits (Highway's AVX2 CompressStore would rebuild a 1 KB
    // table on each call).
    hn::StoreU(hn::IfThenElse(scalar, hn::Set(di, kScalarPath), bx0), di, b.min_x + i);
    hn::StoreU(by0, di, b.min_y + i);
    hn::StoreU(bx1, di, b.max_x + i);
    hn::StoreU(by1, di, b.max_y + i);
#if HWY_TARGET <= HWY_AVX3
    kept += static_cast<int>(hn::CompressStore(hn::Iota(du, static_cast<std::uint32_t>(i)),
                                               hn::RebindMask(du, hn::Or(keep, scalar)), du, b.offset + kept));
#else
    std::uint8_t bytes[8] = {};
    hn::StoreMaskBits(di, hn::Or(keep, scalar), bytes);
    std::uint64_t bits;
    std::memcpy(&bits, bytes, sizeof bits);
    for (; bits; bits &= bits - 1) b.offset[kept++] = static_cast<std::uint32_t>(i + std::countr_zero(bits));
#endif
  }
  b.kept = kept;
  b.processed = i;
}

}  // namespace valgus::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

namespace valgus::raster {

void VALGUS_SETUP_ENTRY(SetupBlock& block) { HWY_NAMESPACE::Setup(block); }

}  // namespace valgus::raster
