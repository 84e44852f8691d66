// parse_scene: every key of the scene file, with the values it must produce.
#include "scene/scene_test_util.h"

#include <valgus/scene_io.h>

#include <gtest/gtest.h>

#include "expect_vec.h"

#include <cmath>

namespace valgus {
namespace {

void expect_vec(const glm::vec3& got, const glm::vec3& want, float tol = 1e-6f) {
  expect_near_vec(got, want, tol);
}

// One triangle as an ASCII PLY file, for scenes that name a mesh file.
const char* kTrianglePly =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

// The example scene of issue 2, word for word.
const char* kIssueScene = R"({
  "image":   {"width": 640, "height": 480, "background": [0, 0, 0]},
  "camera":  {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 45, "near": 0.1, "far": 100},
  "ambient": [0.2, 0.2, 0.2],
  "shading": "gouraud",
  "lights": [
    {"type": "directional", "direction": [0, -1, -1], "color": [1, 1, 1]},
    {"type": "point", "position": [1, 2, 3], "color": [1, 1, 1], "attenuation": [1, 0.1, 0.01]},
    {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "color": [1, 1, 1],
     "exponent": 20, "cutoff": 40, "attenuation": [1, 0, 0]}
  ],
  "materials": {
    "red": {"model": "phong", "ambient": [1, 0, 0], "diffuse": [0.8, 0, 0],
            "specular": [0.5, 0.5, 0.5], "shininess": 32, "emission": [0, 0, 0]}
  },
  "objects": [
    {"mesh": "bunny.ply", "material": "red", "shading": "phong",
     "translate": [0, 0, 0], "rotate": [0, 30, 0], "scale": 1}
  ]
})";

TEST(SceneParser, IssueExampleScene) {
  test::TempDir dir;
  dir.write("bunny.ply", kTrianglePly);
  const Scene s = load_scene(dir.write("scene.json", kIssueScene));

  EXPECT_EQ(s.width, 640);
  EXPECT_EQ(s.height, 480);
  expect_vec(s.background, {0, 0, 0});
  expect_vec(s.camera.eye, {0, 0, 3});
  expect_vec(s.camera.target, {0, 0, 0});
  expect_vec(s.camera.up, {0, 1, 0});
  EXPECT_FLOAT_EQ(s.camera.fov_y_deg, 45);
  EXPECT_FLOAT_EQ(s.camera.near, 0.1f);
  EXPECT_FLOAT_EQ(s.camera.far, 100);
  expect_vec(s.ambient, {0.2f, 0.2f, 0.2f});

  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].type, LightType::directional);
  expect_vec(s.lights[0].direction, glm::vec3(0, -1, -1) / std::sqrt(2.0f));  // stored unit length
  expect_vec(s.lights[0].color, {1, 1, 1});
  EXPECT_EQ(s.lights[1].type, LightType::point);
  expect_vec(s.lights[1].position, {1, 2, 3});
  expect_vec(s.lights[1].attenuation, {1, 0.1f, 0.01f});
  EXPECT_EQ(s.lights[2].type, LightType::spot);
  expect_vec(s.lights[2].position, {0, 3, 0});
  expect_vec(s.lights[2].direction, {0, -1, 0});
  EXPECT_FLOAT_EQ(s.lights[2].exponent, 20);
  EXPECT_FLOAT_EQ(s.lights[2].cutoff_deg, 40);
  expect_vec(s.lights[2].attenuation, {1, 0, 0});

  ASSERT_EQ(s.materials.size(), 1u);
  const Material& red = s.materials[0];
  EXPECT_EQ(red.name, "red");
  EXPECT_EQ(red.model, ReflectionModel::phong);
  expect_vec(red.ambient, {1, 0, 0});
  expect_vec(red.diffuse, {0.8f, 0, 0});
  expect_vec(red.specular, {0.5f, 0.5f, 0.5f});
  EXPECT_FLOAT_EQ(red.shininess, 32);
  expect_vec(red.emission, {0, 0, 0});
  EXPECT_FALSE(red.double_sided);

  ASSERT_EQ(s.objects.size(), 1u);
  ASSERT_EQ(s.meshes.size(), 1u);
  const Object& o = s.objects[0];
  EXPECT_EQ(o.mesh, 0u);
  EXPECT_EQ(o.material, 0u);
  EXPECT_EQ(o.shading, ShadingMode::phong);  // the object's shading overrides the scene's
  // M = Ry(30 deg), built by hand: columns (c, 0, -s), (0, 1, 0), (s, 0, c).
  const float c = std::cos(glm::radians(30.0f)), sn = std::sin(glm::radians(30.0f));
  const glm::mat4 want(glm::vec4(c, 0, -sn, 0), glm::vec4(0, 1, 0, 0), glm::vec4(sn, 0, c, 0), glm::vec4(0, 0, 0, 1));
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) EXPECT_NEAR(o.model[col][row], want[col][row], 1e-6f);
  }
  const Mesh& m = s.meshes[0];
  ASSERT_EQ(m.positions.size(), 3u);
  expect_vec(m.positions[1], {1, 0, 0});
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
  ASSERT_EQ(m.normals.size(), 3u);  // computed: the PLY has none
  expect_vec(m.normals[2], {0, 0, 1});
  EXPECT_TRUE(m.triangle_material.empty());
}

