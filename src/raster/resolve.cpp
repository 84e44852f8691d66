// Shading of the visible pixels of a tile. Interpolation is perspective
// correct: screen-space barycentrics lambda_k (edge functions over 2A) are
// weighted by 1/w_k and renormalised (BaryPlanes in tile.h); clipped triangles then map their
// vertices' barycentrics back into the original triangle, whose vertex
// attributes are interpolated. Flat triangles and Phong pixels are lit
// here in SIMD batches; Gouraud pixels interpolate their vertices' colours.
#include "raster/resolve.h"

#include "image/srgb_code.h"
#include "raster/srgb_rows.h"
#include "raster/alpha_pass.h"
#include "raster/color_group.h"
#include "raster/phong_run.h"
#include "raster/textured_pixel.h"
#include "raster/stylise.h"
#include "raster/tile_interpolate.h"
#include "shading/batch.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace valgus::raster {
namespace {

// Where shaded pixels go: the float image as they are, or the 8-bit image
// as sRGB codes (the background encoded once).
// put() takes any pixel of the tile; put_covered() only one whose id names an
// entry (tile-local index), which lets the 8-bit target find its spans from
// the ids instead of tracking every pixel it is given.
class FloatPixels {
 public:
  FloatPixels(Image& image, const TileRect& rect, const glm::vec3& background)
      : image_(image), rect_(rect), background_(background) {}
  void put(int x, int y, const glm::vec3& c) { image_.at(x, y) = c; }
  void put_covered(int local, const glm::vec3& c) { put(rect_.x0 + local % kTileSize, rect_.y0 + local / kTileSize, c); }
  glm::vec3 get(int x, int y) const { return image_.at(x, y); }
  void put_background(int x, int y) { image_.at(x, y) = background_; }
  void start_row(int) {}
  // Background pixels are written as such: no row of scratch colours.
  float* scratch_row(int) { return nullptr; }

 private:
  Image& image_;
  TileRect rect_;
  glm::vec3 background_;
};

// Bit k set where ids[k] == id, for k < 16.
std::uint32_t equal_ids16(const std::uint32_t* ids, std::uint32_t id) {
  std::uint32_t same = 0;
#if defined(__SSE2__)
  const __m128i want = _mm_set1_epi32(static_cast<int>(id));
  for (int k = 0; k < 16; k += 4) {
    const __m128i four = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ids + k));
    same |= static_cast<std::uint32_t>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(four, want)))) << k;
  }
#else
  for (int k = 0; k < 16; ++k) same |= std::uint32_t(ids[k] == id) << k;
#endif
  return same;
}

// Bit x set where ids[x] is empty or x >= width, for a tile row.
std::uint64_t empty_ids(const std::uint32_t* ids, int width) {
  static_assert(kTileSize == 64);
  std::uint64_t empty = width < 64 ? ~std::uint64_t(0) << width : 0;
  for (int k = 0; k < kTileSize; k += 16)
    empty |= std::uint64_t(equal_ids16(ids + k, TileBuffers::kEmpty)) << k;
  return empty;
}

// The tile's colour buffer alone: what multisampling resolves from
// (raster/msaa_resolve.cpp), background pixels left as they are.
class TileColors {
 public:
  TileColors(TileBuffers& buf, const TileRect& rect) : color_(buf.color), rect_(rect) {}
  void put(int x, int y, const glm::vec3& c) { put_covered((y - rect_.y0) * kTileSize + (x - rect_.x0), c); }
  void put_covered(int local, const glm::vec3& c) {
    float* p = color_ + 3 * local;
    p[0] = c.x, p[1] = c.y, p[2] = c.z;
  }
  glm::vec3 get(int x, int y) const {
    const float* p = color_ + 3 * ((y - rect_.y0) * kTileSize + (x - rect_.x0));
    return {p[0], p[1], p[2]};
  }
  void put_background(int, int) {}
  void start_row(int) {}
  // Row y's colours, 3 floats a pixel from the tile's first column: any
  // value may be written to an empty pixel (nothing reads it).
  float* scratch_row(int y) { return color_ + 3 * (y - rect_.y0) * kTileSize; }

