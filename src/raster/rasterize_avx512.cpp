// The rasterizer for one instruction set; CMake gives this file its flags.
#define VALGUS_RASTER_ENTRY rasterize_tile_avx512
#include "raster/rasterize_kernel.h"
