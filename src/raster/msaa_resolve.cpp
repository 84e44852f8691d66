#include "raster/msaa_resolve.h"

#include "raster/resolve.h"
#include "raster/sample_pattern.h"
#include "raster/srgb_rows.h"

#include <algorithm>

namespace valgus::raster {
namespace {

// Turns the sample planes into fragment layers: per pixel, layer L names
// the L-th distinct triangle among its samples (in sample order) and how
// many samples it covers; the uncovered samples are counted apart. Leaves
// the nearest sample's depth in buffers.depth (the outline pass tests lines
// against it). Returns the largest number of triangles in one pixel.
int gather_layers(TileBuffers& buf, const TileRect& rect) {
  SampleBuffers& s = buf.samples;
  int layers = 0;
  for (int ly = 0; ly < rect.height(); ++ly)
    for (int lx = 0; lx < rect.width(); ++lx) {
      const std::size_t p = std::size_t(ly) * kTileSize + lx;
      std::uint32_t ids[kMaxSamples];
      std::uint8_t hits[kMaxSamples];
      int distinct = 0, empty = 0;
      float nearest = 1.0f;
      for (int k = 0; k < s.count; ++k) {
        nearest = std::min(nearest, s.depth_plane(k)[p]);
        const std::uint32_t id = s.id_plane(k)[p];
        if (id == SampleBuffers::kEmpty) {
          ++empty;
          continue;
        }
        int j = 0;
        while (j < distinct && ids[j] != id) ++j;
        if (j == distinct) ids[distinct] = id, hits[distinct++] = 0;
        ++hits[j];
      }
      for (int k = 0; k < s.count; ++k) {
        s.id_plane(k)[p] = k < distinct ? ids[k] : SampleBuffers::kEmpty;
        s.hits_plane(k)[p] = k < distinct ? hits[k] : 0;
      }
      s.background[p] = static_cast<std::uint8_t>(empty);
      buf.depth[p] = nearest;
      layers = std::max(layers, distinct);
    }
  return layers;
}

// Box filter in linear light: sum = (background samples / n) background +
// sum over layers of (its samples / n) colour. A pixel wholly inside one
// triangle is its colour exactly (weight 1, added to 0).
void resolve_sum(const Frame& frame, TileBuffers& buf, const TileRect& rect) {
  SampleBuffers& s = buf.samples;
  const int layers = gather_layers(buf, rect);
  const float per_sample = 1.0f / float(s.count);
  for (int ly = 0; ly < rect.height(); ++ly)
    for (int lx = 0; lx < rect.width(); ++lx) {
      const std::size_t p = std::size_t(ly) * kTileSize + lx;
      const float w = float(s.background[p]) * per_sample;
      for (int c = 0; c < 3; ++c) s.sum[3 * p + c] = w * frame.background[c];
    }
  for (int layer = 0; layer < layers; ++layer) {
    std::copy_n(s.id_plane(layer), SampleBuffers::kPlane, buf.id);
    shade_tile(frame, buf, rect);
    for (int ly = 0; ly < rect.height(); ++ly)
      for (int lx = 0; lx < rect.width(); ++lx) {
        const std::size_t p = std::size_t(ly) * kTileSize + lx;
        if (buf.id[p] == TileBuffers::kEmpty) continue;
        const float w = float(s.hits_plane(layer)[p]) * per_sample;
        for (int c = 0; c < 3; ++c) s.sum[3 * p + c] += w * buf.color[3 * p + c];
      }
  }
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
