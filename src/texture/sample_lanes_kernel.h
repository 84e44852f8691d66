// The lanes sampler (sample_lanes.h), written once with Highway and compiled
// once per instruction set by the sample_lanes_*.cpp files (with
// -ffp-contract=off: each product and sum rounded on its own, as the scalar
// sampler rounds them); VALGUS_SAMPLE_LANES_ENTRY names this copy's entry
// point. No include guard: each including file compiles it for its own target.
#include <hwy/highway.h>

#include "texture/sample_lanes.h"
#include "texture/texel_codes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace valgus::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// At most 8 lanes, also in the AVX-512 copy: measured on the helmet (1
// thread, 4 alternating pairs), 16-lane gathers made the frame 8-36 %
// slower than 8-lane ones (a 16-lane gather waits for its slowest of 16
// misses, and the loop over a vector's distinct levels runs more often).
using D = hn::CappedTag<float, 8>;
using DI = hn::RebindToSigned<D>;
using DU = hn::RebindToUnsigned<D>;
using V = hn::Vec<D>;
using VI = hn::Vec<DI>;
using VU = hn::Vec<DU>;
using M = hn::Mask<D>;
using MI = hn::Mask<DI>;

constexpr int kMaxLanes = 16;
constexpr int kMaxMaps = 8;

// glm::mix(a, b, t) = a (1 - t) + b t, the scalar filter's blend.
HWY_INLINE V Mix(V a, V b, V t) {
  const D d;
  return hn::Add(hn::Mul(a, hn::Sub(hn::Set(d, 1.0f), t)), hn::Mul(b, t));
}

// std::max(a, b) = a < b ? b : a, NaN included (hn::Max leaves NaN open).
HWY_INLINE V StdMax(V a, V b) { return hn::IfThenElse(hn::Lt(a, b), b, a); }

// sqrt(x x + y y): glm::length of a vec2 (sqrt of dot, dot = x x + y y).
HWY_INLINE V Length(V x, V y) { return hn::Sqrt(hn::Add(hn::Mul(x, x), hn::Mul(y, y))); }

// wrap_texel for power-of-two sizes (per lane): repeat is i mod size as a
// mask, and mirrored repeat's i mod 2 size too (two's complement, also for
// i < 0).
HWY_INLINE VI Wrap(VI i, VI size, TextureWrap mode) {
  const DI di;
  const VI last = hn::Sub(size, hn::Set(di, 1));
  switch (mode) {
    case TextureWrap::clamp_to_edge: return hn::Min(hn::Max(i, hn::Zero(di)), last);
    case TextureWrap::mirrored_repeat: {
      const VI a = hn::Sub(hn::And(i, hn::Add(size, last)), size);
      const VI mirror = hn::IfThenElse(hn::Lt(a, hn::Zero(di)), hn::Sub(hn::Set(di, -1), a), a);
      return hn::Sub(last, mirror);
    }
    case TextureWrap::repeat: break;
  }
  return hn::And(i, last);
}

// Channel c of four packed codes: sRGB by the 256-entry table (a gather,
// or on AVX2 eight loads),
// linear as code / 255 in float, which is the linear table's value
// float(code / 255.0) for every code (one correctly rounded division of
// the same quotient; SampleLanes tests all 256) and costs no loads.
// tap_words: the same codes in memory (for the AVX2 copy's table loads).
HWY_INLINE V Decode(VU word, const std::uint32_t* tap_words, int c, const float* srgb) {
  const D d;
  const DI di;
  const DU du;
  const VI code = hn::BitCast(di, hn::And(hn::ShiftRightSame(word, 8 * c), hn::Set(du, 0xffu)));
#if HWY_TARGET == HWY_AVX2
  // Eight scalar table loads instead of a gather (see the texel loads in
  // FilterLevel), indexed by byte loads (x86 is little-endian: byte c of a
  // word is channel c): 3-4 % off the helmet's frame against shifting and
  // masking each loaded word.
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(tap_words) + c;
  const auto at = [&](int l) { return srgb[bytes[4 * l]]; };
  if (srgb) return V{_mm256_setr_ps(at(0), at(1), at(2), at(3), at(4), at(5), at(6), at(7))};
#else
  (void)tap_words;
  if (srgb) return hn::GatherIndex(d, srgb, code);
#endif
  return hn::Div(hn::ConvertTo(d, code), hn::Set(d, 255.0f));
}

