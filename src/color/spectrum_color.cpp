// Spectrum -> XYZ -> CIELAB and sRGB, for reflectances and for emitters.
#include <valgus/color/spectrum_color.h>
#include <valgus/color/cielab.h>
#include <valgus/color/color_text.h>
#include <valgus/color/illuminant.h>
#include <valgus/color/spaces.h>
#include <valgus/error.h>

#include <algorithm>
#include <cmath>

namespace valgus {

namespace {

// Values near the double limit would overflow the sums into inf and NaN.
void require_finite(const glm::dvec3& xyz) {
  if (!std::isfinite(xyz.x + xyz.y + xyz.z))
    throw Error("the spectrum's values are too large: its XYZ is not finite");
}

// Shared tail: `relative` is on the white's scale (white Y = 100).
void finish(SpectrumColor& c, const glm::dvec3& relative, GamutMapping mapping) {
  c.lab = xyz_to_lab(relative, c.white);
  c.in_gamut = in_gamut(c.srgb_linear);
  c.srgb = srgb_space().encode(map_to_gamut(c.srgb_linear, srgb_space(), mapping));
}

}  // namespace

glm::ivec3 SpectrumColor::srgb_8bit() const { return to_8bit(srgb); }

SpectrumColor reflectance_color(const Spectrum& reflectance, const Spectrum& illuminant,
                                const Observer& observer, GamutMapping mapping) {
  SpectrumColor c;
  c.xyz = tristimulus_reflective(reflectance, illuminant, observer);
  require_finite(c.xyz);
  c.white = white_point(illuminant, observer);
  c.srgb_linear = xyz_to_linear_rgb(c.xyz, c.white, srgb_space());
  finish(c, c.xyz, mapping);
  return c;
}

SpectrumColor emitter_color(const Spectrum& power, const Observer& observer, GamutMapping mapping, double k) {
  SpectrumColor c;
  c.xyz = tristimulus_emissive(power, observer, k);
  require_finite(c.xyz);
  c.white = white_point(illuminant_d65(), observer);
  const glm::dvec3 relative = c.xyz.y > 0 ? c.xyz * (100 / c.xyz.y) : glm::dvec3(0.0);
  c.srgb_linear = xyz_to_linear_rgb(relative, c.white, srgb_space());
  const double peak = std::max({c.srgb_linear.x, c.srgb_linear.y, c.srgb_linear.z});
  if (peak > 0) c.srgb_linear /= peak;
  finish(c, relative, mapping);
  return c;
}

}  // namespace valgus
