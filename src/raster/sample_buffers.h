#pragma once
// A tile's multisample working memory (docs/design.md, "Multisampling"):
// per sample a depth and a triangle id plane of the tile's size, laid out
// plane by plane so that sample s is rasterized exactly like the
// one-sample depth and id buffers. Per thread, sized on the first
// multisampled tile; nothing frame-sized.
#include "raster/setup.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace valgus::raster {

// A pixel whose samples see more than one thing (a triangle and the
// background, or several triangles): its distinct triangles in sample
// order and how many samples each covers.
struct MixedPixel {
  std::uint16_t pixel;       // tile-local index
  std::uint8_t layers;       // distinct triangles
  std::uint8_t background;   // samples no triangle covers
  std::uint32_t id[16];      // the layers' triangles (kMaxSamples)
  std::uint8_t hits[16];
  std::uint16_t samples[16];  // which samples each layer covers (bit s: sample s)
};

struct SampleBuffers {
  static constexpr std::size_t kPlane = std::size_t(kTileSize) * kTileSize;
  static constexpr std::uint32_t kEmpty = ~0u;  // no triangle, as TileBuffers::kEmpty
  static constexpr std::size_t kPlanePad = 16;
  int count = 0;
  std::vector<float> depth;        // count planes
  std::vector<std::uint32_t> id;   // count planes
  std::vector<std::uint8_t> mixed;       // per pixel: its samples differ
  std::vector<MixedPixel> mixed_pixels;  // the tile's mixed pixels, in pixel order: the first mixed_count
  int mixed_count = 0;
  std::vector<float> sum;          // resolved linear RGB, 3 per pixel

  void clear(int samples) {
    count = samples;
    // Padded as TileBuffers' planes are, for the depth test's whole-vector
    // stores (rasterize_kernel.h, DepthTestRow).
    depth.assign(kPlane * samples + kPlanePad, 1.0f);
    id.assign(kPlane * samples + kPlanePad, kEmpty);
    mixed.resize(kPlane);
    sum.resize(3 * kPlane);
    mixed_pixels.resize(kPlane);  // sized once: no per-tile initialisation
    mixed_count = 0;
  }
  float* depth_plane(int s) { return depth.data() + kPlane * s; }
  std::uint32_t* id_plane(int s) { return id.data() + kPlane * s; }
};

}  // namespace valgus::raster
