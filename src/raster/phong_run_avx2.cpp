// The Phong run kernel for one instruction set; CMake gives this file its flags.
#define VALGUS_PHONG_RUN_ENTRY interpolate_phong_runs_avx2
#define VALGUS_NORMALIZE_ENTRY normalize_normals_avx2
#define VALGUS_TEXTURE_RUN_ENTRY interpolate_texture_run_avx2
#include "raster/phong_run_kernel.h"
