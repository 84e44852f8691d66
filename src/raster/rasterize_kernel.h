// Edge-function rasterization in fixed point: exact integer edge tests at
// pixel centres with the top-left rule, so that pixels on an edge shared by
// two triangles are drawn exactly once.
//
// Written once and compiled once per instruction set by the rasterize_*.cpp
// files (as vertex_kernel.h is), with floating-point contraction off so that
// every copy computes the same depths bit for bit; VALGUS_RASTER_ENTRY names
// this copy's entry point. Small triangles test a block of pixel centres
// per vector (NarrowBlock); the rest is scalar.
// No include guard: each including file compiles it for its own target.
#include <hwy/highway.h>

#include "raster/alpha_pass.h"
#include "raster/edge_kernel.h"
#include "raster/sample_pattern.h"
#include "raster/tile.h"
#include "raster/tile_interpolate.h"
#include "raster/transform.h"
#include "raster/transpose_kernel.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <utility>

HWY_BEFORE_NAMESPACE();
namespace valgus::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace {

// A bin entry re-read: the triangle's window-space vertices in raster order
// (positive area) and where it came from.
struct Corners : RasterCorners {
  std::uint32_t object;
  std::uint32_t triangle;  // in the object's mesh
};

// Walks one chunk's bin for one tile, turning entries back into triangles.
// Entries increase within a bin, so the object cursor only moves forward.
class BinReader {
 public:
  BinReader(const Frame& f, const SetupChunk& chunk) : f_(f), chunk_(chunk) {
    auto it = std::upper_bound(f.objects.begin(), f.objects.end(), chunk.first,
                               [](std::uint64_t t, const ObjectFrame& o) { return t < o.triangle_base; });
    object_ = static_cast<std::size_t>(it - f.objects.begin()) - 1;
    bounds();
  }

  // Which object and mesh triangle an unclipped entry names.
  struct Located {
    std::uint32_t object, triangle;
  };
  Located locate(std::uint32_t ref) {
    const std::uint64_t g = chunk_.first + ref;
    while (g >= next_base_) ++object_, bounds();
    return {static_cast<std::uint32_t>(object_), static_cast<std::uint32_t>(g - base_)};
  }

  Corners read(std::uint32_t ref) {
    if (ref & kClippedBit) {
      const ClippedTriangle& t = chunk_.clipped[ref & ~kClippedBit];
      Corners c;
      c.object = t.object;
      c.triangle = t.triangle;
      c.back_face = t.back_face;
      c.bary = &t.bary;
      return finish(c, &t.v[0], &t.v[1], &t.v[2]);
    }
    return read(locate(ref));
  }

  Corners read(Located at) {
    const ObjectFrame& o = f_.objects[at.object];
    Corners c;
    c.object = at.object;
    c.triangle = at.triangle;
    const glm::uvec3 tri = o.mesh->triangles[c.triangle];
    const ScreenVertex* screen = f_.screen.data() + o.vertex_base;
    const ScreenVertex *a = &screen[tri.x], *b = &screen[tri.y], *d = &screen[tri.z];
    c.back_face = edge_function(a->x, a->y, b->x, b->y, d->x, d->y) < 0;
    if (c.back_face) std::swap(b, d);
    c.bary = nullptr;
    return finish(c, a, b, d);
  }

 private:
  Corners finish(Corners& c, const ScreenVertex* a, const ScreenVertex* b, const ScreenVertex* d) const {
    const ScreenVertex* v[3] = {a, b, d};
    for (int k = 0; k < 3; ++k) {
      c.x[k] = v[k]->x;
      c.y[k] = v[k]->y;
      c.z[k] = v[k]->z;
      c.inv_w[k] = v[k]->inv_w;
    }
    c.inv_area2 = 1.0 / double(edge_function(c.x[0], c.y[0], c.x[1], c.y[1], c.x[2], c.y[2]));
    c.box = pixel_box(*v[0], *v[1], *v[2], f_.width, f_.height);
    return c;
  }

  // The cursor object's first triangle and the next object's (one compare
  // an entry while the entries stay in one object).
  void bounds() {
    base_ = f_.objects[object_].triangle_base;
    next_base_ = object_ + 1 < f_.objects.size() ? f_.objects[object_ + 1].triangle_base : UINT64_MAX;
  }

  const Frame& f_;
  const SetupChunk& chunk_;
  std::size_t object_;
  std::uint64_t base_ = 0, next_base_ = 0;
};

struct Edge {
  std::int64_t value;   // at the first pixel centre of the current row
  std::int64_t step_x;  // per pixel to the right
  std::int64_t step_y;  // per row down
};

// The edge opposite vertex k, from vertex k+1 to vertex k+2.
inline Edge make_edge(const Corners& t, int k, std::int64_t px, std::int64_t py) {
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  const std::int64_t ax = t.x[a], ay = t.y[a], bx = t.x[b], by = t.y[b];
  return {edge_function(ax, ay, bx, by, px, py) + fill_rule_bias(ax, ay, bx, by), (by - ay) * kSubpixel,
          -(bx - ax) * kSubpixel};
}

// floor(a / b) for b > 0. A double division estimates it (integer division
// is several times slower; the cast truncates, a call to floor would cost
// more than the one correction step it saves) and exact integer checks
// correct the estimate.
inline std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = static_cast<std::int64_t>(double(a) / double(b));
  while (q * b > a) --q;
  while ((q + 1) * b <= a) ++q;
  return q;
}

// The depth test of one row of covered centres: where z is nearer than
// the row's depths, the depth and id are replaced. Returns whether any
// were. AVX2's masked stores (vmaskmovps) are microcoded on AMD's Zen 1-3
// (4.6-6.5 ns a store on Zen 2, docs/performance.md row 68); there the
// row's old values are blended in and the whole vector stored, which
// rewrites the uncovered lanes with what they held. That is safe because
// the planes are this thread's tile's own, padded past their end
// (TileBuffers, SampleBuffers). Other targets keep the masked stores:
// AVX-512's are single instructions.
template <class D, class M, class V>
HWY_INLINE bool DepthTestRow(D d, M covered, V z, float* depth, std::uint32_t* ids, std::uint32_t id) {
  const hn::RebindToUnsigned<D> du;
#if HWY_TARGET == HWY_AVX2
  const V old = hn::LoadU(d, depth);
  const M nearer = hn::And(covered, hn::Lt(z, old));
  if (hn::AllFalse(d, nearer)) return false;
  hn::StoreU(hn::IfThenElse(nearer, z, old), d, depth);
  hn::StoreU(hn::IfThenElse(hn::RebindMask(du, nearer), hn::Set(du, id), hn::LoadU(du, ids)), du, ids);
#else
  const M nearer = hn::And(covered, hn::Lt(z, hn::MaskedLoad(covered, d, depth)));
  if (hn::AllFalse(d, nearer)) return false;
  hn::BlendedStore(z, nearer, d, depth);
  hn::BlendedStore(hn::Set(du, id), hn::RebindMask(du, nearer), du, ids);
#endif
  return true;
}

