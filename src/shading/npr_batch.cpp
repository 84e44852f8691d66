#include "shading/npr_batch.h"

#include "shading/gooch.h"
#include "shading/map_shading.h"
#include "shading/toon.h"

namespace valgus::shading {

void shade_npr_batch(const NprStyle& style, const SurfaceTerms& surface, std::span<const PreparedLight> lights,
                     const glm::vec3& eye, const PointBatch& batch) {
  const NprStyle* npr = &style;
  const glm::vec3 sun = sun_direction(npr->map.sun_azimuth_deg, npr->map.sun_altitude_deg);
  for (std::size_t i = 0; i < batch.count; ++i) {
    const glm::vec3 p(batch.px[i], batch.py[i], batch.pz[i]), n(batch.nx[i], batch.ny[i], batch.nz[i]);
    const glm::vec3 v = glm::normalize(eye - p);
    glm::vec3 c;
    switch (npr->model) {
      case NprModel::toon: c = shade_toon(npr->toon, surface, lights, p, n, v); break;
      case NprModel::gooch: c = shade_gooch(npr->gooch, surface, lights, p, n, v); break;
      default: c = shade_map(npr->map, sun, n, p.y); break;
    }
    batch.r[i] = c.x, batch.g[i] = c.y, batch.b[i] = c.z;
  }
}

}  // namespace valgus::shading
