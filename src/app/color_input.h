#pragma once
// Reading and printing colours for the `valgus color` subcommands: one
// colour as typed (colour text or three numbers in a space), numbers with
// 10 significant digits.
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace valgus::app {

// 10 significant digits (the issue asks for at least 7); -0 printed as 0.
std::string number(double v);
std::string triple_text(const glm::dvec3& v);
nlohmann::ordered_json triple_json(const glm::dvec3& v);

std::string lower(std::string text);
std::string trim(const std::string& text);

// Fields separated by spaces, tabs or commas.
std::vector<std::string> split_fields(const std::string& line);
// Three finite numbers, or an Error starting with `where`.
glm::dvec3 parse_triple(const std::vector<std::string>& fields, const std::string& where);

struct ColorInputOptions {
  std::string from;         // space of numeric input
  bool from_given = false;  // the user chose `from` (else it is a default, or empty)
  bool eight_bit = false;   // numbers are 0-255 codes of an RGB space
  bool strict = false;      // out of range is an error, not a warning
};

struct ColorInput {
  glm::dvec3 value;
  std::string space;
};

// One colour: colour text (#rrggbb, #rgb, a CSS name, rgb(...)) is sRGB (an
// error if another space was chosen); anything else is three numbers in
// `from`. A value outside the space's range warns on stderr, or with
// `strict` is an Error; errors start with `where`.
ColorInput read_input(const std::string& text, const std::string& where, const ColorInputOptions& options);

}  // namespace valgus::app