// Boxes up to 8 pixels wide with more pixels than the scalar loop tests
// faster (2 x 2): a block of 2^kLog2 x N / 2^kLog2 pixel centres per vector,
// the same edge values and depths as the scalar loop (int32 lanes, checked
// to hold them; float products added in the same order), then a scalar
// depth test of the covered centres only. Returns false, doing nothing,
// where 32 bits would not hold the edge values or the target has too few
// lanes.
template <int kLog2>
HWY_INLINE bool NarrowBlocks(const Corners& t, const Edge (&e)[3], const std::int64_t (&bias)[3], int x0, int y0,
                             int y1, int width, float dz1, float dz2, const TileRect& rect, std::uint32_t id,
                             float* depth, std::uint32_t* ids, bool& won) {
  const hn::ScalableTag<std::int32_t> di;
  const hn::RebindToFloat<decltype(di)> df;
  constexpr int kMaxLanes = 16;
  constexpr int kWide = 1 << kLog2;
  const int N = static_cast<int>(hn::Lanes(di));
  if (N > kMaxLanes || N < kWide) return false;
  const int rows = N / kWide;
  const std::int64_t height = y1 - y0;
  for (int k = 0; k < 3; ++k) {
    const std::int64_t reach =
        std::abs(e[k].value) + kWide * std::abs(e[k].step_x) + (height + rows) * std::abs(e[k].step_y);
    if (reach >= (std::int64_t(1) << 31)) return false;
  }
  const auto lane = hn::Iota(di, 0);
  const auto dx = hn::And(lane, hn::Set(di, kWide - 1)), dy = hn::ShiftRight<kLog2>(lane);
  const auto inside_x = hn::Lt(dx, hn::Set(di, width));
  hn::Vec<decltype(di)> w[3];
  for (int k = 0; k < 3; ++k)
    w[k] = hn::Add(hn::Add(hn::Set(di, static_cast<std::int32_t>(e[k].value)),
                           hn::Mul(dx, hn::Set(di, static_cast<std::int32_t>(e[k].step_x)))),
                   hn::Mul(dy, hn::Set(di, static_cast<std::int32_t>(e[k].step_y))));
  const auto zero = hn::Zero(di);
  const auto z0 = hn::Set(df, t.z[0]), vdz1 = hn::Set(df, dz1), vdz2 = hn::Set(df, dz2);
  const auto b1 = hn::Set(di, static_cast<std::int32_t>(bias[1])), b2 = hn::Set(di, static_cast<std::int32_t>(bias[2]));
  alignas(64) float zs[kMaxLanes];
  for (int y = y0; y < y1; y += rows) {
    const auto inside = hn::And(inside_x, hn::Lt(dy, hn::Set(di, y1 - y)));
    const auto covered = hn::AndNot(hn::Lt(hn::Or(hn::Or(w[0], w[1]), w[2]), zero), inside);
    if (!hn::AllFalse(di, covered)) {
      const auto z = hn::Add(hn::Add(z0, hn::Mul(hn::ConvertTo(df, hn::Sub(w[1], b1)), vdz1)),
                             hn::Mul(hn::ConvertTo(df, hn::Sub(w[2], b2)), vdz2));
      hn::Store(z, df, zs);
      std::uint8_t bytes[8] = {};
      hn::StoreMaskBits(di, covered, bytes);
      std::uint64_t bits;
      std::memcpy(&bits, bytes, sizeof bits);
#if HWY_TARGET <= HWY_AVX2
      // A row of the block at a time, as DepthTest does: the covered
      // centres of one row are distinct pixels, so testing them together
      // is testing them one by one (DepthTestRow changes no pixel outside
      // the box).
      const hn::CappedTag<float, kWide> dr;
      for (int r = 0; r < rows; ++r) {
        const auto in = static_cast<std::uint8_t>((bits >> (r * kWide)) & ((1u << kWide) - 1));
        const auto in_hi = static_cast<std::uint8_t>(kWide > 8 ? (bits >> (r * kWide + 8)) & 0xFFu : 0);
        if (!in && !in_hi) continue;
        const std::uint8_t row_bits[2] = {in, in_hi};
        const auto row_covered = hn::LoadMaskBits(dr, row_bits);
        const int index = (y + r - rect.y0) * kTileSize + (x0 - rect.x0);
        won |= DepthTestRow(dr, row_covered, hn::LoadU(dr, zs + r * kWide), depth + index, ids + index, id);
      }
#else
      for (; bits; bits &= bits - 1) {
        const int j = std::countr_zero(bits);
        const int index = (y + (j >> kLog2) - rect.y0) * kTileSize + (x0 + (j & (kWide - 1)) - rect.x0);
        if (zs[j] < depth[index]) {
          depth[index] = zs[j];
          ids[index] = id;
          won = true;
        }
      }
#endif
    }
    for (int k = 0; k < 3; ++k) w[k] = hn::Add(w[k], hn::Set(di, static_cast<std::int32_t>(e[k].step_y * rows)));
  }
  return true;
}

// q_k = lambda_k / w_k = E_k / (2A w_k), from the unbiased edge values at
// the pixel (x0, y0), moved back to the tile's first pixel. Planes are
// stored in the order of the vertices they interpolate from (see
// Corners::source_vertex).
void bary_planes(const Corners& t, const Edge (&e)[3], const std::int64_t (&bias)[3], int x0, int y0,
                 const TileRect& rect, BaryPlanes& planes) {
  for (int k = 0; k < 3; ++k)
    set_bary_plane(t, k, e[k].value - bias[k], e[k].step_x, e[k].step_y, x0 - rect.x0, y0 - rect.y0, planes);
}

// Depth-tests the triangle's pixels inside the tile against the tile's
// `depth` and `ids` planes; returns whether it won any. On success
// `planes`, unless null, holds its barycentric planes over the tile.
// Each row is reduced to its span of covered pixels by solving
// E_k + i step_x,k >= 0 exactly in integers, so the inner loop is a plain
// depth test with no per-pixel edge tests.
bool rasterize(const Corners& t, std::uint32_t id, const TileRect& rect, float* depth_plane, std::uint32_t* id_plane,
               BaryPlanes* planes) {
  const int x0 = std::max(t.box.min_x, rect.x0), x1 = std::min(t.box.max_x + 1, rect.x1);
  const int y0 = std::max(t.box.min_y, rect.y0), y1 = std::min(t.box.max_y + 1, rect.y1);
  if (x0 >= x1 || y0 >= y1) return false;
  const std::int64_t px = std::int64_t(x0) * kSubpixel + kSubpixel / 2;
  const std::int64_t py = std::int64_t(y0) * kSubpixel + kSubpixel / 2;
  const Edge e[3] = {make_edge(t, 0, px, py), make_edge(t, 1, px, py), make_edge(t, 2, px, py)};
  const std::int64_t bias[3] = {fill_rule_bias(t.x[1], t.y[1], t.x[2], t.y[2]),
                                fill_rule_bias(t.x[2], t.y[2], t.x[0], t.y[0]),
                                fill_rule_bias(t.x[0], t.y[0], t.x[1], t.y[1])};
  // Depth is affine in window space: z = z0 + (E1 (z1 - z0) + E2 (z2 - z0)) / 2A,
  // with E_k the (unbiased) edge function opposite vertex k.
  const float dz1 = static_cast<float>((t.z[1] - t.z[0]) * t.inv_area2);
  const float dz2 = static_cast<float>((t.z[2] - t.z[0]) * t.inv_area2);
  const float dzdx = float(e[1].step_x) * dz1 + float(e[2].step_x) * dz2;
  const int width = x1 - x0;
  bool won = false;
  std::int64_t row[3] = {e[0].value, e[1].value, e[2].value};
  const bool blocks = width * (y1 - y0) > 4 &&
                      (width <= 4 ? NarrowBlocks<2>(t, e, bias, x0, y0, y1, width, dz1, dz2, rect, id, depth_plane, id_plane, won)
                       : width <= 8  ? NarrowBlocks<3>(t, e, bias, x0, y0, y1, width, dz1, dz2, rect, id, depth_plane, id_plane, won)
                       : width <= 16 ? NarrowBlocks<4>(t, e, bias, x0, y0, y1, width, dz1, dz2, rect, id, depth_plane, id_plane, won)
                                     : false);
  if (blocks) {
    // done SIMD-wide
  } else if (width <= 4) {
    // Narrow boxes (most small triangles): testing each pixel centre costs
    // less than the spans' divisions.
    for (int y = y0; y < y1; ++y, row[0] += e[0].step_y, row[1] += e[1].step_y, row[2] += e[2].step_y) {
      float* depth = depth_plane + (y - rect.y0) * kTileSize - rect.x0;
      std::uint32_t* ids = id_plane + (y - rect.y0) * kTileSize - rect.x0;
      for (int i = 0; i < width; ++i) {
        const std::int64_t w0 = row[0] + e[0].step_x * i, w1 = row[1] + e[1].step_x * i,
                           w2 = row[2] + e[2].step_x * i;
        if ((w0 | w1 | w2) < 0) continue;
        const float z = t.z[0] + float(w1 - bias[1]) * dz1 + float(w2 - bias[2]) * dz2;
        const int x = x0 + i;
        if (z < depth[x]) {
          depth[x] = z;
          ids[x] = id;
          won = true;
        }
      }
    }
  } else {
  for (int y = y0; y < y1; ++y, row[0] += e[0].step_y, row[1] += e[1].step_y, row[2] += e[2].step_y) {
    std::int64_t first = 0, last = width - 1;  // pixel offsets from x0
    for (int k = 0; k < 3; ++k) {
      const std::int64_t s = e[k].step_x, v = row[k];
      if (s > 0)
        first = std::max(first, -floor_div(v, s));  // ceil(-v / s)
      else if (s < 0)
        last = std::min(last, floor_div(v, -s));
      else if (v < 0)
        last = -1;
    }
    if (first > last) continue;
    const int xa = x0 + int(first), xb = x0 + int(last) + 1;
    const float z_first = t.z[0] + float(row[1] + e[1].step_x * first - bias[1]) * dz1 +
                          float(row[2] + e[2].step_x * first - bias[2]) * dz2;
    float* depth = depth_plane + (y - rect.y0) * kTileSize - rect.x0;
    std::uint32_t* ids = id_plane + (y - rect.y0) * kTileSize - rect.x0;
    for (int x = xa; x < xb; ++x) {
      const float z = z_first + dzdx * float(x - xa);
      const bool nearer = z < depth[x];
      depth[x] = nearer ? z : depth[x];
      ids[x] = nearer ? id : ids[x];
      won |= nearer;
    }
  }
  }
  if (!won) return false;
  if (planes) bary_planes(t, e, bias, x0, y0, rect, *planes);
  return true;
}

