// OBJ smoothing groups (`s`): read by our pre-scan (assimp 5.2 drops them)
// and honoured by the computed normals; file normals still win. Expected
// normals are the cube's face normals and their hand-made sums.
#include "scene/mesh_file.h"
#include "scene/scene_test_util.h"

#include <valgus/scene_io.h>

#include <gtest/gtest.h>

#include "expect_vec.h"

#include <cmath>
#include <set>
#include <string>
#include <tuple>

namespace valgus {
namespace {

// The cube [-1, 1]^3: vertex 7 is (1, 1, 1), vertex 1 is (-1, -1, -1).
const char* kCubeVertices =
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n";

// Six counter-clockwise quads.
std::string quad_cube(const std::string& smoothing) {
  return std::string(kCubeVertices) + smoothing +
         "f 2 3 7 6\nf 1 5 8 4\nf 4 8 7 3\nf 1 2 6 5\nf 5 6 7 8\nf 1 4 3 2\n";
}

glm::vec3 face_normal(const Mesh& m, const glm::uvec3& t) {
  return glm::normalize(glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
}

// The normal at the corner of triangle `t` that sits at `p`.
glm::vec3 normal_at(const Mesh& m, const glm::uvec3& t, const glm::vec3& p) {
  for (int k = 0; k < 3; ++k)
    if (m.positions[t[k]] == p) return m.normals[t[k]];
  ADD_FAILURE() << "no such corner";
  return glm::vec3(0);
}

TEST(SceneObjSmoothing, OffGivesFaceNormalsWhateverTheCreaseAngle) {
  test::TempDir dir;
  LoadOptions smooth;
  smooth.crease_deg = 180;  // without the groups this would be the smooth blob
  const Scene s = load_model_scene(dir.write("cube.obj", quad_cube("s off\n")), smooth);
  const Mesh& m = s.meshes.at(0);
  ASSERT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.positions.size(), 24u);  // 8 corners x 3 faces each
  std::set<std::tuple<float, float, float>> distinct;
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 n = face_normal(m, t);
    // One of the six axis directions...
    EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f, 1e-6f);
    for (int k = 0; k < 3; ++k) {
      expect_near_vec(m.normals[t[k]], n, 1e-6f);  // ...at every corner of the face
      const glm::vec3& c = m.normals[t[k]];
      distinct.insert({m.positions[t[k]].x * 10 + c.x, m.positions[t[k]].y * 10 + c.y, m.positions[t[k]].z * 10 + c.z});
    }
  }
  EXPECT_EQ(distinct.size(), 24u);  // 24 (position, normal) pairs
}

TEST(SceneObjSmoothing, NormalsAreAveragedWithinEachGroupOnly) {
  // +x, +y, +z in group 1 and -x, -y, -z in group 2, as triangles whose
  // diagonals meet at (1, 1, 1) for the + faces and at (-1, -1, -1) for the
  // - faces. The default 40-degree crease angle would keep all 90-degree
  // edges hard; the groups smooth them.
  const std::string obj = std::string(kCubeVertices) +
                          "s 1\nf 7 6 2\nf 7 2 3\nf 7 3 4\nf 7 4 8\nf 7 8 5\nf 7 5 6\n"
                          "s 2\nf 1 5 8\nf 1 8 4\nf 1 2 6\nf 1 6 5\nf 1 4 3\nf 1 3 2\n";
  test::TempDir dir;
  const Scene s = load_model_scene(dir.write("cube.obj", obj));
  const Mesh& m = s.meshes.at(0);
  ASSERT_EQ(m.triangles.size(), 12u);
  const float r3 = 1 / std::sqrt(3.0f), r2 = 1 / std::sqrt(2.0f);
  const glm::vec3 v7(1, 1, 1), v1(-1, -1, -1), v2(1, -1, -1);
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 n = face_normal(m, t);
    const bool plus = n.x + n.y + n.z > 0;
    // Corner (1, 1, 1): six triangles of group 1, two per face.
    if (plus) expect_near_vec(normal_at(m, t, v7), glm::vec3(r3), 1e-6f);
    else expect_near_vec(normal_at(m, t, v1), glm::vec3(-r3), 1e-6f);
    // Corner (1, -1, -1): +x alone in group 1; -y and -z (one triangle
    // each there) in group 2.
    for (int k = 0; k < 3; ++k) {
      if (m.positions[t[k]] != v2) continue;
      if (plus) expect_near_vec(m.normals[t[k]], glm::vec3(1, 0, 0), 1e-6f);
      else expect_near_vec(m.normals[t[k]], glm::vec3(0, -r2, -r2), 1e-6f);
    }
  }
}

TEST(SceneObjSmoothing, FileNormalsWin) {
  std::string obj = std::string(kCubeVertices) + "vn 0 0 1\ns 1\n";
  for (const char* f : {"f 2//1 3//1 7//1 6//1\n", "f 1//1 5//1 8//1 4//1\n"}) obj += f;
  test::TempDir dir;
  const MeshFile f = read_mesh_file(dir.write("vn.obj", obj));
  EXPECT_TRUE(f.smoothing_groups.empty());
  ASSERT_FALSE(f.mesh.normals.empty());
  for (const glm::vec3& n : f.mesh.normals) expect_near_vec(n, glm::vec3(0, 0, 1), 1e-6f);
}

TEST(SceneObjSmoothing, OneGroupPerTriangleInFileOrderAcrossMaterialsAndObjects) {
  // Objects, material runs and polygons of 3, 4 and 5 corners: assimp's
  // triangles are the file's faces in file order.
  test::TempDir dir;
  dir.write("m.mtl", "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 1 0\n");
  const std::string obj = std::string("mtllib m.mtl\n") + kCubeVertices +
                          "o first\nusemtl a\ns 3\nf 2 3 7 6\ns off\nf 1 5 8\n"
                          "usemtl b\ns 5\nf 4 8 7 3\n"
                          "o second\ns 0\nf 1 2 6 5\nusemtl a\ns 7\nf 5 6 7 8\n";
  const MeshFile f = read_mesh_file(dir.write("groups.obj", obj));
  ASSERT_EQ(f.mesh.triangles.size(), 9u);
  const std::vector<std::uint32_t> want = {3, 3, 0, 5, 5, 0, 0, 7, 7};
  EXPECT_EQ(f.smoothing_groups, want);
}

TEST(SceneObjSmoothing, AnObjectNamedAgainKeepsFileOrder) {
  // assimp 5.2 starts a new object at the second "o a" rather than adding
  // to the first one, so the faces stay in file order and match.
  test::TempDir dir;
  const std::string obj = std::string(kCubeVertices) +
                          "o a\ns 1\nf 2 3 7 6\no b\ns off\nf 1 5 8 4\no a\ns 2\nf 4 8 7 3\n";
  const MeshFile f = read_mesh_file(dir.write("again.obj", obj));
  const std::vector<std::uint32_t> want = {1, 1, 0, 0, 2, 2};
  EXPECT_EQ(f.smoothing_groups, want);
}

TEST(SceneObjSmoothing, NoStatementNoGroups) {
  test::TempDir dir;
  const MeshFile f = read_mesh_file(dir.write("plain.obj", quad_cube("")));
  EXPECT_TRUE(f.smoothing_groups.empty());
}

}  // namespace
}  // namespace valgus
