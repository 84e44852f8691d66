// What `color convert` does with its stdin: bounded lines, numbers parsed
// strictly, every triple converted between two spaces picked by the first
// two bytes (out of all spaces), with the gamut mapping picked by the third.
#include "fuzz_file.h"
#include "io/input_file.h"

#include <valgus/color/number.h>
#include <valgus/color/spaces.h>
#include <valgus/error.h>

#include <cmath>
#include <sstream>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const std::vector<std::string> spaces = valgus::color_space_names();
  const std::string from = spaces[data[0] % spaces.size()], to = spaces[data[1] % spaces.size()];
  const char* const mappings[] = {"none", "clip", "desaturate"};
  valgus::ConvertOptions options;
  options.mapping = valgus::gamut_mapping_by_name(mappings[data[2] % 3]);
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 3, size - 3));
  try {
    while (const auto line = valgus::read_line(in, 4096, "stdin")) {
      std::istringstream fields(*line);
      std::string field;
      glm::dvec3 v;
      int n = 0;
      while (n < 3 && fields >> field) {
        if (!valgus::parse_number(field, v[n]) || !std::isfinite(v[n])) break;
        ++n;
      }
      if (n == 3) valgus::convert_color(v, from, to, options);
    }
  } catch (const valgus::Error&) {
  }
  return 0;
}
