#pragma once
// The per-pixel Phong inputs of a run of pixels along one tile row that one
// tile entry won: perspective-correct barycentrics from the entry's planes
// (tile_interpolate.h, barycentrics()), mapped back into the original
// triangle when it was clipped, then the world position and the unit normal
// interpolated from the triangle's three vertices (interpolate() and
// glm::normalize). SIMD-wide, up to 8 pixels a vector (phong_run_kernel.h,
// one copy per instruction set), with the scalar functions' operations in their order and nothing
// fused (-ffp-contract=off), so the same bits as one barycentrics(),
// interpolate() and glm::normalize() per pixel.
#include "raster/raster_triangle.h"
#include "raster/tile.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace valgus::raster {

struct PhongRun {
  const BaryPlanes* planes;
  const ClipBary* bary;                    // nullptr if not clipped
  const glm::vec3 *positions, *normals;    // per frame vertex: world position, normal
  const std::uint32_t* vertex;             // the original triangle's three vertices
  bool back_face;                          // its normals turn over
  int dx, dy;                              // the run's first pixel, from the tile's first pixel
  int count;                               // pixels in the run
};

// Writes pixel j < count of the run to px[j] ... nz[j]. The arrays may be
// written up to round_up_to_batch(count) elements (whole vectors).
void interpolate_phong_run(const PhongRun& run, float* px, float* py, float* pz, float* nx, float* ny, float* nz);

}  // namespace valgus::raster
