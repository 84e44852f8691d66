// Picks the widest triangle-setup kernel the CPU runs.
#include "raster/setup_block.h"

#include "shading/simd_level.h"

namespace valgus::raster {

void setup_block_avx512(SetupBlock&);
void setup_block_avx2(SetupBlock&);
void setup_block_baseline(SetupBlock&);

void setup_block(SetupBlock& block) {
  switch (shading::simd_level()) {
    case shading::SimdLevel::avx512: return setup_block_avx512(block);
    case shading::SimdLevel::avx2: return setup_block_avx2(block);
    default: return setup_block_baseline(block);
  }
}

}  // namespace valgus::raster