// Multisampling: sample s of pixel (i, j) is the centre of pixel (i, j) of
// the triangle moved by minus the sample's offset, an exact integer move on
// the 1/256 grid that keeps the fill rule (it depends only on the edges'
// directions) and the depth plane. So each sample is the one-sample
// rasterizer run on the moved triangle against the sample's own depth and
// id planes. The barycentric planes stay those of the pixel centres
// (shading once per pixel at the centre, extrapolated when it lies outside).
bool rasterize_samples(const Corners& t, std::uint32_t id, const TileRect& rect, const SamplePattern& pattern,
                       SampleBuffers& samples, BaryPlanes& planes) {
  bool won = false;
  for (int s = 0; s < pattern.count; ++s) {
    const Corners moved = moved_to_sample(t, pattern, s, rect.x1, rect.y1);
    won |= rasterize(moved, id, rect, samples.depth_plane(s), samples.id_plane(s), nullptr);
  }
  if (!won) return false;
  const std::int64_t px = std::int64_t(rect.x0) * kSubpixel + kSubpixel / 2;
  const std::int64_t py = std::int64_t(rect.y0) * kSubpixel + kSubpixel / 2;
  const Edge e[3] = {make_edge(t, 0, px, py), make_edge(t, 1, px, py), make_edge(t, 2, px, py)};
  const std::int64_t bias[3] = {fill_rule_bias(t.x[1], t.y[1], t.x[2], t.y[2]),
                                fill_rule_bias(t.x[2], t.y[2], t.x[0], t.y[0]),
                                fill_rule_bias(t.x[0], t.y[0], t.x[1], t.y[1])};
  bary_planes(t, e, bias, rect.x0, rect.y0, rect, planes);
  return true;
}


#if HWY_TARGET != HWY_SCALAR
// Small triangles several at a time (issue 11): most bin entries of a dense
// mesh are triangles under 64 pixels across whose box within the tile is at
// most 16 x 16 pixels (8 x 8 multisampled). For a vector of such entries the
// vertices are gathered, and the raster order, the box, the coverage of its
// centres, their depths and the barycentric planes computed lane-wise, with
// exactly the scalar path's operations: 32-bit edge values (exact at this
// size), the same double-precision 1 / 2A, dz and planes, the same float
// depth sums. Only the depth test, which must follow submission order, and
// the entry stay per triangle. Other entries (clipped, larger, not opaque)
// take the scalar path in their place in the sequence.
constexpr int kBatch = 16;
constexpr int kBatchSamples = 4;  // multisampling up to 4x
// The box side: one sample 16 (the 9-10 pixel boxes of a finely divided
// sphere filling the frame), 2 or 4 samples 8, in the same storage.
constexpr int BatchBox(int samples) { return samples == 1 ? 16 : 8; }
constexpr int kBatchCells = 256;  // BatchBox(s)^2 * s for s = 1 and 4: the covered bits
constexpr int kBatchWords = kBatchCells / 32;

struct SmallBatch {
  int count;
  BinReader::Located at[kBatch];
  alignas(64) std::int32_t vertex[3][kBatch];  // frame vertex indices, mesh order
  // Per sample s: the box's first pixel (x0, y0), stored as its index in
  // the tile's planes, whether the sample of pixel (x0 + q % box,
  // y0 + q / box) is inside (bit s * box^2 + q of the covered words), and
  // the unbiased edge values E1, E2 at the sample of the first pixel, from
  // which the depth test recomputes the depths,
  // z0 + float(E1) dz1 + float(E2) dz2, with the steps of E1 and E2.
  // Boxes of 8 x 8 also store the depths, at z[s * 64 + q]: a triangle of
  // a few covered centres reads them instead of recomputing them.
  alignas(64) std::int32_t origin[kBatchSamples][kBatch];
  alignas(64) std::uint32_t covered[kBatchWords][kBatch];
  alignas(64) float z[kBatchSamples * 64][kBatch];
  alignas(64) std::int32_t e1[kBatchSamples][kBatch], e2[kBatchSamples][kBatch];
  alignas(64) std::int32_t e1_x[kBatch], e1_y[kBatch], e2_x[kBatch], e2_y[kBatch];
  alignas(64) float z0[kBatch], dz1[kBatch], dz2[kBatch];
  alignas(64) float c[3][kBatch], gx[3][kBatch], gy[3][kBatch];  // planes, raster order
  // Gouraud lanes: their entries' colour planes (TileEntry::color, r g b Q),
  // lane by lane (stored interleaved: an entry copies three runs of four
  // floats instead of twelve floats from twelve rows).
  alignas(64) float color_c[kBatch][4], color_gx[kBatch][4], color_gy[kBatch][4];
  int box = 8;  // the side of the boxes: 8, or BatchBox(1) where that costs less (one sample only)
  std::uint64_t candidate = 0, fast = 0, back = 0, gouraud = 0;
};

// What the batch loop reads of an entry's object, looked up again only when
// the object changes (a bin's entries of one object are consecutive).
struct ObjectCursor {
  std::uint32_t index = UINT32_MAX;
  const ObjectFrame* o = nullptr;
  const glm::uvec3* triangles = nullptr;
  const std::uint32_t* triangle_material = nullptr;  // nullptr: o->material for every triangle
  bool opaque = true;                                // o->material's, without per-triangle materials
  bool textured = false;                             // the same

  // Moves to `object`; whether it moved.
  bool at(const Frame& f, std::uint32_t object) {
    if (object == index) return false;
    index = object;
    o = &f.objects[object];
    triangles = o->mesh->triangles.data();
    triangle_material = o->mesh->triangle_material.empty() ? nullptr : o->mesh->triangle_material.data();
    opaque = f.materials[o->material].alpha == AlphaMode::opaque;
    textured = f.materials[o->material].textured;
    return true;
  }
  std::uint32_t material(std::uint32_t triangle) const {
    return triangle_material ? triangle_material[triangle] : o->material;
  }
  bool opaque_material(const Frame& f, std::uint32_t material) const {
    return triangle_material ? f.materials[material].alpha == AlphaMode::opaque : opaque;
  }
  bool textured_material(const Frame& f, std::uint32_t material) const {
    return triangle_material ? f.materials[material].textured : textured;
  }
};

