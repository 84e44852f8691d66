#pragma once
// An indexed triangle mesh as the renderer consumes it: structure of arrays,
// counter-clockwise front faces, object space.
#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace valgus {

// How vertex normals are built when a mesh file carries none.
enum class NormalWeighting {
  unit,   // n = normalize(sum of unit face normals): the lecture's formula (default)
  area,   // faces weighted by their area
  angle,  // faces weighted by the corner angle at the vertex
};

// An edge of the mesh with the one or two triangles that share it. Edges
// are keyed by position, not by vertex index, so corners split by a file
// format (a cube with per-face normals) still join their faces.
struct MeshEdge {
  static constexpr std::uint32_t kNoFace = ~0u;
  std::uint32_t v[2];     // vertex indices (of the first triangle that has the edge)
  std::uint32_t face[2];  // face[1] == kNoFace: a boundary edge
  bool boundary() const { return face[1] == kNoFace; }
};

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // one per position, unit length
  std::vector<glm::uvec3> triangles;
  // Index into the scene's materials for each triangle, or empty when the
  // whole mesh uses its object's material.
  std::vector<std::uint32_t> triangle_material;
  // Edge adjacency for outlines, filled once by compute_edge_adjacency (empty
  // until then).
  std::vector<MeshEdge> edges;
};

// Fills mesh.normals from the faces. Degenerate faces (zero area) contribute
// nothing; a vertex touched only by degenerate faces gets (0, 0, 1).
void compute_vertex_normals(Mesh& mesh, NormalWeighting weighting);

// Fills mesh.edges: every edge of the triangles once, with its faces. An edge
// shared by more than two triangles (non-manifold) is kept as a boundary of
// each of them, so that it is always drawn; degenerate triangles (two equal
// corners) have no edges.
void compute_edge_adjacency(Mesh& mesh);

}  // namespace valgus
