#pragma once
// Shadows on textured Phong pixels: each pixel's maps are read when it is
// gathered (its terms and normal-mapped normal stored), then the batch asks
// the frame's LightVisibility once, as untextured batches do (one virtual
// call per batch, shadowed_lighting.h), and each point is lit by the scalar
// illuminate() with its own visibility.
#include "raster/shadowed_lighting.h"
#include "raster/textured_pixel.h"

#include <cstdint>

namespace valgus::raster {

inline constexpr int kTexturedBatch = 256;

struct TexturedBatch : shading::PointArrays<kTexturedBatch>, ShadowInputs<kTexturedBatch> {
  shading::SurfaceTerms terms[kTexturedBatch];
  ReflectionModel model[kTexturedBatch];
  std::uint16_t pixel[kTexturedBatch];  // tile-local pixel index
  int count = 0;

  // p: the point; g: the geometric normal on the visible side (rays start
  // along it); key: the frame pixel index (seeds soft shadows).
  void add(const TexturedPoint& t, ReflectionModel m, const glm::vec3& p, const glm::vec3& g, std::uint32_t key,
           std::uint16_t local) {
    const int i = count++;
    set(i, p, t.n);
    set_shadow(i, g, key);
    terms[i] = t.terms;
    model[i] = m;
    pixel[i] = local;
  }
};

// Fills r, g, b of the batch's points, shadowed by frame.shadows (not null).
void light_textured_batch(const Frame& frame, TexturedBatch& batch);

}  // namespace valgus::raster