// texel_footprint's choice of levels for a vector of lambdas: level[0],
// level[1] (= level[0] where one level is read), the weight of level[1],
// whether each lane reads two levels, and whether it filters bilinearly.
struct Levels {
  VI level[2];
  V weight;
  M two;
  M bilinear;
};

HWY_INLINE Levels ChooseLevels(const Texture& texture, V lambda) {
  const D d;
  const DI di;
  const Sampler& s = texture.sampler;
  const bool nearest_mipmaps = s.min == MinFilter::nearest_mipmap_nearest || s.min == MinFilter::nearest_mipmap_linear;
  const float c = s.mag == MagFilter::linear && nearest_mipmaps ? 0.5f : 0.0f;
  // NaN lambda (degenerate derivatives) magnifies, like lambda = -infinity.
  const M magnify = hn::Not(hn::Gt(lambda, hn::Set(d, c)));
  const int q = static_cast<int>(texture.levels.size()) - 1;
  Levels l;
  l.level[0] = hn::Zero(di);
  l.weight = hn::Zero(d);
  l.two = hn::FirstN(d, 0);
  bool min_bilinear = false;
  switch (s.min) {
    case MinFilter::nearest: break;
    case MinFilter::linear: min_bilinear = true; break;
    case MinFilter::nearest_mipmap_nearest:
    case MinFilter::linear_mipmap_nearest: {
      // d = ceil(lambda + 1/2) - 1, 0 up to lambda = 1/2, q above q + 1/2:
      // clamping lambda to [1/2, q + 1/2] first gives those ends.
      const V clamped = hn::Min(hn::Max(lambda, hn::Set(d, 0.5f)), hn::Set(d, float(q) + 0.5f));
      l.level[0] = hn::Sub(hn::ConvertTo(di, hn::Ceil(hn::Add(clamped, hn::Set(d, 0.5f)))), hn::Set(di, 1));
      min_bilinear = s.min == MinFilter::linear_mipmap_nearest;
      break;
    }
    case MinFilter::nearest_mipmap_linear:
    case MinFilter::linear_mipmap_linear: {
      // Levels floor(lambda) and the next below lambda = q; level q alone above.
      l.two = hn::AndNot(magnify, hn::Lt(lambda, hn::Set(d, float(q))));
      const MI two = hn::RebindMask(di, l.two);
      const VI d1 = hn::ConvertTo(di, hn::Floor(hn::IfThenElseZero(l.two, lambda)));
      l.level[0] = hn::IfThenElse(two, d1, hn::Set(di, q));
      l.weight = hn::IfThenElseZero(l.two, hn::Sub(lambda, hn::ConvertTo(d, d1)));
      min_bilinear = s.min == MinFilter::linear_mipmap_linear;
      break;
    }
  }
  l.level[0] = hn::IfThenZeroElse(hn::RebindMask(di, magnify), l.level[0]);
  l.level[1] = hn::IfThenElse(hn::RebindMask(di, l.two), hn::Add(l.level[0], hn::Set(di, 1)), l.level[0]);
  const M mag_bilinear = s.mag == MagFilter::linear ? hn::FirstN(d, kMaxLanes) : hn::FirstN(d, 0);
  const M min_mask = min_bilinear ? hn::FirstN(d, kMaxLanes) : hn::FirstN(d, 0);
  l.bilinear = hn::Or(hn::And(magnify, mag_bilinear), hn::AndNot(magnify, min_mask));
  return l;
}

