#pragma once
// The batch kernel's copies, one per instruction set (batch_kernel.h,
// compiled by batch_{baseline,avx2,avx512}.cpp): batch.cpp dispatches to the
// widest the CPU runs (simd_level.h), and the tests call each one the CPU can
// run. Each lights Phong, Blinn-Phong and gltf-pbr batches only.
#include "shading/batch.h"

namespace valgus::shading {

using BatchCopy = void (*)(ReflectionModel, const SurfaceTerms&, std::span<const PreparedLight>, const glm::vec3&,
                           const PointBatch&);

void illuminate_batch_baseline(ReflectionModel, const SurfaceTerms&, std::span<const PreparedLight>, const glm::vec3&,
                               const PointBatch&);
void illuminate_batch_avx2(ReflectionModel, const SurfaceTerms&, std::span<const PreparedLight>, const glm::vec3&,
                           const PointBatch&);
void illuminate_batch_avx512(ReflectionModel, const SurfaceTerms&, std::span<const PreparedLight>, const glm::vec3&,
                             const PointBatch&);

}  // namespace valgus::shading
