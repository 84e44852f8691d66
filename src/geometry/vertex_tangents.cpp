// Tangent frames for normal mapping when a file has none, following the rules
// of MikkTSpace (Mikkelsen 2008, the tangent space glTF's normal maps are
// baked in) with our own code:
//  * per triangle, the tangent T = dp/du and bitangent B = dp/dv' solved
//    from its edges and UV differences, where v' = -v: glTF's v grows down
//    the image while a normal map's green axis points up it (MikkTSpace works
//    with v up), so B points towards the image's top;
//  * per corner, T projected onto the plane of the vertex normal
//    (Gram-Schmidt) and normalised, weighted by the corner angle (only the
//    direction of T counts, not its length, so that the UV scale of one face
//    does not dominate its neighbours);
//  * the handedness of the corner is the sign of (n x T) . B: +1 for an
//    ordinary mapping, -1 where the UVs are mirrored;
//  * corners of opposite handedness never share a tangent: a vertex used by
//    both is split in two, as MikkTSpace does, so that both halves of a
//    mirrored model light correctly (NormalTangentMirrorTest).
#include <valgus/mesh.h>

#include <glm/geometric.hpp>

#include <array>
#include <cmath>

namespace valgus {
namespace {

double corner_angle(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// A unit vector orthogonal to n, for vertices no proper face gives a tangent.
glm::dvec3 any_orthogonal(const glm::dvec3& n) {
  const glm::dvec3 axis = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(axis - n * glm::dot(n, axis));
}

// Copies vertex `from` of every per-vertex array to a new last vertex.
std::uint32_t duplicate_vertex(Mesh& mesh, std::uint32_t from) {
  auto copy = [from](auto& attribute) {
    if (!attribute.empty()) attribute.push_back(attribute[from]);
  };
  copy(mesh.positions);
  copy(mesh.normals);
  copy(mesh.uv0);
  copy(mesh.uv1);
  copy(mesh.colors);
  return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

}  // namespace

void compute_vertex_tangents(Mesh& mesh, std::uint32_t texcoord) {
  const std::vector<glm::vec2>& uv = texcoord == 0 ? mesh.uv0 : mesh.uv1;
  if (uv.size() != mesh.positions.size() || mesh.normals.size() != mesh.positions.size()) return;
  const std::size_t vertices = mesh.positions.size();
  // sum[v][0]: right-handed corners, sum[v][1]: mirrored ones.
  std::vector<std::array<glm::dvec3, 2>> sum(vertices, {glm::dvec3(0.0), glm::dvec3(0.0)});
  // Handedness of each corner: +1, -1, or 0 for corners of faces whose UVs
  // (or positions) are degenerate, which contribute nothing.
  std::vector<std::array<int, 3>> corner_sign(mesh.triangles.size(), {0, 0, 0});
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const glm::uvec3& t = mesh.triangles[f];
    const glm::dvec3 p[3] = {glm::dvec3(mesh.positions[t[0]]), glm::dvec3(mesh.positions[t[1]]),
                             glm::dvec3(mesh.positions[t[2]])};
    const glm::dvec2 w[3] = {glm::dvec2(uv[t[0]].x, -uv[t[0]].y), glm::dvec2(uv[t[1]].x, -uv[t[1]].y),
                             glm::dvec2(uv[t[2]].x, -uv[t[2]].y)};
    const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const glm::dvec2 d1 = w[1] - w[0], d2 = w[2] - w[0];
    const double det = d1.x * d2.y - d2.x * d1.y;  // twice the signed UV area
    if (!(std::abs(det) > 0) || !std::isfinite(det)) continue;
    const glm::dvec3 tangent = (e1 * d2.y - e2 * d1.y) / det;
    const glm::dvec3 bitangent = (e2 * d1.x - e1 * d2.x) / det;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 n(mesh.normals[t[k]]);
      const glm::dvec3 projected = tangent - n * glm::dot(n, tangent);
      const double length = glm::length(projected);
      if (!(length > 1e-20) || !std::isfinite(length)) continue;
      const glm::dvec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const int sign = glm::dot(glm::cross(n, tangent), bitangent) < 0 ? -1 : 1;
      corner_sign[f][k] = sign;
      sum[t[k]][sign < 0] += (projected / length) * corner_angle(a, b);
    }
  }
  // Split the vertices both handednesses use: mirrored corners move to a copy.
  std::vector<std::uint32_t> mirrored_copy(vertices, 0xffffffffu);
  for (std::size_t v = 0; v < vertices; ++v) {
    if (glm::length(sum[v][0]) > 0 && glm::length(sum[v][1]) > 0) {
      mirrored_copy[v] = duplicate_vertex(mesh, static_cast<std::uint32_t>(v));
    }
  }
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.triangles[f][k];
      if (corner_sign[f][k] < 0 && mirrored_copy[v] != 0xffffffffu) mesh.triangles[f][k] = mirrored_copy[v];
    }
  }
  mesh.tangents.assign(mesh.positions.size(), glm::vec4(0.0f));
  auto frame = [&mesh](std::size_t v, const glm::dvec3& s, float handedness) {
    const glm::dvec3 n(mesh.normals[v]);
    // Re-orthogonalise: the angle-weighted sum of in-plane directions is in
    // the plane already, up to rounding; a sum that cancels out gets any.
    const glm::dvec3 in_plane = s - n * glm::dot(n, s);
    const double length = glm::length(in_plane);
    const glm::dvec3 t = length > 1e-12 ? in_plane / length : any_orthogonal(n);
    mesh.tangents[v] = glm::vec4(glm::vec3(t), handedness);
  };
  for (std::size_t v = 0; v < vertices; ++v) {
    const bool mirrored_only = !(glm::length(sum[v][0]) > 0) && glm::length(sum[v][1]) > 0;
    frame(v, sum[v][mirrored_only], mirrored_only ? -1.0f : 1.0f);
    if (mirrored_copy[v] != 0xffffffffu) frame(mirrored_copy[v], sum[v][1], -1.0f);
  }
}

}  // namespace valgus
