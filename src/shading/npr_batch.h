#pragma once
// Lighting of a batch of points by a non-photorealistic model (toon, Gooch,
// map), point by point; the lecture's models go to the SIMD kernel
// (batch.h). Shadows are not applied to these models.
#include "shading/batch.h"

#include <valgus/npr.h>

namespace valgus::shading {

// style.model must not be none.
void shade_npr_batch(const NprStyle& style, const SurfaceTerms& surface, std::span<const PreparedLight> lights,
                     const glm::vec3& eye, const PointBatch& batch);

}  // namespace valgus::shading