TEST(SceneParser, EmptySceneGetsTheDocumentedDefaults) {
  const Scene s = parse_scene("{}", "empty.json");
  EXPECT_EQ(s.width, 640);
  EXPECT_EQ(s.height, 480);
  expect_vec(s.background, {0, 0, 0});
  expect_vec(s.camera.eye, {0, 0, 3});
  expect_vec(s.camera.target, {0, 0, 0});
  expect_vec(s.camera.up, {0, 1, 0});
  EXPECT_FLOAT_EQ(s.camera.fov_y_deg, 45);
  EXPECT_FLOAT_EQ(s.camera.near, 0.1f);
  EXPECT_FLOAT_EQ(s.camera.far, 100);
  expect_vec(s.ambient, {0, 0, 0});
  EXPECT_TRUE(s.lights.empty());
  EXPECT_TRUE(s.materials.empty());
  EXPECT_TRUE(s.objects.empty());
}

// A triangle in z = 0, counter-clockwise from +z.
const char* kInlineTriangle = R"({"positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1,2]]})";

TEST(SceneParser, LightDefaults) {
  const Scene s = parse_scene(R"({"lights": [
      {"type": "directional", "direction": [0, 0, -5]},
      {"type": "point", "position": [1, 1, 1]},
      {"type": "spot", "position": [0, 0, 0], "direction": [3, 0, 4]}]})", "s.json");
  ASSERT_EQ(s.lights.size(), 3u);
  for (const Light& l : s.lights) expect_vec(l.color, {1, 1, 1});
  expect_vec(s.lights[0].direction, {0, 0, -1});
  expect_vec(s.lights[1].attenuation, {1, 0, 0});
  expect_vec(s.lights[2].direction, {0.6f, 0, 0.8f});
  expect_vec(s.lights[2].attenuation, {1, 0, 0});
  EXPECT_FLOAT_EQ(s.lights[2].exponent, 0);
  EXPECT_FLOAT_EQ(s.lights[2].cutoff_deg, 90);
}

TEST(SceneParser, MaterialDefaultsAndEveryKey) {
  const Scene s = parse_scene(R"({"materials": {
      "plain": {},
      "shiny": {"model": "blinn-phong", "ambient": [0.1, 0.2, 0.3], "diffuse": [0.4, 0.5, 0.6],
                "specular": [0.7, 0.8, 0.9], "shininess": 0, "emission": [2, 0, 1], "double_sided": true}}})",
                              "s.json");
  ASSERT_EQ(s.materials.size(), 2u);  // in file order
  const Material& plain = s.materials[0];
  EXPECT_EQ(plain.name, "plain");
  EXPECT_EQ(plain.model, ReflectionModel::phong);
  expect_vec(plain.ambient, {1, 1, 1});
  expect_vec(plain.diffuse, {0.8f, 0.8f, 0.8f});
  expect_vec(plain.specular, {0, 0, 0});
  EXPECT_FLOAT_EQ(plain.shininess, 32);
  expect_vec(plain.emission, {0, 0, 0});
  EXPECT_FALSE(plain.double_sided);
  const Material& shiny = s.materials[1];
  EXPECT_EQ(shiny.name, "shiny");
  EXPECT_EQ(shiny.model, ReflectionModel::blinn_phong);
  expect_vec(shiny.ambient, {0.1f, 0.2f, 0.3f});
  expect_vec(shiny.diffuse, {0.4f, 0.5f, 0.6f});
  expect_vec(shiny.specular, {0.7f, 0.8f, 0.9f});
  EXPECT_FLOAT_EQ(shiny.shininess, 0);
  expect_vec(shiny.emission, {2, 0, 1});
  EXPECT_TRUE(shiny.double_sided);
}

TEST(SceneParser, ObjectDefaultsAndSceneShading) {
  const std::string text = std::string(R"({"shading": "flat", "objects": [
      {"mesh": )") + kInlineTriangle + R"(},
      {"mesh": )" + kInlineTriangle + R"(, "shading": "gouraud"}]})";
  const Scene s = parse_scene(text, "s.json");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].shading, ShadingMode::flat);  // the scene's
  EXPECT_EQ(s.objects[1].shading, ShadingMode::gouraud);
  EXPECT_EQ(s.objects[0].model, glm::mat4(1.0f));
  // No material anywhere: one default material, shared.
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "default");
  expect_vec(s.materials[0].diffuse, {0.8f, 0.8f, 0.8f});
  EXPECT_EQ(s.objects[0].material, 0u);
  EXPECT_EQ(s.objects[1].material, 0u);
  EXPECT_EQ(s.meshes.size(), 2u);  // inline meshes are never shared
}

