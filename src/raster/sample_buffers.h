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

struct SampleBuffers {
  static constexpr std::size_t kPlane = std::size_t(kTileSize) * kTileSize;
  static constexpr std::uint32_t kEmpty = ~0u;  // no triangle, as TileBuffers::kEmpty
  int count = 0;
  std::vector<float> depth;        // count planes
  std::vector<std::uint32_t> id;   // count planes; after gathering, layer L's fragment per pixel
  std::vector<std::uint8_t> hits;  // count planes after gathering: samples of layer L's fragment
  std::vector<std::uint8_t> background;  // samples no triangle covers, per pixel
  std::vector<float> sum;          // resolved linear RGB, 3 per pixel

  void clear(int samples) {
    count = samples;
    depth.assign(kPlane * samples, 1.0f);
    id.assign(kPlane * samples, kEmpty);
    hits.resize(kPlane * samples);
    background.resize(kPlane);
    sum.resize(3 * kPlane);
  }
  float* depth_plane(int s) { return depth.data() + kPlane * s; }
  std::uint32_t* id_plane(int s) { return id.data() + kPlane * s; }
  std::uint8_t* hits_plane(int s) { return hits.data() + kPlane * s; }
};

}  // namespace valgus::raster