 private:
  float* color_;
  TileRect rect_;
};

// Collects the tile's colours in its float buffer, then encodes them row by
// row, SIMD-wide, into the 8-bit image. Only each row's span of shaded
// pixels is encoded (background pixels inside it filled in first); the
// background around it is copied as its code. The span is that of the
// row's covered ids joined with the pixels put() was given (blending and
// stylisation also colour background pixels): tracking it per pixel for
// every covered pixel cost a third of writing the lit colours back.
class SrgbPixels {
 public:
  SrgbPixels(SrgbImage& image, TileBuffers& buf, const TileRect& rect, const glm::vec3& background)
      : image_(image), tile_(buf, rect), color_(buf.color), ids_(buf.id), rect_(rect), background_(background) {
    const SrgbCodeTable& code = srgb_code_table();
    const std::uint8_t background_code[3] = {code(background.x), code(background.y), code(background.z)};
    for (int x = 0; x < kTileSize; ++x) std::copy_n(background_code, 3, background_row_ + 3 * x);
  }
  void put(int x, int y, const glm::vec3& c) {
    tile_.put(x, y, c);
    const int lx = x - rect_.x0, ly = y - rect_.y0;
    first_[ly] = std::min(first_[ly], lx);
    last_[ly] = std::max(last_[ly], lx);
  }
  void put_covered(int local, const glm::vec3& c) { tile_.put_covered(local, c); }
  glm::vec3 get(int x, int y) const { return tile_.get(x, y); }
  void put_background(int, int) {}  // see finish()
  float* scratch_row(int y) { return tile_.scratch_row(y); }  // finish() colours empty pixels itself
  // The tile's part of image row y is written by finish(), after the whole
  // tile is shaded: fetched now, so that finish()'s stores do not wait for
  // each line to be read first (a tile row is 3 cache lines of a 5.6 KB
  // image row: too short a stream for the hardware prefetcher; a read
  // prefetch gives the line exclusive, so the store needs no second request;
  // a write prefetch needs PRFCHW, beyond the baseline x86-64 this file is
  // built for).
  void start_row(int y) {
    first_[y - rect_.y0] = kTileSize;
    last_[y - rect_.y0] = -1;
    const std::uint8_t* row = image_.rgb.data() + 3 * (static_cast<std::size_t>(y) * image_.width + rect_.x0);
    const std::size_t bytes = 3 * static_cast<std::size_t>(rect_.width());
    for (std::size_t i = 0; i < bytes; i += 64) __builtin_prefetch(row + i);
    __builtin_prefetch(row + bytes - 1);
  }
  void finish() {
    for (int ly = 0; ly < rect_.height(); ++ly) {
      std::uint8_t* row = image_.rgb.data() + 3 * (static_cast<std::size_t>(rect_.y0 + ly) * image_.width + rect_.x0);
      const std::uint64_t empty = empty_ids(ids_ + ly * kTileSize, rect_.width());
      const int first_covered = std::countr_one(empty), last_covered = 63 - std::countl_one(empty);
      const int first = std::min({first_[ly], first_covered, rect_.width()});
      const int last = std::max(last_[ly], last_covered);
      fill_background(row, 0, first);
      if (last >= first) {
        float* colors = color_ + 3 * ly * kTileSize;
        // The empty pixels inside the span, from the row's mask.
        for (std::uint64_t gaps = empty & (~std::uint64_t(0) << first) & (~std::uint64_t(0) >> (63 - last)); gaps;
             gaps &= gaps - 1) {
          const int lx = std::countr_zero(gaps);
          colors[3 * lx] = background_.x, colors[3 * lx + 1] = background_.y, colors[3 * lx + 2] = background_.z;
        }
        encode_srgb(colors + 3 * first, 3 * std::size_t(last - first + 1), row + 3 * first);
      }
      fill_background(row, std::max(first, last + 1), rect_.width());
    }
  }