// Per point of the vector, the filtered value of its level (`level`, one
// per lane; the same in every lane but in the AVX2 copy, whose scalar loads
// take each lane's level, where gathers take one) for the lanes `in` (the
// others keep what res holds): the taps of linear_taps / nearest_taps, then
// filter(), for every map. s, t: the transformed uv.
HWY_INLINE void FilterLevel(const LanesMap* maps, int map_count, VI level, M in, M bilinear, V s, V t,
                            float (*res)[4][kMaxLanes]) {
  const D d;
  const DI di;
  const DU du;
  const Texture& texture = *maps[0].texture;
  const Sampler& sampler = texture.sampler;
  // The level's sizes, max(1, size / 2^level) (mipmap.cpp; powers of two),
  // and log2 of its width.
  const VI one = hn::Set(di, 1);
  const VI width = hn::Max(hn::Shr(hn::Set(di, texture.width), level), one);
  const VI height = hn::Max(hn::Shr(hn::Set(di, texture.height), level), one);
  int log2_width = 0;
  while ((1 << log2_width) < texture.width) ++log2_width;
  const VI shift = hn::Max(hn::Sub(hn::Set(di, log2_width), level), hn::Zero(di));
  // texel_coordinate: s * size (exact for a power of two), 1/2 where s is
  // not finite. The bilinear taps surround u - 1/2, which floats cannot hold
  // exactly (the scalar path subtracts in double): the left tap is i =
  // floor(u) - 1 where u < floor(u) + 1/2, else floor(u) (both sides exact),
  // and its weight u - (i + 1/2) one rounding of the exact value, as the
  // scalar path's conversion of its exact double difference.
  const V half = hn::Set(d, 0.5f);
  const V u = hn::IfThenElse(hn::IsFinite(s), hn::Mul(s, hn::ConvertTo(d, width)), half);
  const V v = hn::IfThenElse(hn::IsFinite(t), hn::Mul(t, hn::ConvertTo(d, height)), half);
  const V one_f = hn::Set(d, 1.0f);
  const auto left_tap = [&](V x) {
    const V f = hn::Floor(x);
    return hn::IfThenElse(hn::And(bilinear, hn::Lt(x, hn::Add(f, half))), hn::Sub(f, one_f), f);
  };
  const V fu = left_tap(u), fv = left_tap(v);
  const V alpha = hn::IfThenElseZero(bilinear, hn::Sub(u, hn::Add(fu, half)));
  const V beta = hn::IfThenElseZero(bilinear, hn::Sub(v, hn::Add(fv, half)));
  const VI i = hn::ConvertTo(di, fu), j = hn::ConvertTo(di, fv);
  const VI step = hn::IfThenElseZero(hn::RebindMask(di, bilinear), one);
  const VI i0 = Wrap(i, width, sampler.wrap_s), i1 = Wrap(hn::Add(i, step), width, sampler.wrap_s);
  const VI j0 = Wrap(j, height, sampler.wrap_t), j1 = Wrap(hn::Add(j, step), height, sampler.wrap_t);
  // rgba8_index() for a power-of-two level: in 4 x 4 blocks, (j / 4)
  // (width / 4) 16 + (j % 4) 4 from the row, (i / 4) 16 + i % 4 from the
  // column; row-major below 4 texels in either size.
  const VI three = hn::Set(di, 3);
  const MI blocked = hn::And(hn::Gt(width, three), hn::Gt(height, three));
  const VI block_row_shift = hn::Add(shift, hn::Set(di, 2));
  const auto row = [&](VI y) {
    const VI in_blocks = hn::Or(hn::Shl(hn::ShiftRight<2>(y), block_row_shift), hn::ShiftLeft<2>(hn::And(y, three)));
    return hn::IfThenElse(blocked, in_blocks, hn::Shl(y, shift));
  };
  const auto column = [&](VI x) {
    return hn::IfThenElse(blocked, hn::Or(hn::ShiftLeft<4>(hn::ShiftRight<2>(x)), hn::And(x, three)), x);
  };
  const VI row0 = row(j0), row1 = row(j1), column0 = column(i0), column1 = column(i1);
  const VI k00 = hn::Add(row0, column0), k10 = hn::Add(row0, column1), k01 = hn::Add(row1, column0),
           k11 = hn::Add(row1, column1);
  // Every map's texel words first, then their decoding: the gathers of all
  // maps are then in flight together (they wait for memory; the decoding
  // after them for nothing).
  alignas(64) std::uint32_t words[kMaxMaps][4][kMaxLanes];
#if HWY_TARGET == HWY_AVX2
  // Scalar loads instead of gathers on AVX2. On AMD's Zen 2 an
  // 8-lane gather costs no less than its eight loads, and a gather waits
  // for its slowest miss where the loads do not wait for each other.
  // Each lane reads its own level, so that a vector whose points' levels
  // differ is one call, not one per level: on the helmet 2.36 calls a
  // vector before, 1.99 now, and 3-4 % off the frame.
  alignas(32) std::int32_t at[4][kMaxLanes], lane_level[kMaxLanes];
  hn::Store(k00, di, at[0]), hn::Store(k10, di, at[1]), hn::Store(k01, di, at[2]), hn::Store(k11, di, at[3]);
  hn::Store(level, di, lane_level);
  for (int m = 0; m < map_count; ++m) {
    const TextureLevel* levels = maps[m].texture->levels.data();
    const std::uint32_t* codes[8];
    for (int l = 0; l < 8; ++l) codes[l] = levels[lane_level[l]].rgba8.data();
    for (int tap = 0; tap < 4; ++tap)
      for (int l = 0; l < 8; ++l) words[m][tap][l] = codes[l][at[tap][l]];
  }
#else
  const auto uniform_level = static_cast<std::size_t>(hn::GetLane(level));
  for (int m = 0; m < map_count; ++m) {
    const std::uint32_t* codes = maps[m].texture->levels[uniform_level].rgba8.data();
    hn::Store(hn::GatherIndex(du, codes, k00), du, words[m][0]);
    hn::Store(hn::GatherIndex(du, codes, k10), du, words[m][1]);
    hn::Store(hn::GatherIndex(du, codes, k01), du, words[m][2]);
    hn::Store(hn::GatherIndex(du, codes, k11), du, words[m][3]);
  }
#endif
  const TexelCodeTables& tables = texel_code_tables();
  for (int m = 0; m < map_count; ++m) {
    const Texture& texture = *maps[m].texture;
    const VU w00 = hn::Load(du, words[m][0]), w10 = hn::Load(du, words[m][1]);
    const VU w01 = hn::Load(du, words[m][2]), w11 = hn::Load(du, words[m][3]);
    const float* rgb = texture.encoding == TextureEncoding::srgb ? tables.srgb : nullptr;
    // A channel whose codes are 0 in every tap of the vector filters to 0
    // (both tables give +0 for code 0, and the blends of +0 are +0): no
    // decoding. Black regions of emissive maps are the common case (the
    // helmet: 2-4 % off the frame).
    const VU any = hn::Or(hn::Or(w00, w10), hn::Or(w01, w11));
    for (int c = 0; c < 4; ++c) {
      if (!(maps[m].channels & (1u << c))) continue;
      if (hn::AllTrue(du, hn::Eq(hn::And(any, hn::Set(du, 0xffu << (8 * c))), hn::Zero(du)))) {
        hn::Store(hn::IfThenZeroElse(in, hn::Load(d, res[m][c])), d, res[m][c]);
        continue;
      }
      const float* table = c == 3 ? nullptr : rgb;  // alpha is linear
      const V top = Mix(Decode(w00, words[m][0], c, table), Decode(w10, words[m][1], c, table), alpha);
      const V bottom = Mix(Decode(w01, words[m][2], c, table), Decode(w11, words[m][3], c, table), alpha);
      // Blended into a whole store, not BlendedStore: AVX2's masked stores
      // are microcoded on AMD's Zen 1-3, and res is this call's own array.
      hn::Store(hn::IfThenElse(in, Mix(top, bottom, beta), hn::Load(d, res[m][c])), d, res[m][c]);
    }
  }
}

