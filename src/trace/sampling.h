#pragma once
// Stratified sampling with a fixed seed, so that an image never depends on
// the thread that rendered it: every random number is a hash of where it is
// used (pixel, sample, light, bounce), not a draw from a shared generator.
#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>

namespace valgus::trace {

// A 32-bit integer hash with good avalanche (the "lowbias32" constants
// found by Chris Wellons' hash prospector).
inline std::uint32_t mix32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// Where a sample is used; each field changes the hash.
struct SampleKey {
  std::uint32_t pixel, sample, stream, depth;
  std::uint32_t hash() const { return mix32(mix32(mix32(mix32(pixel) ^ sample) ^ stream) ^ depth); }
};

// Two uniform numbers in [0, 1) from one key.
inline glm::vec2 uniform2(std::uint32_t h) {
  const std::uint32_t a = mix32(h), b = mix32(h ^ 0x9e3779b9u);
  return {float(a >> 8) * 0x1p-24f, float(b >> 8) * 0x1p-24f};
}

// N samples on [0, 1)^2 stratified over a rows x cols grid with
// rows * cols = N, rows the largest divisor of N not above sqrt(N) (16: 4 x 4,
// 8: 2 x 4, a prime: 1 x N strips). Sample k is jittered in its cell; the
// single sample of N = 1 is the centre, unjittered.
class Strata {
 public:
  explicit Strata(int n) : n_(n), rows_(1) {
    for (int r = 1; r * r <= n; ++r)
      if (n % r == 0) rows_ = r;
    cols_ = n / rows_;
  }
  int count() const { return n_; }
  glm::vec2 sample(int k, std::uint32_t hash) const {
    if (n_ == 1) return {0.5f, 0.5f};
    const glm::vec2 j = uniform2(hash);
    return {(float(k % cols_) + j.x) / float(cols_), (float(k / cols_) + j.y) / float(rows_)};
  }

 private:
  int n_, rows_, cols_;
};

// Shirley and Chiu's concentric map of the unit square onto the unit disc:
// it keeps strata compact and areas proportional.
inline glm::vec2 concentric_disc(const glm::vec2& u) {
  const float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
  if (a == 0.0f && b == 0.0f) return {0, 0};
  constexpr float quarter_pi = 0.78539816339744831f;
  float r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a, phi = quarter_pi * (b / a);
  } else {
    r = b, phi = 2.0f * quarter_pi - quarter_pi * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

// Two unit vectors completing unit n to an orthonormal basis (Duff et al.
// 2017, "Building an orthonormal basis, revisited").
inline void orthonormal_basis(const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float c = n.x * n.y * a;
  t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

}  // namespace valgus::trace
