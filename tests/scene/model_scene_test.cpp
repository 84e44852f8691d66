// load_model_scene / is_model_file: `valgus render model.obj`.
#include "scene/scene_test_util.h"

#include <valgus/error.h>
#include <valgus/scene_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace valgus {
namespace {

TEST(SceneModel, IsModelFileByExtension) {
  for (const char* yes : {"a.gltf", "a.glb", "a.obj", "a.ply", "a.stl", "dir/B.OBJ", "x.Gltf"}) {
    EXPECT_TRUE(is_model_file(yes)) << yes;
  }
  for (const char* no : {"scene.json", "a.fbx", "obj", "a.obj.json", "", "a.", "dir.ply/scene.json"}) {
    EXPECT_FALSE(is_model_file(no)) << no;
  }
}

// The cube [-1, 1]^3 as 12 triangles of an OBJ without materials.
const char* kCube =
    "v -1 -1 -1\nv 1 -1 -1\nv -1 1 -1\nv 1 1 -1\nv -1 -1 1\nv 1 -1 1\nv -1 1 1\nv 1 1 1\n"
    "f 2 4 8\nf 2 8 6\nf 1 5 7\nf 1 7 3\nf 3 7 8\nf 3 8 4\nf 1 2 6\nf 1 6 5\nf 5 6 8\nf 5 8 7\nf 1 3 4\nf 1 4 2\n";

TEST(SceneModel, CubeFramingAndDefaults) {
  test::TempDir dir;
  const Scene s = load_model_scene(dir.write("cube.obj", kCube));
  EXPECT_EQ(s.width, 800);
  EXPECT_EQ(s.height, 600);
  EXPECT_EQ(s.ambient, glm::vec3(0.1f));
  // Bounding sphere: centre 0, radius sqrt 3. At 4:3 the vertical half-angle
  // 22.5° is the narrower, so the distance is 1.05 sqrt 3 / sin 22.5° =
  // 4.752370, from azimuth 35°, elevation 25°: the unit direction
  // (cos 25 sin 35, sin 25, cos 25 cos 35) = (0.519837, 0.422618, 0.742404).
  EXPECT_NEAR(s.camera.eye.x, 4.752370 * 0.519837, 1e-4);
  EXPECT_NEAR(s.camera.eye.y, 4.752370 * 0.422618, 1e-4);
  EXPECT_NEAR(s.camera.eye.z, 4.752370 * 0.742404, 1e-4);
  EXPECT_EQ(s.camera.target, glm::vec3(0));
  EXPECT_EQ(s.camera.up, glm::vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(s.camera.fov_y_deg, 45);
  EXPECT_NEAR(s.camera.near, (4.752370 - std::sqrt(3.0)) * 0.9, 1e-4);
  EXPECT_NEAR(s.camera.far, (4.752370 + std::sqrt(3.0)) * 1.1, 1e-4);
  // Key, fill, rim: directional, fixed to the camera.
  ASSERT_EQ(s.lights.size(), 3u);
  for (const Light& l : s.lights) EXPECT_EQ(l.type, LightType::directional);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].shading, ShadingMode::phong);
  EXPECT_EQ(s.objects[0].model, glm::mat4(1.0f));
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "default");
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.triangles.size(), 12u);
  // The default crease (40°) keeps the cube's 90° edges hard: every corner
  // carries its face's normal, an axis, so each of the 8 corners is split
  // into 3 vertices.
  EXPECT_EQ(m.positions.size(), 24u);
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 face =
        glm::normalize(glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(glm::length(m.normals[t[k]] - face), 0, 1e-6f);
  }
  // With --crease 180 the lecture's smooth normal: corner (1,1,1) lies in two
  // triangles of each of +x, +y, +z, so its normal is (1,1,1)/sqrt 3.
  LoadOptions smooth;
  smooth.crease_deg = 180;
  const Scene smooth_scene = load_model_scene(dir.path("cube.obj"), smooth);
  const Mesh& sm = smooth_scene.meshes[0];
  EXPECT_EQ(sm.positions.size(), 8u);
  for (std::size_t i = 0; i < sm.positions.size(); ++i)
    if (sm.positions[i] == glm::vec3(1, 1, 1))
      EXPECT_NEAR(glm::length(sm.normals[i] - glm::vec3(1, 1, 1) / std::sqrt(3.0f)), 0, 1e-6f);
}

// A white material (k_a = k_d = 1, no specular) under the default lights:
// the brightest any normal n can be is A + max over the sets S of lights that
// face it of |sum_S L_i l_i| (Cauchy-Schwarz, attained at n along the sum).
// It must stay below 1 (no clipping) yet be bright (above 0.85).
TEST(SceneModel, DefaultLightsDoNotClipWhite) {
  test::TempDir dir;
  const Scene s = load_model_scene(dir.write("cube.obj", kCube));
  ASSERT_EQ(s.lights.size(), 3u);
  float brightest = 0;
  for (int set = 1; set < 8; ++set) {
    glm::vec3 sum(0);
    for (int i = 0; i < 3; ++i)
      if (set & (1 << i)) sum += s.lights[i].color.x * -s.lights[i].direction;
    brightest = std::max(brightest, glm::length(sum));
  }
  EXPECT_LT(s.ambient.x + brightest, 0.95f);
  EXPECT_GT(s.ambient.x + brightest, 0.85f);
  // The key light comes from the viewer's side, from above.
  const glm::vec3 to_eye = glm::normalize(s.camera.eye - s.camera.target);
  EXPECT_GT(glm::dot(-s.lights[0].direction, to_eye), 0.3f);
  EXPECT_GT(-s.lights[0].direction.y, 0.3f);
}

