#pragma once
// Every batch the rasterizer lights (Phong pixels, flat triangles, Gouraud
// vertices) goes through here: with shadows, the frame's LightVisibility
// (shading/visibility.h) is first asked how much of each light reaches each
// point, and the kernel scales each light's term by it.
#include "raster/frame.h"
#include "shading/batch.h"

#include <cstdint>

namespace valgus::raster {

// Per point of a batch, what shadow rays need beyond the lit point itself.
template <int N>
struct ShadowInputs {
  static constexpr int kCapacity = N + static_cast<int>(shading::kBatchAlign);
  alignas(64) float gx[kCapacity], gy[kCapacity], gz[kCapacity];  // unit normal to start rays from
  std::uint32_t key[kCapacity];                                     // stable per point: seeds soft shadows
  void set_shadow(int i, const glm::vec3& g, std::uint32_t k) { gx[i] = g.x, gy[i] = g.y, gz[i] = g.z, key[i] = k; }
};

// g, key: per point as ShadowInputs holds them (read only when the frame has shadows).
void light_batch(const Frame& frame, std::uint32_t material, const shading::PointBatch& points, const float* gx,
                 const float* gy, const float* gz, const std::uint32_t* key);

template <int N>
void light_batch(const Frame& frame, std::uint32_t material, const shading::PointBatch& points,
                 const ShadowInputs<N>& shadow) {
  light_batch(frame, material, points, shadow.gx, shadow.gy, shadow.gz, shadow.key);
}

}  // namespace valgus::raster
