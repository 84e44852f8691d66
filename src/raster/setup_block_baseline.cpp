// The triangle-setup kernel for one instruction set; CMake gives this file its flags.
#define VALGUS_SETUP_ENTRY setup_block_baseline
#include "raster/setup_kernel.h"
