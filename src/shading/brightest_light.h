#pragma once
// The light that delivers the most at a point (largest f_att spot Y(L)), for
// the styles that take one light instead of the lecture's sum.
#include "shading/light.h"

#include <span>

namespace valgus::shading {

struct BrightestLight {
  const PreparedLight* light = nullptr;  // nullptr: no light reaches the point
  Incidence in{};
};

BrightestLight brightest_light(std::span<const PreparedLight> lights, const glm::vec3& p);

}  // namespace valgus::shading