 private:
  // One copy of a row of background codes: storing 3 bytes a pixel one
  // pixel at a time cost a fifth of resolving a mostly empty tile. In
  // fixed-size pieces, the last one overlapping the one before (the codes
  // repeat every 3 bytes from the same start in both rows): GCC made the
  // variable-length memcpy a `rep movsq`, whose start-up for copies under
  // 200 bytes was a third of resolve_tile's samples on bunny-phong.
  void fill_background(std::uint8_t* row, int from, int to) const {
    if (to <= from) return;
    std::uint8_t* out = row + 3 * from;
    const std::uint8_t* codes = background_row_;
    const std::size_t n = 3 * std::size_t(to - from);
    if (n >= 16) {
      for (std::size_t i = 0; i + 16 <= n; i += 16) std::memcpy(out + i, codes + i, 16);
      std::memcpy(out + n - 16, codes + n - 16, 16);
    } else if (n >= 8) {
      std::memcpy(out, codes, 8);
      std::memcpy(out + n - 8, codes + n - 8, 8);
    } else if (n >= 4) {
      std::memcpy(out, codes, 4);
      std::memcpy(out + n - 4, codes + n - 4, 4);
    } else {
      std::memcpy(out, codes, 3);
    }
  }

  SrgbImage& image_;
  TileColors tile_;
  float* color_;
  const std::uint32_t* ids_;
  TileRect rect_;
  glm::vec3 background_;
  std::uint8_t background_row_[3 * kTileSize];  // the background's sRGB code, kTileSize times
  int first_[kTileSize], last_[kTileSize];  // span of shaded pixels per row
};

}  // namespace

// Flat shading: the lecture's constant shading, one geometric normal per
// triangle, lit at its centroid (a back face, double-sided, with -n); lit
// here for the triangles that won pixels, in SIMD batches like Phong pixels.
void light_flat_entries(const Frame& frame, TileBuffers& buf) {
  if (!frame.any_flat) return;  // a scan of every entry for none (2 % of a dense Gouraud frame)
  PhongPoints& points = buf.phong;
  points.count = 0;
  const auto flush_flat = [&] {
    if (points.count == 0) return;
    light_batch(frame, points.material, points.batch(points.count), points);
    const bool plain = !frame.materials[points.material].textured;
    for (int i = 0; i < points.count; ++i) {
      TileEntry& e = buf.entries[buf.flat_entry[i]];
      // The colour as constant planes ((c + 0 fx + 0 fy) / 1 is c exactly),
      // so that color_group.h colours flat pixels with Gouraud's.
      e.color = {{points.r[i], points.g[i], points.b[i], 1.0f}, {}, {}};
      e.plain_color = plain;
    }
    points.count = 0;
  };
  for (std::uint32_t k = 0; k < buf.entries.size(); ++k) {
    const TileEntry& e = buf.entries[k];
    if (e.shading != ShadingMode::flat) continue;
    if (e.material != points.material || points.count == kTileSize * kTileSize) {
      flush_flat();
      points.material = e.material;
    }
    const glm::vec3& p0 = frame.world_position[e.vertex[0]];
    const glm::vec3& p1 = frame.world_position[e.vertex[1]];
    const glm::vec3& p2 = frame.world_position[e.vertex[2]];
    const glm::vec3 n = geometric_normal(frame, e);
    buf.flat_entry[points.count] = k;
    if (frame.shadows) points.set_shadow(points.count, n, e.vertex[0]);
    points.set(points.count++, (p0 + p1 + p2) / 3.0f, n);
  }
  flush_flat();
  points.material = ~0u;
}