// Points [first, first + lanes) of `in`: false when their texel coordinates
// reach 2^22, where the caller samples them by the scalar path.
HWY_INLINE bool SampleVector(const LanesMap* maps, int map_count, const TextureTransform& transform,
                             const UVLanes& in, int first) {
  const D d;
  const DI di;
  const int n = static_cast<int>(hn::Lanes(d));
  const M valid = hn::FirstN(d, static_cast<std::size_t>(in.count - first));
  const auto load = [&](const float* p) { return hn::IfThenElseZero(valid, hn::LoadU(d, p + first)); };
  V s = load(in.u), t = load(in.v), sx = load(in.du_dx), tx = load(in.dv_dx), sy = load(in.du_dy), ty = load(in.dv_dy);
  // KHR_texture_transform (transform_texture_derivative, then the offset).
  const V scale_s = hn::Set(d, transform.scale.x), scale_t = hn::Set(d, transform.scale.y);
  const auto linear_part = [&](V& a, V& b) {
    a = hn::Mul(scale_s, a);
    b = hn::Mul(scale_t, b);
    if (transform.rotation == 0) return;
    const V c = hn::Set(d, std::cos(transform.rotation)), r = hn::Set(d, std::sin(transform.rotation));
    const V ra = hn::Add(hn::Mul(c, a), hn::Mul(r, b));
    b = hn::Add(hn::Mul(hn::Neg(r), a), hn::Mul(c, b));
    a = ra;
  };
  linear_part(s, t);
  linear_part(sx, tx);
  linear_part(sy, ty);
  s = hn::Add(hn::Set(d, transform.offset.x), s);
  t = hn::Add(hn::Set(d, transform.offset.y), t);
  const Texture& texture = *maps[0].texture;
  const V width = hn::Set(d, float(texture.width)), height = hn::Set(d, float(texture.height));
  const V limit = hn::Set(d, 0x1p22f);
  const M far = hn::Or(hn::And(hn::IsFinite(s), hn::Ge(hn::Abs(hn::Mul(s, width)), limit)),
                       hn::And(hn::IsFinite(t), hn::Ge(hn::Abs(hn::Mul(t, height)), limit)));
  if (!hn::AllFalse(d, far)) return false;
  // texture_lod: rho = max(|duv_dx size|, |duv_dy size|), lambda = log2(rho)
  // by the scalar std::log2, so that levels and weights are the same.
  alignas(64) float lambda[kMaxLanes];
  hn::Store(StdMax(Length(hn::Mul(sx, width), hn::Mul(tx, height)), Length(hn::Mul(sy, width), hn::Mul(ty, height))), d,
            lambda);
  for (int k = 0; k < n; ++k) lambda[k] = std::log2(lambda[k]);
  const Levels levels = ChooseLevels(texture, hn::Load(d, lambda));
  const bool two = !hn::AllFalse(d, hn::And(levels.two, valid));
  alignas(64) float res[2][kMaxMaps][4][kMaxLanes];
  for (int k = 0; k < (two ? 2 : 1); ++k) {
    const M lanes = k == 0 ? valid : hn::And(valid, levels.two);
#if HWY_TARGET == HWY_AVX2
    FilterLevel(maps, map_count, levels.level[k], lanes, levels.bilinear, s, t, res[k]);
#else
    alignas(64) std::int32_t level[kMaxLanes];
    hn::Store(levels.level[k], di, level);
    // The lanes' levels one at a time (neighbouring points mostly share them).
    MI todo = hn::RebindMask(di, lanes);
    while (!hn::AllFalse(di, todo)) {
      const VI l = hn::Set(di, level[hn::FindFirstTrue(di, todo)]);
      const MI at = hn::And(todo, hn::Eq(levels.level[k], l));
      todo = hn::AndNot(at, todo);
      FilterLevel(maps, map_count, l, hn::RebindMask(d, at), levels.bilinear, s, t, res[k]);
    }
#endif
  }
  // sample_levels: the second level blended in where two are read.
  for (int m = 0; m < map_count; ++m)
    for (int c = 0; c < 4; ++c) {
      if (!(maps[m].channels & (1u << c))) continue;
      V value = hn::Load(d, res[0][m][c]);
      if (two) value = hn::IfThenElse(levels.two, Mix(value, hn::Load(d, res[1][m][c]), levels.weight), value);
      hn::StoreU(value, d, maps[m].out[c] + first);
    }
  return true;
}

void Sample(const LanesMap* maps, int map_count, const TextureTransform& transform, const UVLanes& in) {
  const int n = static_cast<int>(hn::Lanes(D()));
  for (int first = 0; first < in.count; first += n)
    if (!SampleVector(maps, map_count, transform, in, first))
      detail::sample_points(maps, map_count, transform, in, first, std::min(first + n, in.count));
}

}  // namespace valgus::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

namespace valgus {
void VALGUS_SAMPLE_LANES_ENTRY(const LanesMap* maps, int map_count, const TextureTransform& transform,
                               const UVLanes& in) {
  HWY_NAMESPACE::Sample(maps, map_count, transform, in);
}
}  // namespace valgus
