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
  const ClipBary* bary;         // nullptr if not clipped
  const std::uint32_t* vertex;  // the original triangle's three vertices
  bool back_face;               // its normals turn over
  int dx, dy;                   // the run's first pixel, from the tile's first pixel
  int count;                    // pixels in the run
  int first;                    // where its pixels go in the output arrays
};

// For each of the n runs, in order, writes pixel j < count of the run to
// px[first + j] ... nz[first + j], the normal not yet of unit length, from
// the frame's vertex positions and normals. A run may write up to
// round_up_to_batch(count) elements from its first (whole vectors): runs
// given in increasing order of first, each one's excess is overwritten by
// the runs after it. One call for a batch of runs: per run of 2-3 pixels,
// a call through the instruction-set dispatch cost about a third of the
// run's interpolation.
void interpolate_phong_runs(const PhongRun* runs, std::size_t n, const glm::vec3* positions, const glm::vec3* normals,
                            float* px, float* py, float* pz, float* nx, float* ny, float* nz);

// The texture inputs of one run (those of textured_point in
// textured_pixel.h, the same bits), as arrays: pixel j < run.count's UVs of
// each set that `uv` holds (nullptr: the set is not read, its arrays not
// written) at its centre, and their differences to the next centres along x
// and y; COLOR_0 and the tangent at its centre. Each array gets
// round_up_to_batch(count) values. SIMD-wide, three barycentrics a pixel:
// the scalar loop it replaced, two divisions and some 80 operations a
// pixel, cost 4 % more of the helmet's frame.
struct TextureRunArrays {
  float* uv[2][6];  // per set: u, v, du/dx, dv/dx, du/dy, dv/dy
  float* color[4];
  float* tangent[4];
};
void interpolate_texture_run(const PhongRun& run, const glm::vec2* const (&uv)[2], const glm::vec4* colors,
                             const glm::vec4* tangents, const TextureRunArrays& out);

// n_i = n_i (1 / sqrt((x x + y y) + z z)) for i < count, glm::normalize's
// operations; the arrays hold round_up_to_batch(count) elements.
void normalize_normals(float* nx, float* ny, float* nz, std::size_t count);

}  // namespace valgus::raster
