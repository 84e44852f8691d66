#pragma once
// Lighting of a batch of points by a material: the lecture's reflection
// models SIMD-wide (batch.h), or a non-photorealistic model (toon, Gooch,
// map) point by point.
#include "shading/batch.h"

#include <valgus/npr.h>

namespace valgus::shading {

// npr: the material's style, or nullptr for none.
void shade_batch(ReflectionModel model, const NprStyle* npr, const SurfaceTerms& surface,
                 std::span<const PreparedLight> lights, const glm::vec3& eye, const PointBatch& batch);

}  // namespace valgus::shading