// Software prefetch ahead of the batch loop, in two stages (docs/performance.md,
// rows 51 and 58): the entries two batches ahead have their triangles' vertex
// indices fetched, and those one batch ahead (whose indices are then in
// cache) their window vertices and what their pixels will read in the
// resolve (Gouraud colours, Phong positions and normals, flat positions).
// A tile's entries name triangles all over the mesh and frame arrays, and
// this machine's memory latency (~180 ns) is what the batch otherwise waits
// for. Each stage walks the bin with its own reader and object cursor.
class Lookahead {
 public:
  Lookahead(const Frame& f, const SetupChunk& chunk)
      : f_(f),
        indices_(f, chunk),
        vertices_(f, chunk),
        screen_(f.screen.data()),
        colour_(f.color_front.values.data()),
        colour_first_(f.color_front.first),
        normal_(f.world_normal.data()),
        position_(f.world_position.empty() ? nullptr : f.world_position.data()) {}

  void indices(const std::vector<std::uint32_t>& bin, std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < std::min(to, bin.size()); ++i) {
      if (bin[i] & kClippedBit) continue;
      const BinReader::Located at = indices_.locate(bin[i]);
      index_object_.at(f_, at.object);
      __builtin_prefetch(index_object_.triangles + at.triangle);
    }
  }

  void vertices(const std::vector<std::uint32_t>& bin, std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < std::min(to, bin.size()); ++i) {
      if (bin[i] & kClippedBit) continue;
      const BinReader::Located at = vertices_.locate(bin[i]);
      if (vertex_object_.at(f_, at.object)) aim(*vertex_object_.o);
      const glm::uvec3 v = vertex_object_.triangles[at.triangle];  // the mesh's indices
      for (int k = 0; k < 3; ++k) __builtin_prefetch(screen_at_ + v[k]);
      // What only the resolve reads, after the whole tile is rasterized,
      // into L2 (the third argument).
      switch (shading_) {
        case ShadingMode::gouraud:
          for (int k = 0; k < 3; ++k) __builtin_prefetch(colour_at_ + v[k]);
          break;
        case ShadingMode::phong:
          for (int k = 0; k < 3; ++k) __builtin_prefetch(normal_at_ + v[k], 0, 2);
          [[fallthrough]];
        case ShadingMode::flat:
          if (position_at_)
            for (int k = 0; k < 3; ++k) __builtin_prefetch(position_at_ + v[k], 0, 2);
          break;
      }
    }
  }

 private:
  // The arrays' elements of the object's first vertex. The vertex stage
  // sizes each array for the shading modes that read it (Frame), so an
  // object of a mode is always inside its arrays, except for positions in
  // a depth-only frame, which has none.
  void aim(const ObjectFrame& o) {
    shading_ = o.shading;
    screen_at_ = screen_ + o.vertex_base;
    colour_at_ = shading_ == ShadingMode::gouraud ? colour_ + (o.vertex_base - colour_first_) : nullptr;
    normal_at_ = shading_ == ShadingMode::phong ? normal_ + o.vertex_base : nullptr;
    position_at_ = position_ && shading_ != ShadingMode::gouraud ? position_ + o.vertex_base : nullptr;
  }

  const Frame& f_;
  BinReader indices_, vertices_;
  ObjectCursor index_object_, vertex_object_;
  const ScreenVertex* screen_;
  const glm::vec3* colour_;  // Gouraud vertex v's colour at v - colour_first_
  std::uint32_t colour_first_;
  const glm::vec3 *normal_, *position_;
  // Of vertex_object_ (aim).
  ShadingMode shading_ = ShadingMode::flat;
  const ScreenVertex* screen_at_ = nullptr;
  const glm::vec3 *colour_at_ = nullptr, *normal_at_ = nullptr, *position_at_ = nullptr;
};

HWY_INLINE std::uint64_t Bits(DI di, MI m) {
  std::uint8_t bytes[8] = {};
  hn::StoreMaskBits(di, m, bytes);
  std::uint64_t bits;
  std::memcpy(&bits, bytes, sizeof bits);
  return bits;
}

// The depth test of batch lane l's covered centres of sample s against that
// sample's planes; returns whether any passed. The centres of one triangle
// are distinct pixels, so testing a row's covered centres together is the
// same as testing them one at a time (the same depths, the same LESS). A
// box with few covered centres (most of a dense mesh's) is tested one by
// one; the rows need masked loads and stores that cannot touch pixels
// beyond the box (AVX2 and AVX-512), so the baseline target tests one by one.
// Boxes of 8 x 8 read the depths SmallTriangles stored (one store a centre
// for all lanes); 16 x 16 boxes recompute them from the edge values, since a
// row of 16 stored depths lies in 16 cache lines (its gather was the batch's
// longest wait on the big sphere), and storing 256 per lane cost more.
template <int kBox>
HWY_INLINE bool DepthTest(const SmallBatch& b, int s, int l, float* depth, std::uint32_t* ids, std::uint32_t id) {
  constexpr int kWords = kBox * kBox / 32, kRowsPerPair = 64 / kBox;
  constexpr std::uint64_t kRowMask = (std::uint64_t(1) << kBox) - 1;
  const std::uint32_t* words = &b.covered[s * kWords][0];  // word w of lane l: words[w * kBatch + l]
  const int origin = b.origin[s][l];
  // E1 and E2 at centre (i, j) of the box as SmallTriangles' planes give
  // them (in wrapping 32-bit arithmetic, exact within the box), and the
  // depth there.
  const auto edge = [&](int i, int j) {
    return std::pair{static_cast<std::int32_t>(std::uint32_t(b.e1[s][l]) + std::uint32_t(i) * std::uint32_t(b.e1_x[l]) +
                                               std::uint32_t(j) * std::uint32_t(b.e1_y[l])),
                     static_cast<std::int32_t>(std::uint32_t(b.e2[s][l]) + std::uint32_t(i) * std::uint32_t(b.e2_x[l]) +
                                               std::uint32_t(j) * std::uint32_t(b.e2_y[l]))};
  };
  const auto depth_at = [&](int i, int j) {
    const auto [e1, e2] = edge(i, j);
    return b.z0[l] + float(e1) * b.dz1[l] + float(e2) * b.dz2[l];
  };
  // The covered bits two words at a time (an 8 x 8 box's all at once), for
  // both ways of testing them.
  static_assert(kWords % 2 == 0);
  std::uint64_t pairs[kWords / 2];
  int count = 0;
  for (int w = 0; w < kWords; w += 2) {
    pairs[w / 2] = words[w * kBatch + l] | std::uint64_t(words[(w + 1) * kBatch + l]) << 32;
    count += std::popcount(pairs[w / 2]);
  }
  bool won = false;
  if (HWY_TARGET > HWY_AVX2 || count <= 3) {
    for (int w = 0; w < kWords / 2; ++w)
      for (std::uint64_t bits = pairs[w]; bits; bits &= bits - 1) {
        const int q = 64 * w + std::countr_zero(bits), i = q % kBox, j = q / kBox;
        const int index = origin + j * kTileSize + i;
        const float z = kBox == 8 ? b.z[s * 64 + q][l] : depth_at(i, j);
        if (z < depth[index]) {
          depth[index] = z;
          ids[index] = id;
          won = true;
        }
      }
    return won;
  }
  const hn::CappedTag<float, kBox> d;
  const hn::RebindToSigned<decltype(d)> di;
  const hn::RebindToUnsigned<decltype(d)> du;
  const int N = static_cast<int>(hn::Lanes(d));
  const std::uint32_t lane_bits = N >= 32 ? ~0u : (1u << N) - 1;
  const auto lane = hn::Iota(du, 0);
  const auto lane_e1 = hn::Mul(lane, hn::Set(du, std::uint32_t(b.e1_x[l])));
  const auto lane_e2 = hn::Mul(lane, hn::Set(du, std::uint32_t(b.e2_x[l])));
  const auto vz0 = hn::Set(d, b.z0[l]), vdz1 = hn::Set(d, b.dz1[l]), vdz2 = hn::Set(d, b.dz2[l]);
  for (int w = 0; w < kWords / 2; ++w) {
    const std::uint64_t bits = pairs[w];
    for (int r = 0; r < kRowsPerPair && bits >> (kBox * r); ++r) {
      const int j = w * kRowsPerPair + r;
      const auto row = static_cast<std::uint32_t>((bits >> (kBox * r)) & kRowMask);
      for (int i = 0; row >> i; i += N) {
        const std::uint32_t in = (row >> i) & lane_bits;
        if (!in) continue;
        const std::uint8_t in_bytes[4] = {static_cast<std::uint8_t>(in), static_cast<std::uint8_t>(in >> 8), 0, 0};
        const auto covered = hn::LoadMaskBits(d, in_bytes);
        float* z_plane = depth + origin + j * kTileSize + i;
        const auto z = [&] {
          if constexpr (kBox == 8) {
            const float* z = &b.z[s * 64 + kBox * j + i][l];
#if HWY_TARGET == HWY_AVX2
            // Eight loads, not a gather (docs/performance.md, row 76).
            return hn::Vec<decltype(d)>{_mm256_setr_ps(z[0], z[kBatch], z[2 * kBatch], z[3 * kBatch], z[4 * kBatch],
                                                       z[5 * kBatch], z[6 * kBatch], z[7 * kBatch])};
#else
            return hn::GatherIndex(d, z, hn::Mul(hn::Iota(di, 0), hn::Set(di, kBatch)));  // the row's next centres
#endif
          }
          const auto [e1, e2] = edge(i, j);
          const auto at1 = hn::BitCast(di, hn::Add(hn::Set(du, static_cast<std::uint32_t>(e1)), lane_e1));
          const auto at2 = hn::BitCast(di, hn::Add(hn::Set(du, static_cast<std::uint32_t>(e2)), lane_e2));
          return hn::Add(hn::Add(vz0, hn::Mul(hn::ConvertTo(d, at1), vdz1)), hn::Mul(hn::ConvertTo(d, at2), vdz2));
        }();
        won |= DepthTestRow(d, covered, z, z_plane, ids + origin + j * kTileSize + i, id);
      }
    }
  }
  return won;
}

