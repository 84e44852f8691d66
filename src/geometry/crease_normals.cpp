// Vertex normals with a crease angle: smooth across gentle edges, hard at
// sharp ones. Each corner of a face takes the weighted sum of the normals of
// the faces around its position that lie within the crease angle of *its
// own* face (so a cube corner gets three different normals and a sphere one
// shared normal), and corners that end up with the same normal and the same
// original vertex share a new vertex. Faces are gathered by position, not
// by vertex index, so a seam in the UVs does not crease the surface.
#include <valgus/mesh.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <tuple>
#include <unordered_map>

namespace valgus {
namespace {

// As in vertex_normals.cpp: faces below this |e1 x e2| / longest² are noise.
constexpr double kDegenerateRatio = 1e-6;
// Around a position shared by more faces than this (the centre of a big fan)
// the per-corner comparison would be quadratic; those get one smooth normal.
constexpr std::size_t kMostFacesCompared = 512;

struct PositionKey {
  std::uint32_t bits[3];
  bool operator==(const PositionKey& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
};
struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    return (std::size_t(k.bits[0]) * 73856093u) ^ (std::size_t(k.bits[1]) * 19349663u) ^ (std::size_t(k.bits[2]) * 83492791u);
  }
};

PositionKey key_of(const glm::vec3& p) {
  PositionKey k;
  for (int i = 0; i < 3; ++i) {
    const float v = p[i] == 0 ? 0.0f : p[i];  // -0 and +0 are one position
    std::memcpy(&k.bits[i], &v, sizeof v);
  }
  return k;
}

double corner_angle(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// Appends vertex `from` of every per-vertex array to the end (positions and
// normals are handled by the caller).
void copy_attributes(Mesh& mesh, std::uint32_t from) {
  if (!mesh.uv0.empty()) mesh.uv0.push_back(mesh.uv0[from]);
  if (!mesh.uv1.empty()) mesh.uv1.push_back(mesh.uv1[from]);
  if (!mesh.tangents.empty()) mesh.tangents.push_back(mesh.tangents[from]);
  if (!mesh.colors.empty()) mesh.colors.push_back(mesh.colors[from]);
}

}  // namespace

void compute_crease_normals(Mesh& mesh, NormalWeighting weighting, double crease_deg,
                            const std::vector<std::uint32_t>& smoothing_groups) {
  const bool grouped = !smoothing_groups.empty() && smoothing_groups.size() == mesh.triangles.size();
  const std::size_t faces = mesh.triangles.size();
  // Per face: unit normal (zero when degenerate) and, per corner, the weight
  // its face normal gets at that corner.
  std::vector<glm::dvec3> unit(faces, glm::dvec3(0.0));
  std::vector<glm::dvec3> corner_weight(faces, glm::dvec3(0.0));
  for (std::size_t f = 0; f < faces; ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::dvec3 p0(mesh.positions[t[0]]), p1(mesh.positions[t[1]]), p2(mesh.positions[t[2]]);
    const glm::dvec3 e01 = p1 - p0, e12 = p2 - p1, e20 = p0 - p2;
    const glm::dvec3 c = glm::cross(e01, -e20);
    const double twice_area = glm::length(c);
    const double longest_sq = std::max({glm::dot(e01, e01), glm::dot(e12, e12), glm::dot(e20, e20)});
    if (!(twice_area > kDegenerateRatio * longest_sq)) continue;
    unit[f] = c / twice_area;
    switch (weighting) {
      case NormalWeighting::unit: corner_weight[f] = glm::dvec3(1.0); break;
      case NormalWeighting::area: corner_weight[f] = glm::dvec3(twice_area); break;
      case NormalWeighting::angle:
        corner_weight[f] = {corner_angle(e01, -e20), corner_angle(e12, -e01), corner_angle(e20, -e12)};
        break;
    }
  }
  // The faces (and which corner) around each position.
  std::unordered_map<PositionKey, std::vector<std::pair<std::uint32_t, int>>, PositionHash> around;
  for (std::size_t f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k)
      around[key_of(mesh.positions[mesh.triangles[f][k]])].push_back({static_cast<std::uint32_t>(f), k});

  const double cos_crease = std::cos(std::clamp(crease_deg, 0.0, 180.0) * std::numbers::pi / 180);
  const std::size_t original = mesh.positions.size();
  mesh.normals.assign(original, glm::vec3(0, 0, 1));
  std::vector<bool> used(original, false);
  // (original vertex, normal) -> vertex, for corners that can share one.
  std::map<std::tuple<std::uint32_t, float, float, float>, std::uint32_t> vertex_of;
  std::map<std::uint32_t, glm::dvec3> group_sum;
  for (const auto& [key, corners] : around) {
    const bool compare = corners.size() <= kMostFacesCompared;
    glm::dvec3 all(0.0);
    for (const auto& [g, k] : corners) all += unit[g] * corner_weight[g][k];
    if (grouped) {
      // Smoothing groups: a face joins exactly the faces of its own group
      // at this position, whatever the angle; group 0 joins none.
      group_sum.clear();
      for (const auto& [g, k] : corners)
        if (smoothing_groups[g] != 0) group_sum[smoothing_groups[g]] += unit[g] * corner_weight[g][k];
    }
    for (const auto& [f, k] : corners) {
      glm::dvec3 sum = all;
      if (grouped) {
        sum = smoothing_groups[f] != 0 ? group_sum[smoothing_groups[f]] : unit[f];
      } else if (compare && unit[f] != glm::dvec3(0.0)) {
        sum = glm::dvec3(0.0);
        for (const auto& [g, j] : corners)
          if (glm::dot(unit[f], unit[g]) >= cos_crease - 1e-12) sum += unit[g] * corner_weight[g][j];
      }
      const double len = glm::length(sum);
      const glm::vec3 n = len > 0 ? glm::vec3(sum / len) : glm::vec3(0, 0, 1);
      const std::uint32_t v = mesh.triangles[f][k];
      const auto id = std::make_tuple(v, n.x, n.y, n.z);
      auto it = vertex_of.find(id);
      if (it == vertex_of.end()) {
        std::uint32_t target = v;
        if (used[v]) {  // the vertex already carries another normal: split it
          target = static_cast<std::uint32_t>(mesh.positions.size());
          mesh.positions.push_back(mesh.positions[v]);
          mesh.normals.push_back(n);
          copy_attributes(mesh, v);
        } else {
          used[v] = true;
          mesh.normals[v] = n;
        }
        it = vertex_of.emplace(id, target).first;
      }
      mesh.triangles[f][k] = it->second;
    }
  }
}

}  // namespace valgus
