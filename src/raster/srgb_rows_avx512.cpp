// The sRGB encoding kernel for one instruction set; CMake gives this file its flags.
#define VALGUS_SRGB_ENTRY encode_srgb_avx512
#include "raster/srgb_kernel.h"