// set_color_planes() for the batch's Gouraud lanes: the planes put back in
// the order of the vertices they interpolate from (a back face's raster
// vertices 1 and 2 are its vertices 2 and 1), each vertex's colour read
// (a double-sided back face's from color_back), then the same sums in the
// same order.
template <class V>
HWY_INLINE void GouraudPlanes(const Frame& f, DI di, MI back, const V (&c)[3], const V (&gx)[3], const V (&gy)[3],
                              SmallBatch& b) {
  const hn::RebindToFloat<DI> df;
  std::uint8_t bytes[8];
  std::memcpy(bytes, &b.gouraud, sizeof bytes);
  const MI gouraud = hn::LoadMaskBits(di, bytes);
  const MI back_lanes = hn::And(back, gouraud);
  const bool any_back = !hn::AllFalse(di, back_lanes);
  const auto fback = hn::RebindMask(df, back);
  const V qc[3] = {c[0], hn::IfThenElse(fback, c[2], c[1]), hn::IfThenElse(fback, c[1], c[2])};
  const V qx[3] = {gx[0], hn::IfThenElse(fback, gx[2], gx[1]), hn::IfThenElse(fback, gx[1], gx[2])};
  const V qy[3] = {gy[0], hn::IfThenElse(fback, gy[2], gy[1]), hn::IfThenElse(fback, gy[1], gy[2])};
  const float* front_rgb = &f.color_front.values[0].x;
  const float* back_rgb = any_back ? &f.color_back.values[0].x : front_rgb;
  const VI first = hn::Set(di, static_cast<std::int32_t>(f.color_front.first)), three = hn::Set(di, 3);
  V color[3][3];  // [vertex][channel]
#if HWY_TARGET == HWY_AVX2
  // Each lane's colour loaded as four floats (the next colour's red, or
  // VertexColors' spare element, in the fourth) and transposed
  // (LoadRecords8): 24 loads for the batch instead of 9 gathers of 8, or
  // 18 with back faces. Lanes that are not Gouraud read colour 0.
  alignas(32) std::int32_t offsets[3][kBatch];
  for (int k = 0; k < 3; ++k)
    hn::Store(hn::IfThenElseZero(gouraud, hn::Mul(hn::Sub(hn::Load(di, b.vertex[k]), first), three)), di, offsets[k]);
  const std::uint64_t back_bits = any_back ? Bits(di, back_lanes) : 0;
  for (int k = 0; k < 3; ++k) {
    V col[4];
    LoadRecords8(df, [&](int l) { return (back_bits >> l & 1 ? back_rgb : front_rgb) + offsets[k][l]; }, col);
    for (int i = 0; i < 3; ++i) color[k][i] = col[i];
  }
#else
  for (int k = 0; k < 3; ++k) {
    const VI offset = hn::Mul(hn::Sub(hn::Load(di, b.vertex[k]), first), three);
    const VI at_front = hn::IfThenElseZero(hn::AndNot(back, gouraud), offset);
    const VI at_back = hn::IfThenElseZero(back_lanes, offset);
    for (int i = 0; i < 3; ++i) {
      color[k][i] = hn::GatherIndex(df, front_rgb + i, at_front);
      if (any_back)
        color[k][i] =
            hn::IfThenElse(hn::RebindMask(df, back_lanes), hn::GatherIndex(df, back_rgb + i, at_back), color[k][i]);
    }
  }
#endif
  const auto mix = [&](const V (&q)[3], int i) {
    return hn::Add(hn::Add(hn::Mul(q[0], color[0][i]), hn::Mul(q[1], color[1][i])), hn::Mul(q[2], color[2][i]));
  };
  const auto sum = [](const V (&q)[3]) { return hn::Add(hn::Add(q[0], q[1]), q[2]); };
  hn::StoreInterleaved4(mix(qc, 0), mix(qc, 1), mix(qc, 2), sum(qc), df, &b.color_c[0][0]);
  hn::StoreInterleaved4(mix(qx, 0), mix(qx, 1), mix(qx, 2), sum(qx), df, &b.color_gx[0][0]);
  hn::StoreInterleaved4(mix(qy, 0), mix(qy, 1), mix(qy, 2), sum(qy), df, &b.color_gy[0][0]);
}

