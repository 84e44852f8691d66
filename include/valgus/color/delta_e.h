#pragma once
// Colour differences between two CIELAB colours (same white):
//  - ΔE*ab (CIE 1976): the Euclidean distance in L*a*b*.
//  - ΔE*94 (CIE 116-1995): ΔL*, ΔC*ab, ΔH*ab weighted by S_L = 1,
//    S_C = 1 + K1·C*₁, S_H = 1 + K2·C*₁ with C*₁ the chroma of the first
//    (reference) colour, so it is not symmetric; graphic-arts constants
//    K1 = 0.045, K2 = 0.015 by default (textiles: kL = 2, K1 = 0.048, K2 = 0.014).
//  - CIEDE2000 (CIE 142-2001), implemented as in Sharma, Wu & Dalal, Color
//    Res. Appl. 30(1), 2005.
// kL, kC, kH are the parametric factors of ΔE94 and ΔE2000 (1 by default).
#include <glm/vec3.hpp>

namespace valgus {

struct ParametricFactors {
  double k_l = 1, k_c = 1, k_h = 1;
};

double delta_e_76(const glm::dvec3& lab1, const glm::dvec3& lab2);

struct Cie94Constants {
  double k1 = 0.045, k2 = 0.015;
};
double delta_e_94(const glm::dvec3& reference, const glm::dvec3& sample, const ParametricFactors& k = {},
                  const Cie94Constants& constants = {});

double delta_e_2000(const glm::dvec3& lab1, const glm::dvec3& lab2, const ParametricFactors& k = {});

}  // namespace valgus
