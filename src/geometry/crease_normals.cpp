// Vertex normals with a crease angle: smooth across gentle edges, hard at
// sharp ones. Each corner of a face takes the weighted sum of the normals of
// the faces around its position that lie within the crease angle of *its
// own* face (so a cube corner gets three different normals and a sphere one
// shared normal), and corners that end up with the same normal and the same
// original vertex share a new vertex. Faces are gathered by position, not
// by vertex index, so a seam in the UVs does not crease the surface.
//
// Memory: the corners around each position are one flat list indexed by
// position (12 bytes a face, 4 a vertex) and face normals are recomputed per
// position instead of stored, so the transient cost stays a fraction of the
// mesh's own (a million-face grid: about 40 MB, where a map of vectors per
// position took 260 MB).
#include "geometry/weld.h"

#include <valgus/mesh.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>
#include <utility>

namespace valgus {
namespace {

// As in vertex_normals.cpp: faces below this |e1 x e2| / longest² are noise.
constexpr double kDegenerateRatio = 1e-6;
// Around a position shared by more faces than this (the centre of a big fan)
// the per-corner comparison would be quadratic; those get one smooth normal.
constexpr std::size_t kMostFacesCompared = 512;

double corner_angle(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// One corner around a position: its face's unit normal (zero when
// degenerate) and the weight that normal gets at this corner.
struct Corner {
  std::uint32_t face;
  int k;
  glm::dvec3 unit;
  double weight;
};

Corner corner_of(const Mesh& mesh, std::uint32_t f, int k, NormalWeighting weighting) {
  Corner c{f, k, glm::dvec3(0.0), 0.0};
  const glm::uvec3 t = mesh.triangles[f];
  const glm::dvec3 p0(mesh.positions[t[0]]), p1(mesh.positions[t[1]]), p2(mesh.positions[t[2]]);
  const glm::dvec3 e01 = p1 - p0, e12 = p2 - p1, e20 = p0 - p2;
  const glm::dvec3 cross = glm::cross(e01, -e20);
  const double twice_area = glm::length(cross);
  const double longest_sq = std::max({glm::dot(e01, e01), glm::dot(e12, e12), glm::dot(e20, e20)});
  if (!(twice_area > kDegenerateRatio * longest_sq)) return c;
  c.unit = cross / twice_area;
  switch (weighting) {
    case NormalWeighting::unit: c.weight = 1.0; break;
    case NormalWeighting::area: c.weight = twice_area; break;
    case NormalWeighting::angle:
      c.weight = k == 0 ? corner_angle(e01, -e20) : k == 1 ? corner_angle(e12, -e01) : corner_angle(e20, -e12);
      break;
  }
  return c;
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
  const std::size_t original = mesh.positions.size();
  // The corners (3 face + k) around each position, in face order: counted
  // per position id, then placed (start[p] .. start[p + 1]).
  const std::vector<std::uint32_t> id = identical_position_ids(mesh.positions);
  std::vector<std::uint32_t> start(original + 1, 0);
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++start[id[t[k]]];
  std::uint32_t sum = 0;
  for (std::uint32_t& s : start) s = std::exchange(sum, sum + s);
  std::vector<std::uint32_t> around(3 * faces);
  for (std::size_t f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k) around[start[id[mesh.triangles[f][k]]]++] = static_cast<std::uint32_t>(3 * f + k);
  // Placing moved each start to the next position's: move them back.
  std::copy_backward(start.begin(), start.end() - 1, start.end());
  start[0] = 0;

  const double cos_crease = std::cos(std::clamp(crease_deg, 0.0, 180.0) * std::numbers::pi / 180);
  mesh.normals.assign(original, glm::vec3(0, 0, 1));
  std::vector<bool> used(original, false);
  std::vector<Corner> corners;
  // (original vertex, normal) -> vertex, for corners that can share one;
  // a vertex belongs to one position, so the map lives for one position.
  std::map<std::tuple<std::uint32_t, float, float, float>, std::uint32_t> vertex_of;
  std::map<std::uint32_t, glm::dvec3> group_sum;
  for (std::size_t p = 0; p < original; ++p) {
    if (start[p] == start[p + 1]) continue;
    corners.clear();
    for (std::uint32_t i = start[p]; i < start[p + 1]; ++i) corners.push_back(corner_of(mesh, around[i] / 3, around[i] % 3, weighting));
    const bool compare = corners.size() <= kMostFacesCompared;
    glm::dvec3 all(0.0);
    for (const Corner& c : corners) all += c.unit * c.weight;
    if (grouped) {
      // Smoothing groups: a face joins exactly the faces of its own group
      // at this position, whatever the angle; group 0 joins none.
      group_sum.clear();
      for (const Corner& c : corners)
        if (smoothing_groups[c.face] != 0) group_sum[smoothing_groups[c.face]] += c.unit * c.weight;
    }
    vertex_of.clear();
    for (const Corner& c : corners) {
      glm::dvec3 n_sum = all;
      if (grouped) {
        n_sum = smoothing_groups[c.face] != 0 ? group_sum[smoothing_groups[c.face]] : c.unit;
      } else if (compare && c.unit != glm::dvec3(0.0)) {
        n_sum = glm::dvec3(0.0);
        for (const Corner& g : corners)
          if (glm::dot(c.unit, g.unit) >= cos_crease - 1e-12) n_sum += g.unit * g.weight;
      }
      const double len = glm::length(n_sum);
      const glm::vec3 n = len > 0 ? glm::vec3(n_sum / len) : glm::vec3(0, 0, 1);
      const std::uint32_t v = mesh.triangles[c.face][c.k];
      const auto key = std::make_tuple(v, n.x, n.y, n.z);
      auto it = vertex_of.find(key);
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
        it = vertex_of.emplace(key, target).first;
      }
      mesh.triangles[c.face][c.k] = it->second;
    }
  }
}

}  // namespace valgus
