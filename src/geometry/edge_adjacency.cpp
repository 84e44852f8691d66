// Edge adjacency: one pass over the triangles' edges, keyed by the position
// ids of their two corners (smaller id first), so that each edge is found in
// O(1) and the whole mesh costs O(triangles).
#include "geometry/weld.h"

#include <valgus/mesh.h>

#include <unordered_map>

namespace valgus {

std::vector<MeshEdge> edge_adjacency(const Mesh& mesh) {
  const std::vector<std::uint32_t> id = identical_position_ids(mesh.positions);
  std::unordered_map<std::uint64_t, std::uint32_t> index;  // key -> edge
  index.reserve(mesh.triangles.size() * 3 / 2);
  std::vector<MeshEdge> edges;
  edges.reserve(mesh.triangles.size() * 3 / 2);
  std::vector<bool> non_manifold;
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const glm::uvec3& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      std::uint32_t ia = id[a], ib = id[b];
      if (ia == ib) continue;
      if (ia > ib) std::swap(ia, ib);
      const std::uint64_t key = (std::uint64_t(ia) << 32) | ib;
      const auto [it, inserted] = index.emplace(key, static_cast<std::uint32_t>(edges.size()));
      if (inserted) {
        edges.push_back({{a, b}, {f, MeshEdge::kNoFace}});
        non_manifold.push_back(false);
        continue;
      }
      MeshEdge& e = edges[it->second];
      if (e.face[1] == MeshEdge::kNoFace && !non_manifold[it->second]) {
        e.face[1] = f;
        continue;
      }
      // A third face: the edge becomes a boundary of every face that has it.
      if (!non_manifold[it->second]) {
        non_manifold[it->second] = true;
        const std::uint32_t second = e.face[1];
        e.face[1] = MeshEdge::kNoFace;
        edges.push_back({{e.v[0], e.v[1]}, {second, MeshEdge::kNoFace}});
      }
      edges.push_back({{a, b}, {f, MeshEdge::kNoFace}});
    }
  }
  return edges;
}

void compute_edge_adjacency(Mesh& mesh) { mesh.edges = edge_adjacency(mesh); }

}  // namespace valgus
