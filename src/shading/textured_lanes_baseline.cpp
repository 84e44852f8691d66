// The textured gltf-pbr combination for one instruction set; CMake gives this file its flags.
#define VALGUS_TEXTURED_LANES_ENTRY gltf_textured_lanes_baseline
#include "shading/textured_lanes_kernel.h"