TEST(SceneParser, DefaultShadingIsGouraud) {
  const Scene s = parse_scene(std::string(R"({"objects": [{"mesh": )") + kInlineTriangle + "}]}", "s.json");
  EXPECT_EQ(s.objects[0].shading, ShadingMode::gouraud);
}

TEST(SceneParser, ShadingModesByName) {
  for (const auto& [name, mode] : {std::pair{"flat", ShadingMode::flat}, std::pair{"gouraud", ShadingMode::gouraud},
                                   std::pair{"phong", ShadingMode::phong}}) {
    const Scene s = parse_scene(std::string(R"({"shading": ")") + name + R"(", "objects": [{"mesh": )" +
                                    kInlineTriangle + "}]}",
                                "s.json");
    EXPECT_EQ(s.objects[0].shading, mode) << name;
  }
}

TEST(SceneParser, ScaleAsVectorAndTranslate) {
  const Scene s = parse_scene(std::string(R"({"objects": [{"mesh": )") + kInlineTriangle +
                                  R"(, "translate": [4, 5, 6], "scale": [1, 2, -3]}]})",
                              "s.json");
  const glm::mat4 want(glm::vec4(1, 0, 0, 0), glm::vec4(0, 2, 0, 0), glm::vec4(0, 0, -3, 0), glm::vec4(4, 5, 6, 1));
  EXPECT_EQ(s.objects[0].model, want);
}

// A mirrored object (det M < 0) would turn counter-clockwise faces
// clockwise; its triangles are wound the other way instead, normals kept.
TEST(SceneParser, NegativeScaleFlipsWinding) {
  const Scene s = parse_scene(std::string(R"({"objects": [{"mesh": )") + kInlineTriangle + R"(},
      {"mesh": )" + kInlineTriangle + R"(, "scale": [-1, 1, 1]},
      {"mesh": )" + kInlineTriangle + R"(, "scale": [-1, -1, 1], "rotate": [0, 0, 90]}]})", "s.json");
  EXPECT_EQ(s.meshes[s.objects[0].mesh].triangles[0], glm::uvec3(0, 1, 2));
  const Mesh& mirrored = s.meshes[s.objects[1].mesh];
  EXPECT_EQ(mirrored.triangles[0], glm::uvec3(0, 2, 1));
  for (const glm::vec3& n : mirrored.normals) expect_vec(n, {0, 0, 1});  // from the file's winding
  // In the world, (0,0,0), (0,1,0), (-1,0,0) is counter-clockwise from +z,
  // and the inverse transpose of diag(-1, 1, 1) keeps +z: they agree.
  EXPECT_EQ(s.meshes[s.objects[2].mesh].triangles[0], glm::uvec3(0, 1, 2));  // two mirrors: none
}

TEST(SceneParser, MirroredFileMeshIsItsOwnMesh) {
  test::TempDir dir;
  dir.write("tri.ply", kTrianglePly);
  const Scene s = load_scene(dir.write("scene.json", R"({"objects": [
      {"mesh": "tri.ply"}, {"mesh": "tri.ply", "scale": [1, 1, -2]}, {"mesh": "tri.ply", "scale": -1}]})"));
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.objects[1].mesh, s.objects[2].mesh);
  EXPECT_EQ(s.meshes[s.objects[1].mesh].triangles[0], glm::uvec3(0, 2, 1));
}

TEST(SceneParser, UniformScaleNumber) {
  const Scene s = parse_scene(std::string(R"({"objects": [{"mesh": )") + kInlineTriangle + R"(, "scale": 0.5}]})",
                              "s.json");
  EXPECT_EQ(s.objects[0].model, glm::mat4(glm::vec4(0.5f, 0, 0, 0), glm::vec4(0, 0.5f, 0, 0),
                                          glm::vec4(0, 0, 0.5f, 0), glm::vec4(0, 0, 0, 1)));
}

TEST(SceneParser, InlineMeshNormalsAreKeptAndNormalised) {
  const Scene s = parse_scene(R"({"objects": [{"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]],
      "triangles": [[0,1,2]], "normals": [[0,0,2],[3,0,4],[0,-1,0]]}}]})", "s.json");
  const Mesh& m = s.meshes[0];
  expect_vec(m.normals[0], {0, 0, 1});
  expect_vec(m.normals[1], {0.6f, 0, 0.8f});
  expect_vec(m.normals[2], {0, -1, 0});
}

