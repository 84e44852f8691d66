#include "raster/shadowed_lighting.h"

#include "shading/npr_batch.h"

#include <vector>

namespace valgus::raster {

void light_batch(const Frame& frame, std::uint32_t material, const shading::PointBatch& points, const float* gx,
                 const float* gy, const float* gz, const std::uint32_t* key) {
  const MaterialFrame& m = frame.materials[material];
  if (m.npr && m.npr->model != NprModel::none) {
    shading::shade_npr_batch(*m.npr, m.terms, frame.lights, frame.eye, points);
    return;
  }
  if (!frame.shadows) {
    shading::illuminate_batch(m.model, m.terms, frame.lights, frame.eye, points);
    return;
  }
  // Grows to the largest batch times the light count once per thread, then
  // is reused: no allocation per batch after the first.
  thread_local std::vector<float> visible;
  const std::size_t stride = shading::round_up_to_batch(points.count);
  if (visible.size() < stride * frame.lights.size()) visible.resize(stride * frame.lights.size());
  frame.shadows->evaluate(frame.lights, {points.px, points.py, points.pz, points.nx, points.ny, points.nz, gx, gy, gz,
                                         key, points.count, visible.data(), stride});
  shading::PointBatch shadowed = points;
  shadowed.visible = visible.data();
  shadowed.visible_stride = stride;
  shading::illuminate_batch(m.model, m.terms, frame.lights, frame.eye, shadowed);
}

}  // namespace valgus::raster