namespace {

// Writes a lit batch's colours to the pixels its points came from.
template <typename Points, typename Pixels>
void put_lit(Points& points, Pixels& out) {
  for (int i = 0; i < points.count; ++i) out.put_covered(points.pixel[i], {points.r[i], points.g[i], points.b[i]});
  points.count = 0;
}

// The end of the run of pixels from x on that share ids[x], at most x1.
// Runs on a dense mesh end every few pixels, unpredictably: the ids are
// compared 16 at a time into a bit mask (TileBuffers::id is padded for the
// reads past a row's end), without a branch per pixel.
int run_end(const std::uint32_t* ids, int x, int x1) {
  const std::uint32_t id = ids[x];
  for (int end = x + 1;;) {
    const std::uint32_t same = equal_ids16(ids + end, id) & ((1u << std::min(x1 - end, 16)) - 1);  // the row's pixels only
    const int length = std::countr_one(same);
    end += length;
    if (length < 16) return end;
  }
}

// out[k] = first + k for k < 16. Written out with vector instructions: GCC
// turned the plain loop, inside the loop over a run's groups of 16, into
// about 90 instructions of shuffles per run (a run is 2-3 pixels on a dense
// mesh).
void put_pixel_indices16(std::uint16_t* out, int first) {
#if defined(__SSE2__)
  const __m128i base = _mm_set1_epi16(static_cast<short>(first));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_add_epi16(base, _mm_setr_epi16(0, 1, 2, 3, 4, 5, 6, 7)));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 8),
                   _mm_add_epi16(base, _mm_setr_epi16(8, 9, 10, 11, 12, 13, 14, 15)));
#else
  for (int k = 0; k < 16; ++k) out[k] = static_cast<std::uint16_t>(first + k);
#endif
}

// Phong runs added to the batch whose interpolation waits until the batch
// is flushed or the list is full: one kernel call for many runs.
struct PendingRuns {
  static constexpr int kCapacity = 64;
  PhongRun run[kCapacity];
  int count = 0;

  void interpolate(const Frame& frame, PhongPoints& points) {
    interpolate_phong_runs(run, static_cast<std::size_t>(count), frame.world_position.data(),
                           frame.world_normal.data(), points.px, points.py, points.pz, points.nx, points.ny, points.nz);
    count = 0;
  }
};

// Adds the Phong pixels x0 <= x < x1 of row y, all won by entry e, to the
// batch: world position and normal for the whole run at once, when the
// pending runs are interpolated, made unit length batch-wide by flush
// (phong_run.h: the entry's planes and vertices read once, the same bits as
// barycentrics(), interpolate() and glm::normalize() per pixel).
void add_phong_run(const Frame& frame, const TileEntry& e, const TileRect& rect, int x0, int x1, int y,
                   PhongPoints& points, PendingRuns& pending) {
  if (pending.count == PendingRuns::kCapacity) pending.interpolate(frame, points);
  const int first = points.count, dx = x0 - rect.x0, dy = y - rect.y0, count = x1 - x0;
  pending.run[pending.count++] = {&e.planes, e.bary, e.vertex, e.back_face, dx, dy, count, first};
  // Whole groups of 16 (the array is padded): no branch on where the run ends.
  const int pixel = dy * kTileSize + dx;
  for (int j = 0; j < count; j += 16) put_pixel_indices16(points.pixel + first + j, pixel + j);
  // Shadow rays start off the triangle's plane (trace/ray_offset.h), so
  // they need its geometric normal, on the visible side.
  if (frame.shadows) {
    const glm::vec3 g = geometric_normal(frame, e);
    for (int j = 0; j < count; ++j)
      points.set_shadow(first + j, g, static_cast<std::uint32_t>(y * frame.width + x0 + j));
  }
  points.count += count;
}

template <typename Pixels>
void flush(const Frame& frame, PhongPoints& points, PendingRuns& pending, Pixels& out) {
  if (points.count == 0) return;
  pending.interpolate(frame, points);
  normalize_normals(points.nx, points.ny, points.nz, static_cast<std::size_t>(points.count));
  light_batch(frame, points.material, points.batch(points.count), points);
  put_lit(points, out);
}

template <typename Pixels>
void flush_textured(const Frame& frame, TexturedBatch& batch, Pixels& out) {
  if (batch.count == 0) return;
  light_textured_batch(frame, batch);
  put_lit(batch, out);
}

