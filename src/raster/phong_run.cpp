// Picks the widest Phong run kernel the CPU runs.
#include "raster/phong_run.h"

#include "shading/simd_level.h"

namespace valgus::raster {

// The copies of interpolate_phong_runs (phong_run_*.cpp), declared by their type.
using Runs = void(const PhongRun*, std::size_t, const glm::vec3*, const glm::vec3*, float*, float*, float*, float*,
                  float*, float*);
Runs interpolate_phong_runs_avx512, interpolate_phong_runs_avx2, interpolate_phong_runs_baseline;
void normalize_normals_avx512(float*, float*, float*, std::size_t);
void normalize_normals_avx2(float*, float*, float*, std::size_t);
void normalize_normals_baseline(float*, float*, float*, std::size_t);
using TextureRun = void(const PhongRun&, const glm::vec2* const (&)[2], const glm::vec4*, const glm::vec4*,
                        const TextureRunArrays&);
TextureRun interpolate_texture_run_avx512, interpolate_texture_run_avx2, interpolate_texture_run_baseline;

namespace {

using Copy = Runs*;
using NormalizeCopy = void (*)(float*, float*, float*, std::size_t);

template <typename F>
F choose(F avx512, F avx2, F baseline) {
  switch (shading::simd_level()) {
    case shading::SimdLevel::avx512: return avx512;
    case shading::SimdLevel::avx2: return avx2;
    default: return baseline;
  }
}

}  // namespace

void interpolate_phong_runs(const PhongRun* runs, std::size_t n, const glm::vec3* positions, const glm::vec3* normals,
                            float* px, float* py, float* pz, float* nx, float* ny, float* nz) {
  static const Copy copy =
      choose(interpolate_phong_runs_avx512, interpolate_phong_runs_avx2, interpolate_phong_runs_baseline);
  copy(runs, n, positions, normals, px, py, pz, nx, ny, nz);
}

void normalize_normals(float* nx, float* ny, float* nz, std::size_t count) {
  static const NormalizeCopy copy = choose(normalize_normals_avx512, normalize_normals_avx2, normalize_normals_baseline);
  copy(nx, ny, nz, count);
}

void interpolate_texture_run(const PhongRun& run, const glm::vec2* const (&uv)[2], const glm::vec4* colors,
                             const glm::vec4* tangents, const TextureRunArrays& out) {
  static TextureRun* const copy =
      choose(interpolate_texture_run_avx512, interpolate_texture_run_avx2, interpolate_texture_run_baseline);
  copy(run, uv, colors, tangents, out);
}

}  // namespace valgus::raster
