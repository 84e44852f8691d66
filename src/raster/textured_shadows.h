#pragma once
// Textured Phong pixels, lit in batches: each pixel's maps are read when it
// is gathered (textured_point: its terms and normal-mapped normal), then the
// batch is lit at once. gltf-pbr points (glTF's textured materials) go
// through the SIMD lighting kernel with per-point materials
// (shading::GltfPointMaterial: base colour, metallic, alpha, constant term);
// any other model's points through the scalar illuminate(). With shadows
// the batch first asks the frame's LightVisibility once, as untextured
// batches do (one virtual call per batch, shadowed_lighting.h).
#include "raster/shadowed_lighting.h"
#include "raster/textured_pixel.h"

#include <cstdint>

namespace valgus::raster {

inline constexpr int kTexturedBatch = 256;

struct TexturedBatch : shading::PointArrays<kTexturedBatch>, ShadowInputs<kTexturedBatch> {
  shading::GltfPointArrays<kTexturedBatch> gltf;  // of the gltf-pbr points
  shading::SurfaceTerms terms[kTexturedBatch];    // of the other points only
  ReflectionModel model[kTexturedBatch];
  std::uint16_t pixel[kTexturedBatch];  // tile-local pixel index
  int count = 0;
  int others = 0;  // points not gltf-pbr (lit by the scalar path)

  // p: the point; g: the geometric normal on the visible side (rays start
  // along it); key: the frame pixel index (seeds soft shadows).
  void add(const TexturedPoint& t, ReflectionModel m, const glm::vec3& p, const glm::vec3& g, std::uint32_t key,
           std::uint16_t local) {
    const int i = count++;
    set(i, p, t.n);
    set_shadow(i, g, key);
    if (m == ReflectionModel::gltf_pbr) {
      gltf.set(i, t.terms);
    } else {
      terms[i] = t.terms;
      ++others;
    }
    model[i] = m;
    pixel[i] = local;
  }
};

// Fills r, g, b of the batch's points, shadowed by frame.shadows when the
// frame has shadows; then the batch is empty of other-model points (count
// is left for the caller, which reads the colours).
void light_textured_batch(const Frame& frame, TexturedBatch& batch);

}  // namespace valgus::raster
