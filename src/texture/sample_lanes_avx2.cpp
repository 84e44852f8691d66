// The lanes sampler for one instruction set; CMake gives this file its flags.
#define VALGUS_SAMPLE_LANES_ENTRY sample_lanes_avx2
#include "texture/sample_lanes_kernel.h"
