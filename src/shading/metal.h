#pragma once
// Named measured metals (Au, Ag, Cu, Al): the exact conductor Fresnel
// reflectance R(lambda, theta) from each metal's tabulated complex index
// n(lambda) + i k(lambda) (data/spectra/metals), reduced to linear RGB of the
// output space (sRGB, D65) the way the colour module reduces any reflectance:
// integrated against the CIE 1931 2-degree colour-matching functions under
// D65, the output space's white, so that R = 1 everywhere gives (1, 1, 1).
// Reflectance depends on the angle, so this is done at kSamples angles once
// per metal and read by linear interpolation in cos theta.
#include <valgus/scene.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <string>

namespace valgus::shading {

struct MetalTable {
  static constexpr int kSamples = 129;
  // rgb[i]: reflectance at cos theta = i / (kSamples - 1).
  std::array<glm::vec3, kSamples> rgb;

  glm::vec3 operator()(float cos_theta) const {
    const float x = std::clamp(cos_theta, 0.0f, 1.0f) * float(kSamples - 1);
    const int i = std::min(static_cast<int>(x), kSamples - 2);
    const float t = x - float(i);
    return rgb[i] + t * (rgb[i + 1] - rgb[i]);
  }
};

// The table of a named metal, computed on first use (thread-safe) from the
// n, k table compiled into the library (valgus/color/data.h).
const MetalTable& metal_table(Metal metal);

// "Au" -> Metal::gold, ...; Metal::none for an unknown name.
Metal metal_by_symbol(const std::string& symbol);
const char* metal_symbol(Metal metal);
// The data file (relative to the data folder) holding the metal's n and k.
std::string metal_data_file(Metal metal);

}  // namespace valgus::shading
