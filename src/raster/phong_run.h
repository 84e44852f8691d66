#pragma once
// The per-pixel Phong inputs of a run of pixels along one tile row that one
// tile entry won: perspective-correct barycentrics from the entry's planes
// (tile_interpolate.h, barycentrics()), mapped back into the original
// triangle when it was clipped, then the world position and the normal
// interpolated from the triangle's three vertices (interpolate()), and,
// once a whole batch of runs is gathered, the normals made unit length
// (normalize_normals, glm::normalize's operations). SIMD-wide (phong_run_kernel.h,
// one copy per instruction set), with the scalar functions' operations in their order and nothing
// fused (-ffp-contract=off), so the same bits as one barycentrics(),
// interpolate() and glm::normalize() per pixel. The normalisation is
// batch-wide because its square root and division, per run of 2-3 pixels,
// were a latency chain that nothing overlapped (perf on bunny-phong: 40 %
// of the run kernel's samples on the instructions after them).
#include "raster/raster_triangle.h"
#include "raster/tile.h"

#include <glm/glm.hpp>

#include <cstddef>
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

// Writes pixel j < count of the run to px[j] ... nz[j], the normal not yet
// of unit length. The arrays may be written up to round_up_to_batch(count)
// elements (whole vectors).
void interpolate_phong_run(const PhongRun& run, float* px, float* py, float* pz, float* nx, float* ny, float* nz);

// n_i = n_i (1 / sqrt((x x + y y) + z z)) for i < count, glm::normalize's
// operations; the arrays hold round_up_to_batch(count) elements.
void normalize_normals(float* nx, float* ny, float* nz, std::size_t count);

}  // namespace valgus::raster
