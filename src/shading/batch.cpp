// Picks the widest batch kernel the CPU runs (checked once).
#include "shading/batch.h"

#include "shading/batch_copies.h"
#include "shading/simd_level.h"

namespace valgus::shading {

namespace {

BatchCopy choose() {
  switch (simd_level()) {
    case SimdLevel::avx512: return illuminate_batch_avx512;
    case SimdLevel::avx2: return illuminate_batch_avx2;
    default: return illuminate_batch_baseline;
  }
}

// The Cook-Torrance models, one point at a time through the scalar entry
// point (reflection.h): one loop per model, chosen once per batch.
template <ReflectionModel Model>
void illuminate_points(const SurfaceTerms& s, std::span<const PreparedLight> lights, const glm::vec3& eye,
                       const PointBatch& b) {
  for (std::size_t i = 0; i < b.count; ++i) {
    const glm::vec3 p(b.px[i], b.py[i], b.pz[i]), n(b.nx[i], b.ny[i], b.nz[i]);
    const glm::vec3 c = illuminate<Model>(s, lights, p, n, glm::normalize(eye - p));
    b.r[i] = c.x, b.g[i] = c.y, b.b[i] = c.z;
  }
}

}  // namespace

void illuminate_batch(ReflectionModel model, const SurfaceTerms& surface, std::span<const PreparedLight> lights,
                      const glm::vec3& eye, const PointBatch& batch) {
  static const BatchCopy kernel = choose();
  switch (model) {
    case ReflectionModel::phong:
    case ReflectionModel::blinn_phong:
    case ReflectionModel::gltf_pbr: return kernel(model, surface, lights, eye, batch);
    case ReflectionModel::cook_torrance_1982:
      return illuminate_points<ReflectionModel::cook_torrance_1982>(surface, lights, eye, batch);
    case ReflectionModel::cook_torrance: return illuminate_points<ReflectionModel::cook_torrance>(surface, lights, eye, batch);
  }
}

}  // namespace valgus::shading
