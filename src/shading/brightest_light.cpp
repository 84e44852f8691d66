#include "shading/brightest_light.h"

#include "shading/toon.h"

namespace valgus::shading {

BrightestLight brightest_light(std::span<const PreparedLight> lights, const glm::vec3& p) {
  BrightestLight best;
  float best_y = 0;
  for (const PreparedLight& light : lights) {
    const Incidence in = incidence(light, p);
    const float y = in.scale * luminance(light.L);
    if (y > best_y) best_y = y, best = {&light, in};
  }
  return best;
}

}  // namespace valgus::shading
