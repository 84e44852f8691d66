// The Gouraud group kernel for one instruction set; CMake gives this file its flags.
#define VALGUS_GOURAUD_GROUP_ENTRY gouraud_group_baseline
#include "raster/gouraud_group_kernel.h"
