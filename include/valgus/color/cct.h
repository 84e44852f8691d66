#pragma once
// Correlated colour temperature and Duv (CIE 015:2018 §9.5; Ohno, "Practical
// use and calculation of CCT and Duv", LEUKOS 10(1), 2013): the temperature
// of the point of the Planckian locus nearest to the colour in the CIE 1960
// (u, v) diagram, and the signed distance to it (positive above the locus,
// towards green). The locus is Planck's law (c2 = 1.4388e-2 m·K) seen by the
// CIE 1931 2° observer, as CIE 15 specifies.
#include <glm/vec2.hpp>

namespace valgus {

struct Cct {
  double kelvin;
  double duv;
};

// CIE 1960 UCS (u, v) of chromaticity (x, y).
glm::dvec2 xy_to_uv1960(glm::dvec2 xy);

// The locus is searched over 1000-100000 K; a colour whose nearest point
// lies at either end throws valgus::Error (its CCT is outside that range).
Cct correlated_color_temperature(glm::dvec2 xy);

}  // namespace valgus
