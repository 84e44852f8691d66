// OBJ+MTL and STL through assimp: materials, joined vertices, normals kept
// or dropped, and the errors for broken files.
#include "scene/mesh_file.h"
#include "scene/scene_test_util.h"

#include <valgus/scene_io.h>

#include <gtest/gtest.h>

#include "expect_vec.h"

#include <cstring>

namespace valgus {
namespace {

void expect_vec(const glm::vec3& got, const glm::vec3& want) { expect_near_vec(got, want, 1e-6f); }

// A quad (material "gold") and a triangle sharing its edge 2-3 (material
// "glow"), with UVs that differ on the shared corners: those corners stay
// two vertices each (7 in all), one per UV.
const char* kObj =
    "mtllib two.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 2 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\nvt 0.2 0.2\n"
    "usemtl gold\nf 1/1 2/2 3/3 4/4\n"
    "usemtl glow\nf 4/5 3/6 5/5\n";
const char* kMtl =
    "newmtl gold\nKa 0.1 0.2 0.3\nKd 0.8 0.6 0.2\nKs 0.5 0.4 0.3\nNs 64\nKe 0 0 0\n"
    "newmtl glow\nKa 0 0 0\nKd 0.1 0.1 0.1\nKs 0 0 0\nNs 8\nKe 1 0.5 0.25\n";

TEST(SceneAssimp, ObjWithMtlMaterials) {
  test::TempDir dir;
  dir.write("two.mtl", kMtl);
  const MeshFile f = read_mesh_file(dir.write("two.obj", kObj));
  ASSERT_EQ(f.mesh.triangles.size(), 3u);
  EXPECT_EQ(f.mesh.positions.size(), 7u);
  EXPECT_TRUE(f.mesh.normals.empty());  // no vn lines: computed later
  ASSERT_EQ(f.mesh.uv0.size(), 7u);
  EXPECT_TRUE(f.mesh.uv1.empty());
  EXPECT_TRUE(f.mesh.colors.empty());
  // vt 1 1 on the quad's corner (1, 1, 0): OBJ's v runs up, ours down.
  bool found = false;
  for (std::size_t i = 0; i < 7; ++i) {
    if (f.mesh.positions[i] == glm::vec3(1, 1, 0) && f.mesh.uv0[i] == glm::vec2(1, 0)) found = true;
  }
  EXPECT_TRUE(found);
  ASSERT_EQ(f.materials.size(), 2u);
  ASSERT_EQ(f.mesh.triangle_material.size(), 3u);
  const Material& gold = f.materials[f.mesh.triangle_material[0]];
  EXPECT_EQ(f.mesh.triangle_material[1], f.mesh.triangle_material[0]);  // both halves of the quad
  EXPECT_EQ(gold.name, "gold");
  expect_vec(gold.ambient, {0.1f, 0.2f, 0.3f});  // Ka
  expect_vec(gold.diffuse, {0.8f, 0.6f, 0.2f});  // Kd
  expect_vec(gold.specular, {0.5f, 0.4f, 0.3f});  // Ks
  EXPECT_FLOAT_EQ(gold.shininess, 64);           // Ns
  expect_vec(gold.emission, {0, 0, 0});          // Ke
  const Material& glow = f.materials[f.mesh.triangle_material[2]];
  EXPECT_EQ(glow.name, "glow");
  expect_vec(glow.emission, {1, 0.5f, 0.25f});
  EXPECT_FLOAT_EQ(glow.shininess, 8);
}

TEST(SceneAssimp, SceneUsesFileMaterialsUnlessTheObjectNamesOne) {
  test::TempDir dir;
  dir.write("two.mtl", kMtl);
  dir.write("two.obj", kObj);
  const Scene s = load_scene(dir.write("scene.json", R"({"materials": {"blue": {"diffuse": [0, 0, 1]}},
      "objects": [{"mesh": "two.obj"}, {"mesh": "two.obj", "translate": [2, 0, 0]},
                  {"mesh": "two.obj", "material": "blue"}]})"));
  // blue, then the file's two materials, appended once.
  ASSERT_EQ(s.materials.size(), 3u);
  EXPECT_EQ(s.materials[0].name, "blue");
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.objects[0].mesh, s.objects[1].mesh);
  const Mesh& with_file = s.meshes[s.objects[0].mesh];
  ASSERT_EQ(with_file.triangle_material.size(), 3u);
  EXPECT_EQ(s.materials[with_file.triangle_material[0]].name, "gold");
  EXPECT_EQ(s.materials[with_file.triangle_material[2]].name, "glow");
  const Mesh& plain = s.meshes[s.objects[2].mesh];
  EXPECT_TRUE(plain.triangle_material.empty());
  EXPECT_EQ(s.objects[2].material, 0u);
}

TEST(SceneAssimp, ObjWithoutMtlHasNoMaterials) {
  test::TempDir dir;
  const MeshFile f = read_mesh_file(dir.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_TRUE(f.materials.empty());
  EXPECT_TRUE(f.mesh.triangle_material.empty());
  const Scene s = load_scene(dir.write("scene.json", R"({"objects": [{"mesh": "t.obj"}]})"));
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "default");
}

TEST(SceneAssimp, ObjNormalsAreKept) {
  test::TempDir dir;
  // The face lies in z = 0 but its file normals point along +x: if they were
  // recomputed they would be +z.
  const MeshFile f = read_mesh_file(
      dir.write("n.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 2 0 0\nf 1//1 2//1 3//1\n"));
  ASSERT_EQ(f.mesh.normals.size(), 3u);
  for (const glm::vec3& n : f.mesh.normals) expect_vec(n, {1, 0, 0});
}

TEST(SceneAssimp, ObjZeroNormalMeansComputeThemAll) {
  test::TempDir dir;
  const MeshFile f = read_mesh_file(
      dir.write("z.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1 0 0\nvn 0 0 0\nf 1//1 2//2 3//1\n"));
  EXPECT_TRUE(f.mesh.normals.empty());
}

// Two facets of the unit square with deliberately wrong facet normals (+x):
// STL normals are per facet, so they are dropped, the 6 corners are joined
// to 4 and smooth normals are computed from the faces (+z).
const char* kStlAscii =
    "solid square\n"
    "facet normal 1 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n"
    "facet normal 1 0 0\nouter loop\nvertex 0 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\n"
    "endsolid square\n";

std::string stl_binary() {
  std::string s(80, '\0');
  const auto put = [&s](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  const std::uint32_t count = 2;
  put(&count, 4);
  const float facets[2][12] = {{1, 0, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0}, {1, 0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0}};
  for (const auto& f : facets) {
    put(f, sizeof f);
    s.append(2, '\0');  // attribute byte count
  }
  return s;
}

TEST(SceneAssimp, StlAsciiAndBinaryJoinCornersAndDropFacetNormals) {
  test::TempDir dir;
  for (const auto& [name, content] : {std::pair{"a.stl", std::string(kStlAscii)}, std::pair{"b.stl", stl_binary()}}) {
    const MeshFile f = read_mesh_file(dir.write(name, content));
    EXPECT_EQ(f.mesh.positions.size(), 4u) << name;
    ASSERT_EQ(f.mesh.triangles.size(), 2u) << name;
    EXPECT_TRUE(f.mesh.normals.empty()) << name;
    EXPECT_TRUE(f.materials.empty()) << name;
    const Scene s = load_scene(dir.write("scene.json", std::string(R"({"objects": [{"mesh": ")") + name + R"("}]})"));
    for (const glm::vec3& n : s.meshes[0].normals) expect_vec(n, {0, 0, 1});
  }
}

struct BadFile {
  const char* name;
  const char* file;
  std::string content;
  std::string fragment;
};

std::ostream& operator<<(std::ostream& os, const BadFile& b) { return os << b.name; }

class SceneAssimpErrors : public testing::TestWithParam<BadFile> {};

TEST_P(SceneAssimpErrors, OneLineNamingTheFile) {
  test::TempDir dir;
  const std::string path = dir.write(GetParam().file, GetParam().content);
  test::error_of([&] { read_mesh_file(path); }, {path + ": ", GetParam().fragment});
}

const BadFile kBadFiles[] = {
    {"ObjIndexOutOfRange", "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "index out of range"},
    {"ObjNegativeIndexOutOfRange", "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -7\n", "index out of range"},
    {"ObjNoFaces", "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "contains no triangles"},
    {"ObjOnlyLines", "a.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n", "contains no triangles"},
    {"ObjEmpty", "a.obj", "", "cannot import"},
    {"ObjGarbage", "a.obj", std::string("\x01\x02\xff\xfe garbage \x7f\n", 16), "contains no triangles"},
    {"StlGarbage", "a.stl", "this is not an stl file at all", "cannot import"},
    {"StlTruncatedAscii", "a.stl", std::string(kStlAscii).substr(0, 60), "cannot import"},
    {"StlTruncatedBinary", "a.stl", stl_binary().substr(0, 120), "cannot import"},
    {"UnknownFormat", "a.xyz123", "hello", "cannot import"},
};

INSTANTIATE_TEST_SUITE_P(Scene, SceneAssimpErrors, testing::ValuesIn(kBadFiles),
                         [](const testing::TestParamInfo<BadFile>& info) { return std::string(info.param.name); });

TEST(SceneAssimpFiles, MissingFile) {
  test::TempDir dir;
  const std::string path = dir.path("none.obj");
  test::error_of([&] { read_mesh_file(path); }, {path + ": no such file"});
}

TEST(SceneAssimpFiles, UnreadableFile) {
  test::TempDir dir;
  const std::string path = dir.write("locked.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  std::filesystem::permissions(path, std::filesystem::perms::none);
  if (std::ifstream(path).good()) GTEST_SKIP() << "running as a user who reads any file (root)";
  test::error_of([&] { read_mesh_file(path); }, {path + ": cannot be read: Permission denied"});
}

}  // namespace
}  // namespace valgus
