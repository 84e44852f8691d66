#pragma once
// The lecture's illumination for many points at once, SIMD across points
// (Highway, dispatched at run time to the best instruction set the CPU has).
// Same formula, same float arithmetic as illuminate() in reflection.h except
// for pow, computed as exp(n log x) to within a few ulp.
#include "shading/light.h"
#include "shading/reflection.h"

#include <cstddef>
#include <span>

namespace valgus::shading {

// Structure of arrays: point i is (px[i], py[i], pz[i]) with unit normal
// (nx[i], ny[i], nz[i]); the result goes to (r[i], g[i], b[i]). Arrays hold
// at least round_up_to_batch(count) elements; lanes past count are computed
// on whatever they contain and must be ignored by the caller.
// With `visible` (shadows, shading/visibility.h), light k's term at point i
// is scaled by visible[k * visible_stride + i].
struct PointBatch {
  const float *px, *py, *pz, *nx, *ny, *nz;
  float *r, *g, *b;
  std::size_t count;
  const float* visible = nullptr;
  std::size_t visible_stride = 0;
};

inline constexpr std::size_t kBatchAlign = 16;  // the widest vector: 16 floats
inline std::size_t round_up_to_batch(std::size_t n) { return (n + kBatchAlign - 1) / kBatchAlign * kBatchAlign; }

// Fixed-capacity structure-of-arrays storage for up to N points, padded by
// one vector so that the kernel may read and write a whole last vector.
template <int N>
struct PointArrays {
  static constexpr int kCapacity = N + static_cast<int>(kBatchAlign);
  alignas(64) float px[kCapacity], py[kCapacity], pz[kCapacity];
  alignas(64) float nx[kCapacity], ny[kCapacity], nz[kCapacity];
  alignas(64) float r[kCapacity], g[kCapacity], b[kCapacity];

  void set(int i, const glm::vec3& p, const glm::vec3& n) {
    px[i] = p.x, py[i] = p.y, pz[i] = p.z;
    nx[i] = n.x, ny[i] = n.y, nz[i] = n.z;
  }
  PointBatch batch(int count) { return {px, py, pz, nx, ny, nz, r, g, b, static_cast<std::size_t>(count)}; }
};

void illuminate_batch(ReflectionModel model, const SurfaceTerms& surface, std::span<const PreparedLight> lights,
                      const glm::vec3& eye, const PointBatch& batch);

}  // namespace valgus::shading
