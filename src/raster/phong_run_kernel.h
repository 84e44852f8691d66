// The Phong run kernel (phong_run.h), written once with Highway and compiled
// once per instruction set by the phong_run_*.cpp files (with
// -ffp-contract=off: each product and sum rounded on its own, as the scalar
// code rounds them); VALGUS_PHONG_RUN_ENTRY and VALGUS_NORMALIZE_ENTRY name
// this copy's entry points (VALGUS_TEXTURE_RUN_ENTRY too).
// No include guard: each including file compiles it for its own target.
#include <hwy/highway.h>

#include "raster/phong_run.h"

HWY_BEFORE_NAMESPACE();
namespace valgus::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// At most 8 lanes: a run is 2-6 pixels on a dense mesh, and on AVX-512 a
// 16-lane division or square root costs twice an 8-lane one for lanes that
// are mostly past the run's end (perf on sphere-grid: the kernel's samples
// 1145/661 with 16 lanes, 481/469 with 8, 576/511 with 4).
using D = hn::CappedTag<float, 8>;
using V = hn::Vec<D>;

// (b0 a0 + b1 a1) + b2 a2, interpolate()'s order.
HWY_INLINE V Blend3(V b0, V b1, V b2, float a0, float a1, float a2) {
  const D d;
  return hn::Add(hn::Add(hn::Mul(b0, hn::Set(d, a0)), hn::Mul(b1, hn::Set(d, a1))), hn::Mul(b2, hn::Set(d, a2)));
}

// barycentrics() at the centres (fx, fy) of the run's entry: q_k = c_k +
// gx_k fx + gy_k fy, b_k = q_k / (q0 + q1 + q2), mapped back into the
// original triangle where it was clipped.
template <bool kClipped>
HWY_INLINE void Barycentrics(const PhongRun& run, V fx, V fy, V (&b)[3]) {
  const D d;
  const BaryPlanes& q = *run.planes;
  for (int k = 0; k < 3; ++k)
    b[k] = hn::Add(hn::Add(hn::Set(d, q.c[k]), hn::Mul(hn::Set(d, q.gx[k]), fx)), hn::Mul(hn::Set(d, q.gy[k]), fy));
  const V inv_sum = hn::Div(hn::Set(d, 1.0f), hn::Add(hn::Add(b[0], b[1]), b[2]));
  for (V& bk : b) bk = hn::Mul(bk, inv_sum);
  if constexpr (kClipped) {
    const ClipBary& m = *run.bary;
    const V c0 = Blend3(b[0], b[1], b[2], m[0].x, m[1].x, m[2].x);
    const V c1 = Blend3(b[0], b[1], b[2], m[0].y, m[1].y, m[2].y);
    const V c2 = Blend3(b[0], b[1], b[2], m[0].z, m[1].z, m[2].z);
    b[0] = c0, b[1] = c1, b[2] = c2;
  }
}

template <bool kClipped>
HWY_INLINE void InterpolateRun(const PhongRun& run, const glm::vec3* positions, const glm::vec3* normals, float* px,
                               float* py, float* pz, float* nx, float* ny, float* nz) {
  const D d;
  const std::size_t N = hn::Lanes(d);
  const V fy = hn::Set(d, float(run.dy));
  const glm::vec3 p[3] = {positions[run.vertex[0]], positions[run.vertex[1]], positions[run.vertex[2]]};
  // A back face's normal turns over (negating each vertex's term first is exact).
  const float sign = run.back_face ? -1.0f : 1.0f;
  const glm::vec3 n[3] = {sign * normals[run.vertex[0]], sign * normals[run.vertex[1]], sign * normals[run.vertex[2]]};
  for (int j = 0; j < run.count; j += static_cast<int>(N)) {
    V b[3];
    Barycentrics<kClipped>(run, hn::Iota(d, float(run.dx + j)), fy, b);  // exact: small integers
    hn::StoreU(Blend3(b[0], b[1], b[2], p[0].x, p[1].x, p[2].x), d, px + j);
    hn::StoreU(Blend3(b[0], b[1], b[2], p[0].y, p[1].y, p[2].y), d, py + j);
    hn::StoreU(Blend3(b[0], b[1], b[2], p[0].z, p[1].z, p[2].z), d, pz + j);
    hn::StoreU(Blend3(b[0], b[1], b[2], n[0].x, n[1].x, n[2].x), d, nx + j);
    hn::StoreU(Blend3(b[0], b[1], b[2], n[0].y, n[1].y, n[2].y), d, ny + j);
    hn::StoreU(Blend3(b[0], b[1], b[2], n[0].z, n[1].z, n[2].z), d, nz + j);
  }
}

