// Picks the widest Phong run kernel the CPU runs.
#include "raster/phong_run.h"

#include "shading/simd_level.h"

namespace valgus::raster {

void interpolate_phong_run_avx512(const PhongRun&, float*, float*, float*, float*, float*, float*);
void interpolate_phong_run_avx2(const PhongRun&, float*, float*, float*, float*, float*, float*);
void interpolate_phong_run_baseline(const PhongRun&, float*, float*, float*, float*, float*, float*);

namespace {

using Copy = void (*)(const PhongRun&, float*, float*, float*, float*, float*, float*);

Copy choose() {
  switch (shading::simd_level()) {
    case shading::SimdLevel::avx512: return interpolate_phong_run_avx512;
    case shading::SimdLevel::avx2: return interpolate_phong_run_avx2;
    default: return interpolate_phong_run_baseline;
  }
}

}  // namespace

void interpolate_phong_run(const PhongRun& run, float* px, float* py, float* pz, float* nx, float* ny, float* nz) {
  static const Copy copy = choose();
  copy(run, px, py, pz, nx, ny, nz);
}

}  // namespace valgus::raster