// Lanes [0, b.count) with their vertex indices set and b.candidate marking
// the unclipped ones. Multisampled (pattern not null, at most
// kBatchSamples samples), sample s of a pixel is its centre in the triangle
// moved by minus the sample's offset, as rasterize_samples() does: the
// original edge functions at the centre plus the offset.
template <int kSamples>
void SmallTriangles(const Frame& f, const TileRect& rect, const SamplePattern* pattern, SmallBatch& b) {
  const DI di;
  const DU du;
  const hn::RebindToFloat<DI> df;
  const hn::Half<DI> dhi;
  const hn::Half<decltype(df)> dhf;
  const hn::Repartition<double, decltype(df)> dd;
  const float* floats = reinterpret_cast<const float*>(f.screen.data());
  // Each lane's vertices k = 0, 1, 2 (ScreenVertex: x, y as words, z, 1/w
  // as floats).
  VI vx_k[3], vy_k[3];
  hn::Vec<decltype(df)> vz_k[3], vw_k[3];
#if HWY_TARGET == HWY_AVX2
  // A vertex is one 16-byte load, then transposed (LoadRecords8): 24 loads
  // for the batch instead of 12 gathers of 8.
  for (int k = 0; k < 3; ++k) {
    hn::Vec<decltype(df)> col[4];
    LoadRecords8(df, [&](int l) { return floats + 4 * b.vertex[k][l]; }, col);
    vx_k[k] = hn::BitCast(di, col[0]), vy_k[k] = hn::BitCast(di, col[1]), vz_k[k] = col[2], vw_k[k] = col[3];
  }
#else
  const std::int32_t* words = reinterpret_cast<const std::int32_t*>(f.screen.data());
  for (int k = 0; k < 3; ++k) {
    const VI at = hn::ShiftLeft<2>(hn::Load(di, b.vertex[k]));  // word index of x
    vx_k[k] = hn::GatherIndex(di, words, at), vy_k[k] = hn::GatherIndex(di, words + 1, at);
    vz_k[k] = hn::GatherIndex(df, floats + 2, at), vw_k[k] = hn::GatherIndex(df, floats + 3, at);
  }
#endif
  const VI x0 = vx_k[0], y0 = vy_k[0], x1 = vx_k[1], y1 = vy_k[1], x2 = vx_k[2], y2 = vy_k[2];
  const VI zero = hn::Zero(di), half = hn::Set(di, kSubpixel / 2);
  const MI lanes = hn::FirstN(di, static_cast<std::size_t>(b.count));
  const VI area = EdgeFunction(x0, y0, x1, y1, x2, y2);
  const MI back = hn::Lt(area, zero);
  // Raster order: a back face swaps vertices 1 and 2.
  const VI rx1 = hn::IfThenElse(back, x2, x1), ry1 = hn::IfThenElse(back, y2, y1);
  const VI rx2 = hn::IfThenElse(back, x1, x2), ry2 = hn::IfThenElse(back, y1, y2);
  const VI lo_x = hn::Min(hn::Min(x0, x1), x2), hi_x = hn::Max(hn::Max(x0, x1), x2);
  const VI lo_y = hn::Min(hn::Min(y0, y1), y2), hi_y = hn::Max(hn::Max(y0, y1), y2);
  const VI near_limit = hn::Set(di, 64 * kSubpixel), box_limit = hn::Set(di, BatchBox(kSamples));
  MI fast = hn::And(lanes, hn::And(hn::Lt(hn::Sub(hi_x, lo_x), near_limit), hn::Lt(hn::Sub(hi_y, lo_y), near_limit)));
  // Each sample's pixel box (pixel_box() of the moved corners), clipped to
  // the tile (end exclusive): the first and one less than the count.
  constexpr int samples = kSamples;
  VI bx0[kBatchSamples], by0[kBatchSamples], w[kBatchSamples], h[kBatchSamples];
  std::int32_t sx[kBatchSamples], sy[kBatchSamples];  // the sample's offset, 1/256 pixel
  for (int s = 0; s < samples; ++s) {
    const WindowOffset o = kSamples > 1 ? window_offset(*pattern, s) : WindowOffset{0, 0};
    sx[s] = subpixel_offset(o.x), sy[s] = subpixel_offset(o.y);
    const VI mlo_x = hn::Sub(lo_x, hn::Set(di, sx[s])), mhi_x = hn::Sub(hi_x, hn::Set(di, sx[s]));
    const VI mlo_y = hn::Sub(lo_y, hn::Set(di, sy[s])), mhi_y = hn::Sub(hi_y, hn::Set(di, sy[s]));
    bx0[s] = hn::Max(hn::Set(di, rect.x0),
                     hn::ShiftRight<kSubpixelBits>(hn::Add(mlo_x, hn::Set(di, kSubpixel - 1 - kSubpixel / 2))));
    by0[s] = hn::Max(hn::Set(di, rect.y0),
                     hn::ShiftRight<kSubpixelBits>(hn::Add(mlo_y, hn::Set(di, kSubpixel - 1 - kSubpixel / 2))));
    const VI bx1 = hn::Min(hn::Min(hn::Set(di, f.width - 1), hn::ShiftRight<kSubpixelBits>(hn::Sub(mhi_x, half))),
                           hn::Set(di, rect.x1 - 1));
    const VI by1 = hn::Min(hn::Min(hn::Set(di, f.height - 1), hn::ShiftRight<kSubpixelBits>(hn::Sub(mhi_y, half))),
                           hn::Set(di, rect.y1 - 1));
    w[s] = hn::Sub(bx1, bx0[s]), h[s] = hn::Sub(by1, by0[s]);
    fast = hn::And(fast, hn::And(hn::Lt(w[s], box_limit), hn::Lt(h[s], box_limit)));
  }
  b.box = 8;
  if constexpr (BatchBox(kSamples) > 8) {
    // The loop below covers the largest box of the lanes: a few lanes over
    // 8 x 8 among small ones would widen it for all, and cost more than
    // the scalar path takes for them. A scalar triangle of such a box
    // costs about as much as kScalarCost centres of the loop (on the bench
    // scenes any cost from 24 up to always taking the lanes measured alike).
    constexpr int kScalarCost = 32;
    const VI small_limit = hn::Set(di, 8);
    const MI small = hn::And(fast, hn::And(hn::Lt(w[0], small_limit), hn::Lt(h[0], small_limit)));
    const auto extent = [&](MI m) {
      return (hn::GetLane(hn::MaxOfLanes(di, hn::IfThenElseZero(m, w[0]))) + 1) *
             (hn::GetLane(hn::MaxOfLanes(di, hn::IfThenElseZero(m, h[0]))) + 1);
    };
    const int large = std::popcount(Bits(di, hn::AndNot(small, fast)) & b.candidate);
    if (large && extent(fast) > extent(small) + kScalarCost * large)
      fast = small;
    else if (large)
      b.box = BatchBox(kSamples);
  }
  b.fast = Bits(di, fast) & b.candidate;
  if (!b.fast) return;
  b.back = Bits(di, back);
  const VI vx[3] = {x0, rx1, rx2}, vy[3] = {y0, ry1, ry2};
  // Depth: z0 + float(E1) dz1 + float(E2) dz2, with dz_k = float((z_k - z0) / 2A)
  // as in rasterize(); 1 / 2A, dz and the planes in double as there.
  const auto fback = hn::RebindMask(df, back);
  const auto z0 = vz_k[0];
  const auto z1 = hn::IfThenElse(fback, vz_k[2], vz_k[1]), z2 = hn::IfThenElse(fback, vz_k[1], vz_k[2]);
  const decltype(z0) inv_w[3] = {vw_k[0], hn::IfThenElse(fback, vw_k[2], vw_k[1]),
                                 hn::IfThenElse(fback, vw_k[1], vw_k[2])};
  const VI rarea = hn::IfThenElse(back, hn::Neg(area), area);
  const auto dzr1 = hn::Sub(z1, z0), dzr2 = hn::Sub(z2, z0);
  // The planes' origin: the box's first centre (bary_planes() in
  // rasterize()), multisampled the tile's first centre (rasterize_samples()).
  const VI px = kSamples > 1 ? hn::Set(di, rect.x0) : bx0[0], py = kSamples > 1 ? hn::Set(di, rect.y0) : by0[0];
  const VI pcx = hn::Add(hn::ShiftLeft<kSubpixelBits>(px), half), pcy = hn::Add(hn::ShiftLeft<kSubpixelBits>(py), half);
  const VI tx = hn::Sub(px, hn::Set(di, rect.x0)), ty = hn::Sub(py, hn::Set(di, rect.y0));
  VI u[3];  // unbiased edge values at the planes' origin
  for (int k = 0; k < 3; ++k)
    u[k] = EdgeFunction(vx[(k + 1) % 3], vy[(k + 1) % 3], vx[(k + 2) % 3], vy[(k + 2) % 3], pcx, pcy);
  const EdgeSteps steps[3] = {Steps(di, rx1, ry1, rx2, ry2, pcx, pcy), Steps(di, rx2, ry2, x0, y0, pcx, pcy),
                              Steps(di, x0, y0, rx1, ry1, pcx, pcy)};
  hn::Vec<decltype(dhf)> dz1h[2], dz2h[2], ch[3][2], gxh[3][2], gyh[3][2];
  for (int part = 0; part < 2; ++part) {
    const auto lo_f = [&](auto v) { return part ? hn::UpperHalf(dhf, v) : hn::LowerHalf(dhf, v); };
    const auto lo_i = [&](VI v) { return part ? hn::UpperHalf(dhi, v) : hn::LowerHalf(dhi, v); };
    const auto inv_area2 = hn::Div(hn::Set(dd, 1.0), hn::PromoteTo(dd, lo_i(rarea)));
    dz1h[part] = hn::DemoteTo(dhf, hn::Mul(hn::PromoteTo(dd, lo_f(dzr1)), inv_area2));
    dz2h[part] = hn::DemoteTo(dhf, hn::Mul(hn::PromoteTo(dd, lo_f(dzr2)), inv_area2));
    const auto dox = hn::PromoteTo(dd, lo_i(tx)), doy = hn::PromoteTo(dd, lo_i(ty));
    for (int k = 0; k < 3; ++k) {
      const auto scale = hn::Mul(inv_area2, hn::PromoteTo(dd, lo_f(inv_w[k])));
      const auto gx = hn::Mul(hn::PromoteTo(dd, lo_i(steps[k].sx)), scale);
      const auto gy = hn::Mul(hn::PromoteTo(dd, lo_i(steps[k].sy)), scale);
      const auto c = hn::Sub(hn::Sub(hn::Mul(hn::PromoteTo(dd, lo_i(u[k])), scale), hn::Mul(gx, dox)), hn::Mul(gy, doy));
      ch[k][part] = hn::DemoteTo(dhf, c);
      gxh[k][part] = hn::DemoteTo(dhf, gx);
      gyh[k][part] = hn::DemoteTo(dhf, gy);
    }
  }
  const auto dz1 = hn::Combine(df, dz1h[1], dz1h[0]), dz2 = hn::Combine(df, dz2h[1], dz2h[0]);
  hn::Vec<decltype(df)> plane_c[3], plane_gx[3], plane_gy[3];
  for (int k = 0; k < 3; ++k) {
    plane_c[k] = hn::Combine(df, ch[k][1], ch[k][0]);
    plane_gx[k] = hn::Combine(df, gxh[k][1], gxh[k][0]);
    plane_gy[k] = hn::Combine(df, gyh[k][1], gyh[k][0]);
    hn::Store(plane_c[k], df, b.c[k]);
    hn::Store(plane_gx[k], df, b.gx[k]);
    hn::Store(plane_gy[k], df, b.gy[k]);
  }
  if (b.gouraud & b.fast) GouraudPlanes(f, di, back, plane_c, plane_gx, plane_gy, b);
  // The depth planes; the steps of E1 and E2 are the same for every sample.
  hn::Store(z0, df, b.z0);
  hn::Store(dz1, df, b.dz1);
  hn::Store(dz2, df, b.dz2);
  hn::Store(steps[1].sx, di, b.e1_x);
  hn::Store(steps[1].sy, di, b.e1_y);
  hn::Store(steps[2].sx, di, b.e2_x);
  hn::Store(steps[2].sy, di, b.e2_y);
  // Each sample's coverage, in boxes of side kBox.
  const auto cover = [&](auto box) {
    constexpr int kBox = decltype(box)::value, kCells = kBox * kBox, kRowsPerWord = 32 / kBox;
    static_assert(kCells * kSamples <= kBatchCells);
    for (int s = 0; s < samples; ++s) {
      hn::Store(hn::Add(hn::Mul(hn::Sub(by0[s], hn::Set(di, rect.y0)), hn::Set(di, kTileSize)),
                        hn::Sub(bx0[s], hn::Set(di, rect.x0))),
                di, b.origin[s]);
      // Edge values at the sample of the box's first pixel (the moved
      // triangle's at its centre; the fill rule's bias is the same).
      const VI ox = hn::Add(hn::ShiftLeft<kSubpixelBits>(bx0[s]), hn::Set(di, kSubpixel / 2 + sx[s]));
      const VI oy = hn::Add(hn::ShiftLeft<kSubpixelBits>(by0[s]), hn::Set(di, kSubpixel / 2 + sy[s]));
      // One sample: the planes' origin is this point, their edges these.
      const EdgeSteps e[3] = {kSamples > 1 ? Steps(di, rx1, ry1, rx2, ry2, ox, oy) : steps[0],
                              kSamples > 1 ? Steps(di, rx2, ry2, x0, y0, ox, oy) : steps[1],
                              kSamples > 1 ? Steps(di, x0, y0, rx1, ry1, ox, oy) : steps[2]};
      // Centres row by row up to the largest box of the batch's lanes.
      const int last_i = hn::GetLane(hn::MaxOfLanes(di, hn::IfThenElseZero(fast, w[s])));
      const int last_j = hn::GetLane(hn::MaxOfLanes(di, hn::IfThenElseZero(fast, h[s])));
      std::uint32_t* words = &b.covered[s * kCells / 32][0];
      VI row1 = kSamples > 1 ? EdgeFunction(rx2, ry2, x0, y0, ox, oy) : u[1];  // unbiased
      VI row2 = kSamples > 1 ? EdgeFunction(x0, y0, rx1, ry1, ox, oy) : u[2];
      hn::Store(row1, di, b.e1[s]);
      hn::Store(row2, di, b.e2[s]);
      VI row[3] = {e[0].e, e[1].e, e[2].e};
      VI word = zero;  // the covered bits of rows j - j % kRowsPerWord to j
      for (int j = 0; j <= last_j; ++j) {
        const MI row_in = hn::Gt(h[s], hn::Set(di, j - 1));
        VI at[3] = {row[0], row[1], row[2]}, at1 = row1, at2 = row2;
        for (int i = 0; i <= last_i; ++i) {
          const int q = kBox * j + i;
          const MI in_box = hn::And(row_in, hn::Gt(w[s], hn::Set(di, i - 1)));
          const MI inside = hn::AndNot(hn::Lt(hn::Or(hn::Or(at[0], at[1]), at[2]), zero), in_box);
          word = hn::Or(word, hn::IfThenElseZero(inside, hn::Set(di, std::int32_t(1u << (q & 31)))));
          for (int k = 0; k < 3; ++k) at[k] = hn::Add(at[k], e[k].sx);
          if constexpr (kBox == 8) {
            hn::Store(hn::Add(hn::Add(z0, hn::Mul(hn::ConvertTo(df, at1), dz1)), hn::Mul(hn::ConvertTo(df, at2), dz2)),
                      df, b.z[s * 64 + q]);
            at1 = hn::Add(at1, e[1].sx), at2 = hn::Add(at2, e[2].sx);
          }
        }
        if (j % kRowsPerWord == kRowsPerWord - 1 || j == last_j) {
          hn::Store(hn::BitCast(du, word), du, words + j / kRowsPerWord * kBatch);
          word = zero;
        }
        for (int k = 0; k < 3; ++k) row[k] = hn::Add(row[k], e[k].sy);
        if constexpr (kBox == 8) row1 = hn::Add(row1, e[1].sy), row2 = hn::Add(row2, e[2].sy);
      }
      // The words below last_j's were stored; the rest are zero (all of them
      // when last_j is -1: every lane's box of this sample outside the tile).
      for (int k = (last_j + kRowsPerWord) / kRowsPerWord; k < kCells / 32; ++k)
        hn::Store(hn::Zero(du), du, words + k * kBatch);
    }
  };
  if constexpr (BatchBox(kSamples) > 8)
    if (b.box > 8) return cover(std::integral_constant<int, BatchBox(kSamples)>());
  cover(std::integral_constant<int, 8>());
}
#endif

}  // namespace

