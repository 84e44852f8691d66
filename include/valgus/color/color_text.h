#pragma once
// Colours as people type them, all of which name encoded sRGB (CSS Color 4):
// "#rgb", "#rrggbb", a CSS named colour, "rgb(R, G, B)" or "rgb(R G B)" with
// numbers 0-255 or percentages 0%-100%. Case is ignored.
#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace valgus {

// Encoded sRGB in 0..1; nullopt when `text` is none of the forms (a plain
// number, say). Throws valgus::Error for text that starts like one of them
// but is malformed ("#12345", "rgb(1, 2)", "rgb(300, 0, 0)").
std::optional<glm::dvec3> parse_srgb_text(std::string_view text);

// Encoded values as 8-bit codes: each clamped to 0..1, times 255, rounded to nearest.
glm::ivec3 to_8bit(const glm::dvec3& encoded);
// to_8bit(srgb) as "#rrggbb".
std::string srgb_hex(const glm::dvec3& srgb);

}  // namespace valgus
