// Colours as typed on the command line or stdin of `valgus color`.
#include "app/color_input.h"

#include <valgus/color/color_text.h>
#include <valgus/color/number.h>
#include <valgus/color/spaces.h>
#include <valgus/error.h>

#include <cctype>
#include <cmath>
#include <cstdio>

namespace valgus::app {

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v == 0 ? 0.0 : v);
  return buf;
}

std::string triple_text(const glm::dvec3& v) { return number(v.x) + " " + number(v.y) + " " + number(v.z); }

nlohmann::ordered_json triple_json(const glm::dvec3& v) { return nlohmann::ordered_json::array({v.x, v.y, v.z}); }

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string trim(const std::string& text) {
  const auto b = text.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return text.substr(b, text.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string current;
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == ',' || c == '\r') {
      if (!current.empty()) fields.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) fields.push_back(current);
  return fields;
}

glm::dvec3 parse_triple(const std::vector<std::string>& fields, const std::string& where) {
  if (fields.size() != 3) throw Error(where + ": expected 3 numbers, found " + std::to_string(fields.size()));
  glm::dvec3 v;
  for (int i = 0; i < 3; ++i)
    if (!parse_number(fields[i], v[i]) || !std::isfinite(v[i]))
      throw Error(where + ": '" + fields[i] + "' is not a finite number");
  return v;
}

namespace {

bool is_8bit_code(double v) { return v >= 0 && v <= 255 && v == std::floor(v); }

}  // namespace

ColorInput read_input(const std::string& text, const std::string& where, const ColorInputOptions& options) {
  const std::string t = trim(text);
  if (const auto srgb = parse_srgb_text(t)) {
    if (options.from_given && lower(options.from) != "srgb")
      throw Error(where + ": '" + t + "' is an sRGB colour; leave out --from or give --from srgb");
    return {*srgb, "srgb"};
  }
  if (options.from.empty())
    throw Error(where + ": '" + t + "' is not a colour (#rrggbb, #rgb, a CSS name or rgb(R, G, B)); "
                "give --from SPACE to convert numbers");
  glm::dvec3 v = parse_triple(split_fields(t), where);
  if (options.eight_bit) {
    for (int i = 0; i < 3; ++i)
      if (!is_8bit_code(v[i])) throw Error(where + ": --8bit takes integers 0-255, not " + number(v[i]));
    v /= 255.0;
  }
  const std::string problem = out_of_range(options.from, v);
  if (!problem.empty()) {
    std::string message =
        where + ": " + triple_text(v) + " is outside " + lower(options.from) + "'s range (" + problem + ")";
    if (is_rgb_space(options.from) && is_8bit_code(v.x) && is_8bit_code(v.y) && is_8bit_code(v.z))
      message += "; for 0-255 codes give --8bit";
    if (options.strict) throw Error(message);
    std::fprintf(stderr, "valgus: warning: %s\n", message.c_str());
  }
  return {v, options.from};
}

}  // namespace valgus::app
