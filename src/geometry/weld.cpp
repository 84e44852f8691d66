#include "geometry/weld.h"

#include <bit>
#include <cstdint>
#include <unordered_map>

namespace valgus {
namespace {

struct PositionHash {
  std::size_t operator()(const glm::vec3& p) const {
    std::size_t h = 0;
    for (int i = 0; i < 3; ++i) {
      // +0.0f turns -0 into +0, so that equal values hash alike.
      h = h * 0x9E3779B97F4A7C15ull + std::bit_cast<std::uint32_t>(p[i] + 0.0f);
    }
    return h;
  }
};

}  // namespace

std::vector<std::uint32_t> identical_position_ids(const std::vector<glm::vec3>& positions) {
  std::unordered_map<glm::vec3, std::uint32_t, PositionHash> first;
  first.reserve(positions.size());
  std::vector<std::uint32_t> ids(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i)
    ids[i] = first.emplace(positions[i], static_cast<std::uint32_t>(i)).first->second;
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
