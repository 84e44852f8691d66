#pragma once
// Triangle setup of one object's triangles, SIMD across triangles: culling
// (degenerate, back-facing, no pixel centre in the box,
// small and covering none) and the pixel box of every survivor. Triangles
// the kernel cannot decide exactly — with a vertex outside the view volume
// (ScreenVertex::x == kOutsideX), or so large that their edge functions
// leave 32 bits — are handed back for the scalar path, in order with the
// survivors.
#include "raster/raster_triangle.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace valgus::raster {

inline constexpr int kSetupBlock = 1024;

struct SetupBlock {
  const glm::uvec3* triangles;  // the object's triangles of this block
  int count;                    // at most kSetupBlock
  const ScreenVertex* screen;   // the object's vertices
  int width, height;
  bool cull_back;               // the object's material is not double-sided
  bool multisample;             // boxes of pixels meeting the bounds (sample_box), no small-triangle test
  // Out: the offsets in the block of the triangles not culled, in order
  // (`kept` of them), and per offset its pixel box, min_x = kScalarPath
  // marking a triangle left to the scalar path. Each array holds count
  // entries.
  std::uint32_t* offset;
  std::int32_t *min_x, *min_y, *max_x, *max_y;
  int kept;       // offsets written
  int processed;  // triangles decided: a multiple of the vector width; the rest is the caller's
};

inline constexpr std::int32_t kScalarPath = -1;

// The widest kernel the CPU runs.
void setup_block(SetupBlock& block);

}  // namespace valgus::raster
