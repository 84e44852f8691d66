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
  // Optional per-vertex attributes: each is either empty (the mesh has none)
  // or holds exactly one entry per position.
  // Texture coordinates of sets 0 and 1 (glTF TEXCOORD_0/_1, OBJ `vt`), in
  // glTF's convention: (0, 0) is the first texel of the image's first (top)
  // row, u grows to the right, v downwards.
  std::vector<glm::vec2> uv0, uv1;
  // Tangent frame for normal maps: xyz = unit tangent t along +u, orthogonal
  // to the normal; w = handedness ±1, so that the bitangent is
  // b = w * cross(n, t) (glTF TANGENT, MikkTSpace). Filled from the file or
  // by compute_vertex_tangents from uv0.
  std::vector<glm::vec4> tangents;
  // Linear RGBA vertex colours (glTF COLOR_0, PLY red/green/blue/alpha),
  // multiplied into the base colour; alpha is 1 where the file gives none.
  std::vector<glm::vec4> colors;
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

// Fills mesh.normals with a crease angle (src/geometry/crease_normals.cpp):
// at each corner, the weighted sum of the normals of the faces around its
// position that are within `crease_deg` of the corner's own face. Vertices
// whose corners get different normals are split (every per-vertex array is
// extended alike, triangles remapped), so edges sharper than the crease
// angle stay hard. 180 gives compute_vertex_normals' smooth normals, 0 flat
// faces. Degenerate faces add nothing; their corners take the smooth normal.
// `smoothing_groups` (one per triangle, OBJ `s`), when given, replace the
// angle: a corner sums the faces of its own group around its position, and a
// face of group 0 keeps its face normal.
void compute_crease_normals(Mesh& mesh, NormalWeighting weighting, double crease_deg,
                            const std::vector<std::uint32_t>& smoothing_groups = {});

// Fills mesh.tangents from the normals and the UV set `texcoord` (0 or 1) by
// MikkTSpace's rules (src/geometry/vertex_tangents.cpp): per-face tangents
// from the UV derivatives, projected on each vertex's tangent plane,
// angle-weighted, handedness from the bitangent. Vertices used by faces of
// both handednesses (mirrored UVs) are split, so the mesh may gain vertices
// (every per-vertex array is extended alike; triangles are remapped).
// Vertices no face with proper UVs touches get a unit tangent orthogonal to
// their normal and w = +1. Does nothing when the normals or that UV set are
// missing. The tangents are in the mesh's space: a transform M carries xyz by
// M (renormalised) and multiplies w by sign(det M).
void compute_vertex_tangents(Mesh& mesh, std::uint32_t texcoord = 0);

// Fills mesh.edges: every edge of the triangles once, with its faces. An edge
// shared by more than two triangles (non-manifold) is kept as a boundary of
// each of them, so that it is always drawn; degenerate triangles (two equal
// corners) have no edges.
void compute_edge_adjacency(Mesh& mesh);
std::vector<MeshEdge> edge_adjacency(const Mesh& mesh);  // the same, returned

}  // namespace valgus