// 300 x 900 (portrait): the horizontal half-angle atan(tan 22.5° / 3) =
// atan(0.1380712) is the narrower; its sine is 0.1380712 / sqrt(1 +
// 0.1380712²) = 0.1367737, so the distance is 1.05 sqrt 3 / 0.1367737 =
// 13.29681.
TEST(SceneModel, FramingFitsAnyAspect) {
  test::TempDir dir;
  ModelView view;
  view.width = 300;
  view.height = 900;
  const Scene s = load_model_scene(dir.write("cube.obj", kCube), {}, view);
  EXPECT_NEAR(glm::length(s.camera.eye), 13.29681, 1e-4);
  // Orbit 0,0 looks from +Z; 90,0 from +X; straight down needs another up.
  view.orbit = glm::vec2(0, 0);
  const Scene front = load_model_scene(dir.path("cube.obj"), {}, view);
  EXPECT_NEAR(front.camera.eye.x, 0, 1e-5);
  EXPECT_GT(front.camera.eye.z, 0);
  view.orbit = glm::vec2(90, 90);
  const Scene top = load_model_scene(dir.path("cube.obj"), {}, view);
  EXPECT_GT(top.camera.eye.y, 0);
  EXPECT_NEAR(glm::dot(top.camera.up, glm::vec3(0, 1, 0)), 0, 1e-5);
  // Overrides win; a bad combination is an error.
  view.orbit.reset();
  view.eye = glm::vec3(0, 0, 10);
  view.fov_y_deg = 30;
  const Scene over = load_model_scene(dir.path("cube.obj"), {}, view);
  EXPECT_EQ(over.camera.eye, glm::vec3(0, 0, 10));
  EXPECT_EQ(over.camera.fov_y_deg, 30);
  EXPECT_NEAR(over.camera.near, (10 - std::sqrt(3.0)) * 0.9, 1e-4);
  view.up = glm::vec3(0, 0, 1);
  EXPECT_THROW(load_model_scene(dir.path("cube.obj"), {}, view), Error);
  view.camera = 0;
  view.up.reset();
  test::error_of([&] { load_model_scene(dir.path("cube.obj"), {}, view); }, {"--camera 0: the file has 0 cameras"});
}

TEST(SceneModel, WholeModelIsInsideTheView) {
  test::TempDir dir;
  // A long thin box off the origin: every corner must lie within fov_y / 2
  // of the view axis (and so within the wider horizontal field, 4:3), from
  // any orbit.
  const std::string obj =
      "v 10 0 0\nv 14 0 0\nv 10 1 0\nv 14 1 0\nv 10 0 0.5\nv 14 0 0.5\nv 10 1 0.5\nv 14 1 0.5\n"
      "f 1 2 3\nf 5 6 7\nf 2 4 8\n";
  const Scene s = load_model_scene(dir.write("bar.obj", obj));
  const glm::vec3 axis = glm::normalize(s.camera.target - s.camera.eye);
  for (const glm::vec3& p : s.meshes[0].positions) {
    const float angle = glm::degrees(std::acos(glm::dot(glm::normalize(p - s.camera.eye), axis)));
    EXPECT_LT(angle, s.camera.fov_y_deg / 2) << p.x << " " << p.y << " " << p.z;
    const float depth = glm::dot(p - s.camera.eye, axis);
    EXPECT_GT(depth, s.camera.near);
    EXPECT_LT(depth, s.camera.far);
  }
}

TEST(SceneModel, FileMaterials) {
  test::TempDir dir;
  dir.write("m.mtl", "newmtl blue\nKd 0 0 1\nnewmtl red\nKd 1 0 0\n");
  const Scene s = load_model_scene(dir.write("m.obj",
      "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl red\nf 1 2 3\nusemtl blue\nf 2 4 3\n"));
  ASSERT_EQ(s.materials.size(), 2u);  // no default needed
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.positions.size(), 4u);  // the corners the two materials share are joined
  ASSERT_EQ(m.triangle_material.size(), 2u);
  EXPECT_EQ(s.materials[m.triangle_material[0]].name, "red");
  EXPECT_EQ(s.materials[m.triangle_material[1]].name, "blue");
  EXPECT_EQ(s.materials[m.triangle_material[1]].diffuse, glm::vec3(0, 0, 1));
}

TEST(SceneModel, MissingFileNamesIt) {
  test::TempDir dir;
  const std::string path = dir.path("none.glb");
  test::error_of([&] { load_model_scene(path); }, {path + ": no such file"});
}

}  // namespace
}  // namespace valgus
