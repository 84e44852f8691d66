#pragma once
// Textured Phong pixels, lit in batches: each pixel's map inputs (UVs and
// their derivatives, tangent, COLOR_0) are gathered, then the batch's maps
// are read together (shading::textured_points, SIMD-wide sampling: its
// terms and normal-mapped normals) and the batch is lit at once. gltf-pbr points (glTF's textured materials) go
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
  // What each point's maps are read with when the batch is lit (the maps
  // of the whole batch are sampled together: shading::textured_points).
  shading::TextureInputs inputs[kTexturedBatch];
  glm::vec3 n_front[kTexturedBatch];
  bool back_face[kTexturedBatch];
  std::uint32_t material[kTexturedBatch];  // Frame::materials index
  float alpha[kTexturedBatch];             // set when lit
  int count = 0;
  int others = 0;  // points not gltf-pbr (lit by the scalar path)

  // p: the point; g: the geometric normal on the visible side (rays start
  // along it); key: the frame pixel index (seeds soft shadows).
  void add(std::uint32_t m, const shading::TextureInputs& in, const glm::vec3& n, bool back, const glm::vec3& p,
           const glm::vec3& g, std::uint32_t key, std::uint16_t local) {
    const int i = count++;
    px[i] = p.x, py[i] = p.y, pz[i] = p.z;
    set_shadow(i, g, key);
    inputs[i] = in;
    n_front[i] = n;
    back_face[i] = back;
    material[i] = m;
    pixel[i] = local;
  }
};

// Reads the batch's maps, then fills r, g, b (and alpha) of its points, shadowed by frame.shadows when the
// frame has shadows; then the batch is empty of other-model points (count
// is left for the caller, which reads the colours).
void light_textured_batch(const Frame& frame, TexturedBatch& batch);

}  // namespace valgus::raster