template <typename Pixels>
void resolve(const Frame& frame, TileBuffers& buf, const TileRect& rect, Pixels& out) {
  PhongPoints& phong = buf.phong;
  phong.count = 0;
  phong.material = ~0u;  // no batch yet, whatever the previous layer left
  PendingRuns pending;
  bool textured = false;  // of phong.material, decided when the batch's material changes
  const bool all_plain =
      std::all_of(buf.entries.begin(), buf.entries.end(), [](const TileEntry& e) { return e.plain_color; });
  for (int y = rect.y0; y < rect.y1; ++y) {
    out.start_row(y);
    const std::uint32_t* ids = buf.id + (y - rect.y0) * kTileSize - rect.x0;
    float* scratch = out.scratch_row(y);
    // The row's groups of sixteen pixels that are all background or plain
    // Gouraud or flat (color_group.h), coloured: the same colours as one at
    // a time below.
    const std::uint32_t grouped = scratch && !buf.entries.empty()
                                      ? color_groups(buf.entries.data(), ids + rect.x0, rect.width(), y - rect.y0,
                                                     scratch, all_plain)
                                      : 0;
    for (int x = rect.x0; x < rect.x1; ++x) {
      // A coloured group's pixels from x on (a run of background may have
      // ended inside it).
      if (const int lx = x - rect.x0; grouped >> (lx / 16) & 1) {
        x = rect.x0 + (lx | 15);
        continue;
      }
      if (ids[x] == TileBuffers::kEmpty) {
        // The background up to the next surface pixel, found 16 ids at a time.
        const int end = run_end(ids, x, rect.x1);
        for (; x < end; ++x) out.put_background(x, y);
        --x;
        continue;
      }
      const TileEntry& entry = buf.entries[ids[x]];
      const int local = (y - rect.y0) * kTileSize + (x - rect.x0);
      if (entry.shading != ShadingMode::phong && frame.materials[entry.material].textured) {
        out.put_covered(local, textured_entry_color(frame, entry, x - rect.x0, y - rect.y0));
        continue;
      }
      if (entry.shading == ShadingMode::flat) {
        out.put_covered(local, flat_color(entry));
        continue;
      }
      if (entry.shading == ShadingMode::gouraud) {
        out.put_covered(local, gouraud_color(entry, x - rect.x0, y - rect.y0));
        continue;
      }
      if (entry.material != phong.material) {
        flush(frame, phong, pending, out);
        phong.material = entry.material;
        textured = frame.materials[entry.material].textured;
      }
      if (textured) {
        // This pixel and the next ones of the row that the same entry won,
        // as far as the batch has room.
        if (buf.textured.count == kTexturedBatch) flush_textured(frame, buf.textured, out);
        const int end = std::min(run_end(ids, x, rect.x1), x + (kTexturedBatch - buf.textured.count));
        add_textured_run(frame, entry, rect, x - rect.x0, end - rect.x0, y - rect.y0, buf.textured);
        x = end - 1;
        continue;
      }
      // This pixel and the next ones of the row that the same entry won.
      const int end = run_end(ids, x, rect.x1);
      add_phong_run(frame, entry, rect, x, end, y, phong, pending);
      x = end - 1;
    }
  }
  flush(frame, phong, pending, out);
  flush_textured(frame, buf.textured, out);
  if (frame.stylised) stylise_tile(frame, buf, rect, out);
  // Multisampled tiles blend after their resolve (msaa_resolve.cpp: blend_samples).
  if (!buf.blend.empty() && frame.samples == 1) blend_tile(frame, buf, rect, out);
}

}  // namespace

void resolve_tile(const Frame& frame, TileBuffers& buffers, const TileRect& rect, Image& image) {
  light_flat_entries(frame, buffers);
  FloatPixels out(image, rect, frame.background);
  resolve(frame, buffers, rect, out);
}

void shade_tile(const Frame& frame, TileBuffers& buffers, const TileRect& rect) {
  TileColors out(buffers, rect);
  resolve(frame, buffers, rect, out);
}

void resolve_tile(const Frame& frame, TileBuffers& buffers, const TileRect& rect, SrgbImage& image) {
  light_flat_entries(frame, buffers);
  SrgbPixels out(image, buffers, rect, frame.background);
  resolve(frame, buffers, rect, out);
  out.finish();
}

}  // namespace valgus::raster