// The texture inputs of one run, 8 pixels at a time: the centre's
// barycentrics and those of the next centres along x and y, computed per
// lane.
template <bool kClipped>
HWY_INLINE void TextureRun(const PhongRun& run, const glm::vec2* const (&uv)[2], const glm::vec4* colors,
                           const glm::vec4* tangents, const TextureRunArrays& out) {
  const D d;
  const std::size_t N = hn::Lanes(d);
  const V fy = hn::Set(d, float(run.dy)), fy1 = hn::Set(d, float(run.dy + 1));
  const std::uint32_t* v = run.vertex;
  const auto blend = [&](const V (&b)[3], float a0, float a1, float a2) { return Blend3(b[0], b[1], b[2], a0, a1, a2); };
  for (int j = 0; j < run.count; j += static_cast<int>(N)) {
    const V fx = hn::Iota(d, float(run.dx + j)), fx1 = hn::Iota(d, float(run.dx + j + 1));
    V b[3], b_dx[3], b_dy[3];
    Barycentrics<kClipped>(run, fx, fy, b);
    Barycentrics<kClipped>(run, fx1, fy, b_dx);
    Barycentrics<kClipped>(run, fx, fy1, b_dy);
    for (int set = 0; set < 2; ++set) {
      if (!uv[set]) continue;
      const glm::vec2 t0 = uv[set][v[0]], t1 = uv[set][v[1]], t2 = uv[set][v[2]];
      float* const* o = out.uv[set];
      const V u = blend(b, t0.x, t1.x, t2.x), w = blend(b, t0.y, t1.y, t2.y);
      hn::StoreU(u, d, o[0] + j);
      hn::StoreU(w, d, o[1] + j);
      hn::StoreU(hn::Sub(blend(b_dx, t0.x, t1.x, t2.x), u), d, o[2] + j);
      hn::StoreU(hn::Sub(blend(b_dx, t0.y, t1.y, t2.y), w), d, o[3] + j);
      hn::StoreU(hn::Sub(blend(b_dy, t0.x, t1.x, t2.x), u), d, o[4] + j);
      hn::StoreU(hn::Sub(blend(b_dy, t0.y, t1.y, t2.y), w), d, o[5] + j);
    }
    for (int c = 0; c < 4; ++c) {
      hn::StoreU(blend(b, colors[v[0]][c], colors[v[1]][c], colors[v[2]][c]), d, out.color[c] + j);
      hn::StoreU(blend(b, tangents[v[0]][c], tangents[v[1]][c], tangents[v[2]][c]), d, out.tangent[c] + j);
    }
  }
}

void TextureRunEntry(const PhongRun& run, const glm::vec2* const (&uv)[2], const glm::vec4* colors,
                     const glm::vec4* tangents, const TextureRunArrays& out) {
  if (run.bary)
    TextureRun<true>(run, uv, colors, tangents, out);
  else
    TextureRun<false>(run, uv, colors, tangents, out);
}

void InterpolateRuns(const PhongRun* runs, std::size_t n, const glm::vec3* positions, const glm::vec3* normals,
                     float* px, float* py, float* pz, float* nx, float* ny, float* nz) {
  for (std::size_t i = 0; i < n; ++i) {
    const PhongRun& run = runs[i];
    const int f = run.first;
    if (run.bary)
      InterpolateRun<true>(run, positions, normals, px + f, py + f, pz + f, nx + f, ny + f, nz + f);
    else
      InterpolateRun<false>(run, positions, normals, px + f, py + f, pz + f, nx + f, ny + f, nz + f);
  }
}

// glm::normalize: n * (1 / sqrt((x x + y y) + z z)), over whole batches:
// all lanes of the widest vector.
void NormalizeNormals(float* nx, float* ny, float* nz, std::size_t count) {
  const hn::ScalableTag<float> d;
  const auto one = hn::Set(d, 1.0f);
  for (std::size_t i = 0; i < count; i += hn::Lanes(d)) {
    const auto x = hn::LoadU(d, nx + i), y = hn::LoadU(d, ny + i), z = hn::LoadU(d, nz + i);
    const auto inv_length = hn::Div(one, hn::Sqrt(hn::Add(hn::Add(hn::Mul(x, x), hn::Mul(y, y)), hn::Mul(z, z))));
    hn::StoreU(hn::Mul(x, inv_length), d, nx + i);
    hn::StoreU(hn::Mul(y, inv_length), d, ny + i);
    hn::StoreU(hn::Mul(z, inv_length), d, nz + i);
  }
}

}  // namespace valgus::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

namespace valgus::raster {

void VALGUS_PHONG_RUN_ENTRY(const PhongRun* runs, std::size_t n, const glm::vec3* positions, const glm::vec3* normals,
                            float* px, float* py, float* pz, float* nx, float* ny, float* nz) {
  HWY_NAMESPACE::InterpolateRuns(runs, n, positions, normals, px, py, pz, nx, ny, nz);
}

void VALGUS_NORMALIZE_ENTRY(float* nx, float* ny, float* nz, std::size_t count) {
  HWY_NAMESPACE::NormalizeNormals(nx, ny, nz, count);
}

void VALGUS_TEXTURE_RUN_ENTRY(const PhongRun& run, const glm::vec2* const (&uv)[2], const glm::vec4* colors,
                              const glm::vec4* tangents, const TextureRunArrays& out) {
  HWY_NAMESPACE::TextureRunEntry(run, uv, colors, tangents, out);
}

}  // namespace valgus::raster
