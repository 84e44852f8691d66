// The colour group kernel for one instruction set; CMake gives this file its flags.
#define VALGUS_COLOR_GROUP_ENTRY color_groups_avx512
#include "raster/color_group_kernel.h"
