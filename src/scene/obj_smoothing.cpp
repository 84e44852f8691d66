#include "scene/obj_smoothing.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace valgus {
namespace {

std::string_view next_word(std::string_view& rest) {
  const std::size_t b = rest.find_first_not_of(" \t");
  if (b == std::string_view::npos) return rest = {};
  const std::size_t e = std::min(rest.find_first_of(" \t", b), rest.size());
  const std::string_view word = rest.substr(b, e - b);
  rest.remove_prefix(e);
  return word;
}

template <typename T>
bool parse(std::string_view word, T& value) {
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  return ec == std::errc() && end != word.data();
}

// assimp parses numbers with its own fast_atof, which may differ from the
// correctly rounded value in the last bits.
bool same_position(const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 d = glm::abs(a - b);
  const float scale = std::max({1.0f, std::abs(a.x), std::abs(a.y), std::abs(a.z)});
  return std::max({d.x, d.y, d.z}) <= 1e-5f * scale;
}

struct Face {
  std::uint32_t group;
  std::uint32_t first_corner, corners;  // into the corner positions
};

}  // namespace

ObjSmoothing obj_smoothing_groups(std::string_view text, const Mesh& mesh) {
  ObjSmoothing out;
  std::vector<glm::vec3> v;
  std::vector<glm::vec3> corners;
  std::vector<Face> faces;
  std::uint32_t group = 0;  // faces before any `s` are not smoothed (the OBJ specification's default)
  bool any_group = false, bad_index = false;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    std::string_view rest = text.substr(0, end);
    text.remove_prefix(std::min(end + 1, text.size()));
    const std::string_view key = next_word(rest);
    if (key == "v") {
      glm::vec3 p(0.0f);
      for (int i = 0; i < 3; ++i) parse(next_word(rest), p[i]);
      v.push_back(p);
    } else if (key == "s") {
      any_group = true;
      const std::string_view word = next_word(rest);
      if (!parse(word, group)) group = 0;  // "off", or anything else that is not a number
    } else if (key == "f") {
      Face face{group, static_cast<std::uint32_t>(corners.size()), 0};
      for (std::string_view word = next_word(rest); !word.empty(); word = next_word(rest)) {
        long long index = 0;
        if (!parse(word.substr(0, word.find('/')), index)) break;
        // 1-based; negative counts back from the last vertex read so far.
        const long long at = index < 0 ? static_cast<long long>(v.size()) + index : index - 1;
        if (at < 0 || at >= static_cast<long long>(v.size())) {
          bad_index = true;
          break;
        }
        corners.push_back(v[static_cast<std::size_t>(at)]);
        ++face.corners;
      }
      if (face.corners >= 3) faces.push_back(face);  // points and lines make no triangles
    }
  }
  if (!any_group) return out;
  out.unmatched = true;
  std::size_t triangles = 0;
  for (const Face& f : faces) triangles += f.corners - 2;
  if (bad_index || triangles != mesh.triangles.size()) return out;
  std::vector<std::uint32_t> groups;
  groups.reserve(triangles);
  std::size_t t = 0;
  for (const Face& f : faces) {
    const auto first = corners.begin() + f.first_corner, last = first + f.corners;
    for (std::uint32_t k = 0; k + 2 < f.corners; ++k, ++t) {
      for (int c = 0; c < 3; ++c) {
        const glm::vec3& p = mesh.positions[mesh.triangles[t][c]];
        if (std::none_of(first, last, [&](const glm::vec3& q) { return same_position(p, q); })) return out;
      }
      groups.push_back(f.group);
    }
  }
  out.groups = std::move(groups);
  out.unmatched = false;
  return out;
}

}  // namespace valgus
