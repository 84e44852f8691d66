#include "scene/assimp_check.h"

#include "scene/file_access.h"

#include <valgus/error.h>

#include <cstdint>
#include <cstring>
#include <string_view>

namespace valgus {
namespace {

// Peak bytes assimp 5.2 (with our post-processing) holds per unit of input,
// measured with /usr/bin/time on generated files of 10^6 faces
// (docs/robustness.md): rounded up, so that the estimate errs on the safe side.
constexpr double kObjBytesPerCorner = 300;  // 1M triangles, 3M corners: 871 MB
constexpr double kObjBytesPerVertex = 64;
constexpr double kStlBytesPerTriangle = 1500;  // 1M triangles: 1.43 GB
// Other formats: by file size (an ASCII STL facet is ~250 bytes of text).
constexpr double kBytesPerFileByte = 8;

// Calls f(line) for each line, without its end of line.
template <typename F>
void for_each_line(std::string_view text, F&& f) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    f(line);
    start = end + 1;
  }
}

std::string_view trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool starts_with_word(std::string_view line, std::string_view word) {
  return line.substr(0, word.size()) == word && (line.size() == word.size() || line[word.size()] == ' ' ||
                                                 line[word.size()] == '\t');
}

std::size_t count_words(std::string_view s) {
  std::size_t n = 0;
  bool in_word = false;
  for (char c : s) {
    const bool space = c == ' ' || c == '\t';
    if (!space && !in_word) ++n;
    in_word = !space;
  }
  return n;
}

// What an MTL names: the last word of a texture statement (options such as
// "-bm 1" come before it).
void check_mtl(const std::string& mtl, const LoadOptions& options) {
  std::string text;
  try {
    text = read_file(mtl, options);
  } catch (const Error&) {
    return;  // assimp warns about a missing MTL and goes on; so do we
  }
  std::size_t line_no = 0;
  for_each_line(text, [&](std::string_view raw) {
    ++line_no;
    const std::string_view line = trim(raw);
    static const char* const kTextures[] = {"map_Ka", "map_Kd", "map_Ks", "map_Ns", "map_d", "map_Ke", "map_bump",
                                            "map_Bump", "bump", "disp", "decal", "refl", "norm", "map_Pr",
                                            "map_Pm", "map_Ps"};
    for (const char* key : kTextures) {
      if (!starts_with_word(line, key)) continue;
      const std::size_t last = line.find_last_of(" \t");
      const std::string name(line.substr(last + 1));
      resolve_reference(mtl, name, mtl + ":" + std::to_string(line_no) + ": " + key, options);
    }
  });
}

void check_estimate(const std::string& path, double estimate, const std::string& what, const LoadOptions& options) {
  if (estimate > static_cast<double>(options.memory_limit())) {
    throw Error(path + ": " + what + " would need about " + format_bytes(static_cast<std::uint64_t>(estimate)) +
                " to import, more than the memory limit of " + format_bytes(options.memory_limit()) +
                " (--max-memory)");
  }
}

void check_obj(const std::string& path, const std::string& text, const LoadOptions& options) {
  double corners = 0, vertices = 0;
  std::size_t line_no = 0;
  for_each_line(text, [&](std::string_view raw) {
    ++line_no;
    const std::string_view line = trim(raw);
    if (starts_with_word(line, "f")) {
      corners += static_cast<double>(count_words(line) - 1);
    } else if (starts_with_word(line, "v")) {
      ++vertices;
    } else if (starts_with_word(line, "mtllib")) {
      // assimp takes the rest of the line as one name; others split it at
      // spaces: every reading must stay inside.
      const std::string_view rest = trim(line.substr(6));
      const std::string where = path + ":" + std::to_string(line_no) + ": mtllib";
      check_mtl(resolve_reference(path, std::string(rest), where, options), options);
      std::size_t start = 0;
      while (start < rest.size()) {
        std::size_t end = rest.find_first_of(" \t", start);
        if (end == std::string_view::npos) end = rest.size();
        if (end > start) resolve_reference(path, std::string(rest.substr(start, end - start)), where, options);
        start = end + 1;
      }
    }
  });
  check_estimate(path, corners * kObjBytesPerCorner + vertices * kObjBytesPerVertex,
                 std::to_string(static_cast<std::uint64_t>(corners)) + " face corners and " +
                     std::to_string(static_cast<std::uint64_t>(vertices)) + " vertices",
                 options);
}

}  // namespace

std::string check_assimp_input(const std::string& path, const std::string& ext, const LoadOptions& options) {
  std::string text = read_file(path, options);
  if (ext == ".obj") {
    check_obj(path, text, options);
    return text;
  }
  std::uint32_t count = 0;
  if (text.size() >= 84) std::memcpy(&count, text.data() + 80, 4);  // little endian on every machine we build for
  // Binary when the size fits the count, as assimp decides (a binary
  // header may well start with "solid").
  if (ext == ".stl" && text.size() >= 84 && text.size() == 84 + 50ull * count) {
    check_estimate(path, count * kStlBytesPerTriangle, std::to_string(count) + " triangles", options);
    return text;
  }
  if (ext == ".stl") {
    double facets = 0;
    for (std::size_t at = text.find("facet"); at != std::string::npos; at = text.find("facet", at + 5)) ++facets;
    check_estimate(path, facets / 2 * kStlBytesPerTriangle,
                   std::to_string(static_cast<std::uint64_t>(facets / 2)) + " facets", options);
    return text;
  }
  check_estimate(path, static_cast<double>(text.size()) * kBytesPerFileByte, format_bytes(text.size()), options);
  return text;
}

}  // namespace valgus
