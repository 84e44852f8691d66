#include "geometry/weld.h"

#include <bit>
#include <cstdint>
#include <algorithm>
#include <array>
#include <numeric>

namespace valgus {
namespace {

// A position's bits with -0 made +0, so that equal values compare alike.
std::array<std::uint32_t, 3> bits_of(const glm::vec3& p) {
  return {std::bit_cast<std::uint32_t>(p.x + 0.0f), std::bit_cast<std::uint32_t>(p.y + 0.0f),
          std::bit_cast<std::uint32_t>(p.z + 0.0f)};
}

}  // namespace

// Sorting the indices by position costs 4 bytes a vertex beside the answer,
// where a hash map of positions took about 50.
std::vector<std::uint32_t> identical_position_ids(const std::vector<glm::vec3>& positions) {
  std::vector<std::uint32_t> order(positions.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto ka = bits_of(positions[a]), kb = bits_of(positions[b]);
    return ka != kb ? ka < kb : a < b;
  });
  std::vector<std::uint32_t> ids(positions.size());
  for (std::size_t s = 0; s < order.size();) {
    std::size_t e = s + 1;
    while (e < order.size() && bits_of(positions[order[e]]) == bits_of(positions[order[s]])) ++e;
    for (std::size_t r = s; r < e; ++r) ids[order[r]] = order[s];  // the first index of the run
    s = e;
  }
  return ids;
}

void weld_identical_positions(Mesh& mesh) {
  const std::vector<std::uint32_t> first = identical_position_ids(mesh.positions);
  // Kept positions are renumbered densely in their original order.
  std::vector<std::uint32_t> remap(mesh.positions.size());
  std::vector<glm::vec3> kept;
  kept.reserve(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    if (first[i] == i) {
      remap[i] = static_cast<std::uint32_t>(kept.size());
      kept.push_back(mesh.positions[i]);
    } else {
      remap[i] = remap[first[i]];
    }
  }
  for (glm::uvec3& t : mesh.triangles) t = glm::uvec3(remap[t[0]], remap[t[1]], remap[t[2]]);
  mesh.positions = std::move(kept);
}

}  // namespace valgus
