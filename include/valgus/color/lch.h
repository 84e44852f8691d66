#pragma once
// The polar (cylindrical) form of an opponent space: (L, a, b) ->
// (L, C, h) with C = sqrt(a² + b²) and h = atan2(b, a) in degrees [0, 360).
// LCh(ab) is CIELAB's, LCh(uv) CIELUV's, OKLCh Oklab's (CIE 15:2004 §8.2.1,
// §8.2.2; Ottosson 2020). A neutral (a = b = 0) has no hue: h = 0.
#include <glm/vec3.hpp>

namespace valgus {

glm::dvec3 opponent_to_polar(const glm::dvec3& lab);
glm::dvec3 polar_to_opponent(const glm::dvec3& lch);

}  // namespace valgus
