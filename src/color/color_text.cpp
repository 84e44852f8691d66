// Hex codes, CSS names and rgb() as CSS Color 4 §5 and §6.1 define them.
#include <valgus/color/color_text.h>
#include <valgus/color/css_colors.h>
#include <valgus/color/number.h>
#include <valgus/error.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <vector>

namespace valgus {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

glm::dvec3 parse_hex(std::string_view digits, std::string_view text) {
  if (digits.size() != 3 && digits.size() != 6)
    throw Error("'" + std::string(text) + "': a hex colour has 3 or 6 digits (#rgb or #rrggbb)");
  std::vector<int> v;
  for (char c : digits) {
    if (hex_digit(c) < 0) throw Error("'" + std::string(text) + "': '" + c + "' is not a hex digit");
    v.push_back(hex_digit(c));
  }
  // #rgb is #rrggbb with each digit doubled (CSS Color 4 §5.2).
  auto channel = [&](int i) { return digits.size() == 3 ? v[i] * 17 : v[2 * i] * 16 + v[2 * i + 1]; };
  return glm::dvec3(channel(0), channel(1), channel(2)) / 255.0;
}

// The inside of rgb(...): three numbers 0-255 or percentages, separated by
// commas or spaces.
glm::dvec3 parse_rgb_function(std::string_view inside, std::string_view text) {
  std::vector<std::string> fields;
  std::string current;
  for (char c : inside) {
    if (c == ',' || c == ' ' || c == '\t') {
      if (!current.empty()) fields.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) fields.push_back(current);
  const std::string where = "'" + std::string(text) + "'";
  if (fields.size() != 3) throw Error(where + ": rgb() takes 3 numbers (0-255) or percentages");
  glm::dvec3 rgb;
  for (int i = 0; i < 3; ++i) {
    std::string f = fields[i];
    const bool percent = !f.empty() && f.back() == '%';
    if (percent) f.pop_back();
    double v;
    if (!parse_number(f, v) || !std::isfinite(v)) throw Error(where + ": '" + fields[i] + "' is not a number");
    const double top = percent ? 100 : 255;
    if (v < 0 || v > top)
      throw Error(where + ": " + fields[i] + " is outside " + (percent ? "0%-100%" : "0-255"));
    rgb[i] = v / top;
  }
  return rgb;
}

}  // namespace

std::optional<glm::dvec3> parse_srgb_text(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (text.front() == '#') return parse_hex(text.substr(1), text);
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.rfind("rgb(", 0) == 0) {
    if (lower.back() != ')') throw Error("'" + std::string(text) + "': rgb(...) is missing its ')'");
    return parse_rgb_function(std::string_view(lower).substr(4, lower.size() - 5), text);
  }
  if (const auto named = css_named_color(lower)) return glm::dvec3(*named) / 255.0;
  return std::nullopt;
}

glm::ivec3 to_8bit(const glm::dvec3& encoded) {
  glm::ivec3 code;
  for (int i = 0; i < 3; ++i) code[i] = static_cast<int>(std::lround(std::clamp(encoded[i], 0.0, 1.0) * 255));
  return code;
}

std::string srgb_hex(const glm::dvec3& srgb) {
  const glm::ivec3 code = to_8bit(srgb);
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", code.x, code.y, code.z);
  return buf;
}

}  // namespace valgus
