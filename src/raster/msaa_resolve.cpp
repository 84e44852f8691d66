#include "raster/msaa_resolve.h"

#include "raster/alpha_pass.h"

#include "raster/resolve.h"
#include "raster/sample_pattern.h"
#include "raster/srgb_rows.h"

#include <algorithm>
#include <cstring>
#include <span>

namespace valgus::raster {
namespace {

static_assert(kMaxSamples == 16, "MixedPixel holds 16 layers");

std::span<const MixedPixel> mixed(const SampleBuffers& s) { return {s.mixed_pixels.data(), std::size_t(s.mixed_count)}; }

// Layer 0 of every pixel into buffers.id: what sample 0 sees, or for a
// pixel whose samples differ (mixed: at edges only), its first triangle;
// the nearest sample's depth into buffers.depth (the outline pass tests
// lines against it). Mixed pixels are listed with their distinct
// triangles in sample order and their sample counts. Returns the largest
// number of triangles in one pixel. Uniform pixels, nearly all of them, are
// decided by whole-row comparisons of the planes (vectorised).
int gather_layers(TileBuffers& buf) {
  SampleBuffers& s = buf.samples;
  const std::uint32_t* id0 = s.id_plane(0);
  std::copy_n(id0, SampleBuffers::kPlane, buf.id);
  std::copy_n(s.depth_plane(0), SampleBuffers::kPlane, buf.depth);
  std::fill(s.mixed.begin(), s.mixed.end(), std::uint8_t(0));
  std::uint8_t* __restrict mixed = s.mixed.data();
  float* __restrict nearest = buf.depth;
  for (int k = 1; k < s.count; ++k) {
    const std::uint32_t* __restrict idk = s.id_plane(k);
    const float* __restrict zk = s.depth_plane(k);
    for (std::size_t p = 0; p < SampleBuffers::kPlane; ++p) {
      mixed[p] |= static_cast<std::uint8_t>(idk[p] != id0[p]);
      nearest[p] = zk[p] < nearest[p] ? zk[p] : nearest[p];
    }
  }
  int layers = 1;
  // In pixel order, 8 flags a word: most pixels are not mixed (pixels
  // outside the tile's rectangle have no triangle in any sample, so none
  // is mixed).
  for (std::size_t word = 0; word < SampleBuffers::kPlane; word += 8) {
    std::uint64_t flags;
    std::memcpy(&flags, mixed + word, 8);
    if (flags == 0) continue;
    for (std::size_t p = word; p < word + 8; ++p) {
      if (!mixed[p]) continue;
      MixedPixel& m = s.mixed_pixels[s.mixed_count++];
      m.pixel = static_cast<std::uint16_t>(p);
      m.layers = 0, m.background = 0;
      for (int k = 0; k < s.count; ++k) {
        const std::uint32_t id = s.id_plane(k)[p];
        if (id == SampleBuffers::kEmpty) {
          ++m.background;
          continue;
        }
        int j = 0;
        while (j < m.layers && m.id[j] != id) ++j;
        if (j == m.layers) m.id[m.layers] = id, m.hits[m.layers] = 0, m.samples[m.layers++] = 0;
        ++m.hits[j];
        m.samples[j] = static_cast<std::uint16_t>(m.samples[j] | (1u << k));
      }
      buf.id[p] = m.id[0];  // a mixed pixel has at least one triangle
      layers = std::max<int>(layers, m.layers);
    }
  }
  return layers;
}

// The entry a mixed pixel's layer is shaded with: its triangle's, or with
// centroid sampling and the pixel only partly covered, a copy whose
// barycentric planes are moved so that the pixel centre evaluates at the
// mean of the covered samples (inside the triangle, which is convex, and
// inside the pixel). The planes are affine in window space, so the move is
// exact: c += gx ox + gy oy.
std::uint32_t shading_entry(const Frame& frame, TileBuffers& buf, const MixedPixel& m, int layer) {
  const std::uint32_t id = m.id[layer];
  if (!frame.centroid || m.hits[layer] == buf.samples.count) return id;
  const SamplePattern& pattern = *standard_pattern(buf.samples.count);
  int sx = 0, sy = 0;
  for (int k = 0; k < pattern.count; ++k)
    if (m.samples[layer] >> k & 1) sx += window_offset(pattern, k).x, sy += window_offset(pattern, k).y;
  const float ox = float(sx) / (16.0f * m.hits[layer]), oy = float(sy) / (16.0f * m.hits[layer]);
  TileEntry moved = buf.entries[id];
  move_planes(moved, ox, oy);
  buf.entries.push_back(moved);
  return static_cast<std::uint32_t>(buf.entries.size() - 1);
}

// Box filter in linear light. A uniform pixel is its triangle's colour (or
// the background) as it is; a mixed one (background samples / n)
// background + the sum over its layers of (samples / n) colour, added in
// layer order, so every run gives the same floats.
void resolve_sum(const Frame& frame, TileBuffers& buf, const TileRect& rect) {
  SampleBuffers& s = buf.samples;
  const int layers = gather_layers(buf);
  const float per_sample = 1.0f / float(s.count);
  // Once for all layers, before shading_entry copies entries (with their
  // colour): shade_tile does not light them again.
  light_flat_entries(frame, buf);
  if (frame.centroid)
    for (const MixedPixel& m : mixed(s)) buf.id[m.pixel] = shading_entry(frame, buf, m, 0);
  shade_tile(frame, buf, rect);
  for (int ly = 0; ly < rect.height(); ++ly)
    for (int lx = 0; lx < rect.width(); ++lx) {
      const std::size_t p = std::size_t(ly) * kTileSize + lx;
      const bool empty = buf.id[p] == TileBuffers::kEmpty;
      for (int c = 0; c < 3; ++c) s.sum[3 * p + c] = empty ? frame.background[c] : buf.color[3 * p + c];
    }
  for (const MixedPixel& m : mixed(s)) {
    const float wb = float(m.background) * per_sample, w0 = float(m.hits[0]) * per_sample;
    for (int c = 0; c < 3; ++c)
      s.sum[3 * m.pixel + c] = wb * frame.background[c] + w0 * buf.color[3 * m.pixel + c];
  }
  for (int layer = 1; layer < layers; ++layer) {
    std::fill_n(buf.id, SampleBuffers::kPlane, TileBuffers::kEmpty);
    for (const MixedPixel& m : mixed(s))
      if (layer < m.layers) buf.id[m.pixel] = shading_entry(frame, buf, m, layer);
    shade_tile(frame, buf, rect);
    for (const MixedPixel& m : mixed(s)) {
      if (layer >= m.layers) continue;
      const float w = float(m.hits[layer]) * per_sample;
      for (int c = 0; c < 3; ++c) s.sum[3 * m.pixel + c] += w * buf.color[3 * m.pixel + c];
    }
  }
  if (!buf.blend.empty()) blend_samples(frame, buf, rect, *standard_pattern(s.count));
}

}  // namespace

void resolve_multisampled(const Frame& frame, TileBuffers& buffers, const TileRect& rect, Image& image) {
  resolve_sum(frame, buffers, rect);
  for (int y = rect.y0; y < rect.y1; ++y)
    for (int x = rect.x0; x < rect.x1; ++x) {
      const float* c = buffers.samples.sum.data() + 3 * (std::size_t(y - rect.y0) * kTileSize + (x - rect.x0));
      image.at(x, y) = {c[0], c[1], c[2]};
    }
}

void resolve_multisampled(const Frame& frame, TileBuffers& buffers, const TileRect& rect, SrgbImage& image) {
  resolve_sum(frame, buffers, rect);
  for (int y = rect.y0; y < rect.y1; ++y)
    encode_srgb(buffers.samples.sum.data() + 3 * std::size_t(y - rect.y0) * kTileSize, 3 * std::size_t(rect.width()),
                image.rgb.data() + 3 * (std::size_t(y) * image.width + rect.x0));
}

}  // namespace valgus::raster
