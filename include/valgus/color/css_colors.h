#pragma once
// The named colours of CSS Color Module Level 4 (§6.1, 148 names including
// the grey/gray spellings and rebeccapurple), as 8-bit sRGB codes.
#include <glm/vec3.hpp>

#include <optional>
#include <string_view>

namespace valgus {

// `name` compared without regard to ASCII case; nullopt if CSS has no such name.
std::optional<glm::ivec3> css_named_color(std::string_view name);

}  // namespace valgus