void RasterizeTile(const Frame& frame, const std::vector<SetupChunk>& chunks, int tile, const TileRect& rect,
                   TileBuffers& buf) {
  const SamplePattern* pattern = frame.samples > 1 ? standard_pattern(frame.samples) : nullptr;
  if (pattern)
    buf.samples.clear(pattern->count);
  else
    std::fill_n(buf.depth, kTileSize * kTileSize, 1.0f), std::fill_n(buf.id, kTileSize * kTileSize, TileBuffers::kEmpty);
  buf.entries.clear();
  buf.blend.clear();
  const auto draw = [&](const Corners& t) {
    const ObjectFrame& o = frame.objects[t.object];
    const std::uint32_t material =
        o.mesh->triangle_material.empty() ? o.material : o.mesh->triangle_material[t.triangle];
    const glm::uvec3 tri = o.vertex_base + o.mesh->triangles[t.triangle];
    // Multisampled frames alpha-test MASK per pixel (docs/shading.md, "Alpha").
    if (const AlphaMode alpha = frame.materials[material].alpha; alpha != AlphaMode::opaque) {
      const TileEntry entry{o.shading, t.back_face, false, material, {tri.x, tri.y, tri.z}, t.bary, {}, {}};
      if (pattern && alpha == AlphaMode::mask)
        masked_samples(frame, t, entry, rect, *pattern, buf);
      else
        alpha_triangle(frame, t, entry, rect, buf);
      return;
    }
    // Only a triangle that wins a pixel (for now) needs an entry.
    const auto id = static_cast<std::uint32_t>(buf.entries.size());
    BaryPlanes planes;
    if (pattern ? !rasterize_samples(t, id, rect, *pattern, buf.samples, planes)
                : !rasterize(t, id, rect, buf.depth, buf.id, &planes))
      return;
    TileEntry& e = buf.entries.emplace_back();
    const bool gouraud = o.shading == ShadingMode::gouraud;
    e = {o.shading, t.back_face, gouraud && !frame.materials[material].textured, material, {tri.x, tri.y, tri.z},
         t.bary, planes, {}};
    if (gouraud) set_color_planes(frame, e);
  };
  for (const SetupChunk& chunk : chunks) {
    const std::vector<std::uint32_t>& bin = chunk.bins[tile];
    if (bin.empty()) continue;
    BinReader reader(frame, chunk);
#if HWY_TARGET != HWY_SCALAR
    if ((!pattern || pattern->count == 2 || pattern->count == 4) && hn::Lanes(DI()) <= kBatch) {
      const int lanes = static_cast<int>(hn::Lanes(DI()));
      SmallBatch b;
      ObjectCursor object;
      // Each sample's depth and id planes, looked up once per bin.
      const int samples = pattern ? pattern->count : 1;
      float* depth_planes[kBatchSamples] = {buf.depth};
      std::uint32_t* id_planes[kBatchSamples] = {buf.id};
      for (int s = 0; pattern && s < samples; ++s)
        depth_planes[s] = buf.samples.depth_plane(s), id_planes[s] = buf.samples.id_plane(s);
      Lookahead ahead(frame, chunk);
      ahead.indices(bin, 0, 2 * lanes);
      ahead.vertices(bin, 0, lanes);
      for (std::size_t next = 0; next < bin.size();) {
        ahead.indices(bin, next + 2 * lanes, next + 3 * lanes);
        ahead.vertices(bin, next + lanes, next + 2 * lanes);
        b.count = static_cast<int>(std::min<std::size_t>(lanes, bin.size() - next));
        b.candidate = 0;
        b.gouraud = 0;
        for (int l = 0; l < b.count; ++l) {
          const std::uint32_t ref = bin[next + l];
          std::uint32_t v[3] = {0, 0, 0};
          if (!(ref & kClippedBit)) {
            b.at[l] = reader.locate(ref);
            object.at(frame, b.at[l].object);
            const glm::uvec3 tri = object.o->vertex_base + object.triangles[b.at[l].triangle];
            v[0] = tri.x, v[1] = tri.y, v[2] = tri.z;
            b.candidate |= std::uint64_t(1) << l;
            if (object.o->shading == ShadingMode::gouraud) b.gouraud |= std::uint64_t(1) << l;
          }
          for (int k = 0; k < 3; ++k) b.vertex[k][l] = static_cast<std::int32_t>(v[k]);
        }
        for (int l = b.count; l < lanes; ++l)
          for (int k = 0; k < 3; ++k) b.vertex[k][l] = 0;
        b.fast = 0;
        if (b.candidate) {
          if (!pattern)
            SmallTriangles<1>(frame, rect, pattern, b);
          else if (pattern->count == 2)
            SmallTriangles<2>(frame, rect, pattern, b);
          else
            SmallTriangles<4>(frame, rect, pattern, b);
        }
        for (int l = 0; l < b.count; ++l) {
          const std::uint64_t bit = std::uint64_t(1) << l;
          if (!(b.fast & bit)) {
            draw(b.candidate & bit ? reader.read(b.at[l]) : reader.read(bin[next + l]));
            continue;
          }
          object.at(frame, b.at[l].object);
          const std::uint32_t material = object.material(b.at[l].triangle);
          if (!object.opaque_material(frame, material)) {
            draw(reader.read(b.at[l]));
            continue;
          }
          const ObjectFrame& o = *object.o;
          const auto id = static_cast<std::uint32_t>(buf.entries.size());
          bool won = false;
          for (int s = 0; s < samples; ++s)
            won |= b.box > 8 ? DepthTest<BatchBox(1)>(b, s, l, depth_planes[s], id_planes[s], id)
                             : DepthTest<8>(b, s, l, depth_planes[s], id_planes[s], id);
          if (!won) continue;
          const bool back = b.back & bit;
          const bool textured = object.textured_material(frame, material);
          // Every field written here (the entries grow without zeroing).
          TileEntry& e = buf.entries.emplace_back();
          e.shading = o.shading;
          e.back_face = back;
          e.plain_color = (b.gouraud & bit) && !textured;
          e.material = material;
          for (int k = 0; k < 3; ++k) e.vertex[k] = static_cast<std::uint32_t>(b.vertex[k][l]);
          e.bary = nullptr;
          // The pixels of an untextured Gouraud or flat entry read only its
          // colour planes, unless the frame is stylised (TileEntry::planes).
          if (textured || o.shading == ShadingMode::phong || frame.stylised)
            for (int k = 0; k < 3; ++k) {
              const int j = back && k ? 3 - k : k;  // RasterCorners::source_vertex
              e.planes.c[j] = b.c[k][l];
              e.planes.gx[j] = b.gx[k][l];
              e.planes.gy[j] = b.gy[k][l];
            }
          else
            e.planes = {};
          if (b.gouraud & bit) {
            std::memcpy(e.color.c, b.color_c[l], sizeof e.color.c);
            std::memcpy(e.color.gx, b.color_gx[l], sizeof e.color.gx);
            std::memcpy(e.color.gy, b.color_gy[l], sizeof e.color.gy);
          } else {
            e.color = {};
          }
        }
        next += static_cast<std::size_t>(b.count);
      }
      continue;
    }
#endif
    for (std::uint32_t ref : bin) draw(reader.read(ref));
  }
}

}  // namespace valgus::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

namespace valgus::raster {

void VALGUS_RASTER_ENTRY(const Frame& frame, const std::vector<SetupChunk>& chunks, int tile, const TileRect& rect,
                         TileBuffers& buffers) {
  HWY_NAMESPACE::RasterizeTile(frame, chunks, tile, rect, buffers);
}

}  // namespace valgus::raster
