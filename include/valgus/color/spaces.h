#pragma once
// Colour spaces by name, as `valgus color convert` offers them. They all
// meet in CIE XYZ relative to D65 (0.3127, 0.3290) with the white at Y = 100
// (the `xyz` space): RGB spaces with another white (ACEScg) are adapted to
// D65 with Bradford; cmy, yiq, hsv and hls are models of encoded sRGB;
// lab, luv and their polar forms lch, lchuv use a reference white (D65
// unless another is chosen, reached from D65 XYZ by Bradford adaptation);
// oklab and oklch take XYZ / 100. Names are case-insensitive.
#include <valgus/color/adaptation.h>
#include <valgus/color/gamut.h>
#include <valgus/color/rgb_space.h>
#include <valgus/color/white_points.h>

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace valgus {

struct ConvertOptions {
  // Brings RGB results (and the sRGB behind cmy/yiq/hsv/hls) into gamut
  // before encoding; other spaces ignore it.
  GamutMapping mapping = GamutMapping::none;
  // The reference white of lab, luv, lch, lchuv (XYZ, Y = 100).
  glm::dvec3 white = kD65White;
};

// srgb, srgb-linear, rec709, ..., oklch in a fixed order (for help and errors).
const std::vector<std::string>& color_space_names();

// Throws valgus::Error naming `space` and listing the valid names, unless known.
void require_color_space(const std::string& space);

// True for the RGB spaces (encoded or linear), whose values are 0..1 and
// may be given as 8-bit codes.
bool is_rgb_space(const std::string& space);

// Empty if every component of `value` is within `space`'s range (RGB and
// cmy/hsv/hls channels 0..1, L* 0..100, hue 0..360, ...), else a description
// of the first that is not, e.g. "R = 255 is above 1".
std::string out_of_range(const std::string& space, const glm::dvec3& value);

// Both throw valgus::Error listing the valid names for an unknown `space`.
glm::dvec3 to_xyz(const std::string& space, const glm::dvec3& value, const ConvertOptions& options = {});
glm::dvec3 from_xyz(const std::string& space, const glm::dvec3& xyz, const ConvertOptions& options = {});

glm::dvec3 convert_color(const glm::dvec3& value, const std::string& from, const std::string& to,
                         const ConvertOptions& options = {});

// The XYZ (Y = 100) of a reference white named as an illuminant: "D65" is
// the RGB standards' (0.3127, 0.3290); any other name (D50, A, F2, ...) is
// the perfect reflector under that illuminant, CIE 1931 2° observer.
glm::dvec3 white_by_name(const std::string& illuminant);

// XYZ of a colour seen under `white` (same scale as xyz) to linear RGB of
// `space`, adapting `white` to the space's own white; white -> (1, 1, 1).
glm::dvec3 xyz_to_linear_rgb(const glm::dvec3& xyz, const glm::dvec3& white, const RgbSpace& space,
                             Adaptation method = Adaptation::bradford);

}  // namespace valgus