// The two faces of GeometryVertexNormals meeting at vertex 0, for which the
// three weightings give (-1,0,1)/sqrt 2, (-1,0,3)/sqrt 10 and (-1,0,2)/sqrt 5.
const char* kTwoFaces =
    R"({"positions": [[0,0,0],[3,0,0],[0,1,0],[0,0,1],[0,1,1]], "triangles": [[0,1,2],[0,3,4]]})";

TEST(SceneParser, NormalsWeightingPerSceneAndObject) {
  // crease 180: smooth across the faces' 90° edge, so the weighting shows.
  const std::string text = std::string(R"({"normals": "area", "objects": [
      {"crease": 180, "mesh": )") + kTwoFaces + R"(},
      {"crease": 180, "mesh": )" + kTwoFaces + R"(, "normals": "angle"},
      {"crease": 180, "mesh": )" + kTwoFaces + R"(, "normals": "unit"}]})";
  const Scene s = parse_scene(text, "s.json");
  ASSERT_EQ(s.meshes.size(), 3u);
  expect_vec(s.meshes[s.objects[0].mesh].normals[0], glm::vec3(-1, 0, 3) / std::sqrt(10.0f));
  expect_vec(s.meshes[s.objects[1].mesh].normals[0], glm::vec3(-1, 0, 2) / std::sqrt(5.0f));
  expect_vec(s.meshes[s.objects[2].mesh].normals[0], glm::vec3(-1, 0, 1) / std::sqrt(2.0f));
}

TEST(SceneParser, DefaultWeightingIsUnit) {
  const Scene s =
      parse_scene(std::string(R"({"objects": [{"crease": 180, "mesh": )") + kTwoFaces + "}]}", "s.json");
  expect_vec(s.meshes[0].normals[0], glm::vec3(-1, 0, 1) / std::sqrt(2.0f));
}

// The two faces meet at 90°: sharper than the default crease of 40°, so the
// shared vertices are split and each face keeps its own normal, (-1, 0, 0)
// and (0, 0, 1); "crease" per object changes that, and is checked.
TEST(SceneParser, CreaseAngleKeepsSharpEdgesHard) {
  const Scene s = parse_scene(std::string(R"({"objects": [{"mesh": )") + kTwoFaces + "}]}", "s.json");
  const Mesh& m = s.meshes[0];
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 face = glm::normalize(glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
    for (int k = 0; k < 3; ++k) expect_vec(m.normals[t[k]], face);
  }
  EXPECT_EQ(m.positions.size(), 6u);  // the corner both faces share was split
  LoadOptions smooth;
  smooth.crease_deg = 180;
  const Scene t = parse_scene(std::string(R"({"objects": [{"mesh": )") + kTwoFaces + "}]}", "s.json", smooth);
  expect_vec(t.meshes[0].normals[0], glm::vec3(-1, 0, 1) / std::sqrt(2.0f));
  for (const char* bad : {"-1", "181", "\"sharp\""})
    EXPECT_THROW(parse_scene(std::string(R"({"objects": [{"crease": )") + bad + R"(, "mesh": )" + kTwoFaces + "}]}",
                             "s.json"),
                 Error)
        << bad;
}

TEST(SceneParser, SameMeshFileIsLoadedOnce) {
  test::TempDir dir;
  dir.write("meshes/tri.ply", kTrianglePly);
  const Scene s = load_scene(dir.write("scene.json", R"({"objects": [
      {"mesh": "meshes/tri.ply"},
      {"mesh": "./meshes/../meshes/tri.ply", "translate": [1, 0, 0]},
      {"mesh": "meshes/tri.ply", "normals": "area"}]})"));
  ASSERT_EQ(s.objects.size(), 3u);
  // The first two build the same mesh; another weighting builds another.
  EXPECT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.objects[0].mesh, s.objects[1].mesh);
  EXPECT_NE(s.objects[0].mesh, s.objects[2].mesh);
}

TEST(SceneParser, MeshPathsAreRelativeToTheSceneFile) {
  test::TempDir dir;
  dir.write("a/b/tri.ply", kTrianglePly);
  const Scene s = load_scene(dir.write("a/scene.json", R"({"objects": [{"mesh": "b/tri.ply"}]})"));
  EXPECT_EQ(s.meshes.size(), 1u);
}

TEST(SceneParser, MaterialNamesWithSpaces) {
  const Scene s = parse_scene(std::string(R"({"materials": {"red metal": {"diffuse": [1, 0, 0]}},
      "objects": [{"mesh": )") + kInlineTriangle + R"(, "material": "red metal"}]})", "s.json");
  EXPECT_EQ(s.objects[0].material, 0u);
  EXPECT_EQ(s.materials.size(), 1u);  // no default needed
}

}  // namespace
}  // namespace valgus
