// Tangent frames of quads with UV mappings chosen by hand: the tangent is the
// surface direction of +u and the handedness says whether the mapping is
// mirrored (glTF's v runs down the image, so u = x, v = 1 - y on a quad
// facing +z is the ordinary, right-handed mapping).
#include <valgus/mesh.h>

#include <gtest/gtest.h>

#include <cmath>

namespace valgus {
namespace {

// The unit square in the z = 0 plane facing +z, two counter-clockwise triangles.
Mesh unit_quad(std::vector<glm::vec2> uv) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.normals.assign(4, glm::vec3(0, 0, 1));
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.uv0 = std::move(uv);
  return m;
}

void expect_tangent(const glm::vec4& t, glm::vec3 want, float w) {
  EXPECT_NEAR(t.x, want.x, 1e-6f);
  EXPECT_NEAR(t.y, want.y, 1e-6f);
  EXPECT_NEAR(t.z, want.z, 1e-6f);
  EXPECT_EQ(t.w, w);
}

TEST(GeometryVertexTangents, OrdinaryMappingIsRightHanded) {
  // u = x, v = 1 - y: the image upright on the quad.
  Mesh m = unit_quad({{0, 1}, {1, 1}, {1, 0}, {0, 0}});
  compute_vertex_tangents(m);
  ASSERT_EQ(m.tangents.size(), 4u);
  for (const glm::vec4& t : m.tangents) expect_tangent(t, {1, 0, 0}, 1.0f);
  // The bitangent w * (n x t) = +y points to the image's top (v = 0).
}

TEST(GeometryVertexTangents, MirroredMappingIsLeftHanded) {
  // u = 1 - x, v = 1 - y: the image flipped left to right.
  Mesh m = unit_quad({{1, 1}, {0, 1}, {0, 0}, {1, 0}});
  compute_vertex_tangents(m);
  for (const glm::vec4& t : m.tangents) expect_tangent(t, {-1, 0, 0}, -1.0f);
  // Bitangent w * (n x t) = -1 * (z x -x) = +y: still towards the image's top.
}

TEST(GeometryVertexTangents, RotatedAndScaledMapping) {
  // u = 2y, v = 3x: u runs up the quad; a swap of axes and a flip of v make
  // two reflections, so the mapping is right-handed again. The UV scale does
  // not change the unit tangent.
  Mesh m = unit_quad({{0, 0}, {0, 3}, {2, 3}, {2, 0}});
  compute_vertex_tangents(m);
  for (const glm::vec4& t : m.tangents) expect_tangent(t, {0, 1, 0}, 1.0f);
}

TEST(GeometryVertexTangents, TangentIsOrthogonalToATiltedNormal) {
  Mesh m = unit_quad({{0, 1}, {1, 1}, {1, 0}, {0, 0}});
  const glm::vec3 n = glm::normalize(glm::vec3(1, 0, 1));
  m.normals.assign(4, n);
  compute_vertex_tangents(m);
  // Gram-Schmidt of +x against n = (1, 0, 1)/sqrt2: (1, 0, -1)/sqrt2.
  for (const glm::vec4& t : m.tangents) expect_tangent(t, glm::normalize(glm::vec3(1, 0, -1)), 1.0f);
}

TEST(GeometryVertexTangents, VerticesSharedAcrossAMirrorSeamAreSplit) {
  // Two quads side by side sharing the edge x = 1; the right one mirrors
  // the left one's UVs (u = 2 - x), as a symmetric model's seam does.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  m.normals.assign(6, glm::vec3(0, 0, 1));
  m.uv0 = {{0, 1}, {1, 1}, {0, 1}, {0, 0}, {1, 0}, {0, 0}};
  m.colors.assign(6, glm::vec4(0.5f));
  m.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  compute_vertex_tangents(m);
  // Vertices 1 and 4 carry both handednesses: each gains a mirrored copy.
  ASSERT_EQ(m.positions.size(), 8u);
  EXPECT_EQ(m.normals.size(), 8u);
  EXPECT_EQ(m.uv0.size(), 8u);
  EXPECT_EQ(m.colors.size(), 8u);
  ASSERT_EQ(m.tangents.size(), 8u);
  for (int k = 0; k < 3; ++k) {
    expect_tangent(m.tangents[m.triangles[0][k]], {1, 0, 0}, 1.0f);
    expect_tangent(m.tangents[m.triangles[2][k]], {-1, 0, 0}, -1.0f);
  }
  EXPECT_EQ(m.positions[m.triangles[2][0]], glm::vec3(1, 0, 0));  // the copy of vertex 1
  EXPECT_NE(m.triangles[2][0], 1u);
}

TEST(GeometryVertexTangents, DegenerateUvsGetSomeOrthogonalTangent) {
  Mesh m = unit_quad({{0.5f, 0.5f}, {0.5f, 0.5f}, {0.5f, 0.5f}, {0.5f, 0.5f}});
  compute_vertex_tangents(m);
  for (const glm::vec4& t : m.tangents) {
    EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(glm::vec3(t), glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
    EXPECT_EQ(t.w, 1.0f);
  }
  // No UVs: nothing to do.
  Mesh bare = unit_quad({});
  compute_vertex_tangents(bare);
  EXPECT_TRUE(bare.tangents.empty());
}

}  // namespace
}  // namespace valgus
