#include "raster/textured_shadows.h"

#include <vector>

namespace valgus::raster {
namespace {

// Each run of points of one material through shading::textured_points.
void read_maps(const Frame& frame, TexturedBatch& t) {
  thread_local std::vector<TexturedPoint> points(kTexturedBatch);
  for (int first = 0; first < t.count;) {
    int end = first + 1;
    while (end < t.count && t.material[end] == t.material[first]) ++end;
    const MaterialFrame& m = frame.materials[t.material[first]];
    shading::textured_points(textured_material(frame, m),
                             {t.inputs + first, t.n_front + first, t.back_face + first, end - first}, points.data());
    for (int i = first; i < end; ++i) {
      const TexturedPoint& p = points[static_cast<std::size_t>(i - first)];
      t.nx[i] = p.n.x, t.ny[i] = p.n.y, t.nz[i] = p.n.z;
      t.alpha[i] = p.alpha;
      t.model[i] = m.model;
      if (m.model == ReflectionModel::gltf_pbr) {
        t.gltf.set(i, p.terms);
      } else {
        t.terms[i] = p.terms;
        ++t.others;
      }
    }
    first = end;
  }
}

}  // namespace

void light_textured_batch(const Frame& frame, TexturedBatch& t) {
  t.others = 0;
  read_maps(frame, t);
  // Grows once per thread to the batch times the light count, then reused.
  thread_local std::vector<float> visible;
  const std::size_t stride = shading::round_up_to_batch(static_cast<std::size_t>(t.count));
  if (frame.shadows) {
    if (visible.size() < stride * frame.lights.size()) visible.resize(stride * frame.lights.size());
    frame.shadows->evaluate(frame.lights, {t.px, t.py, t.pz, t.nx, t.ny, t.nz, t.gx, t.gy, t.gz, t.key,
                                           static_cast<std::size_t>(t.count), visible.data(), stride});
  }
  if (t.others < t.count) {
    // Every lane as gltf-pbr with its own material; the other models'
    // lanes are overwritten below.
    const shading::GltfPointMaterial materials = t.gltf.view();
    shading::PointBatch b = t.batch(t.count);
    b.gltf = &materials;
    if (frame.shadows) b.visible = visible.data(), b.visible_stride = stride;
    shading::illuminate_batch(ReflectionModel::gltf_pbr, shading::SurfaceTerms{}, frame.lights, frame.eye, b);
  }
  if (t.others > 0) {
    for (int i = 0; i < t.count; ++i) {
      if (t.model[i] == ReflectionModel::gltf_pbr) continue;
      const glm::vec3 p(t.px[i], t.py[i], t.pz[i]), n(t.nx[i], t.ny[i], t.nz[i]);
      const auto seen = [&](std::size_t light, const shading::Incidence&) {
        return frame.shadows ? visible[light * stride + i] : 1.0f;
      };
      const glm::vec3 c =
          shading::illuminate(t.model[i], t.terms[i], frame.lights, p, n, glm::normalize(frame.eye - p), seen);
      t.r[i] = c.x, t.g[i] = c.y, t.b[i] = c.z;
    }
  }
  t.others = 0;
}

}  // namespace valgus::raster
