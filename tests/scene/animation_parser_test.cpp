// The scene file's "animation" object (docs/scene-format.md): what it reads
// and the one-line errors naming the key.
#include <valgus/error.h>
#include <valgus/scene_io.h>

#include <gtest/gtest.h>

#include <string>

namespace valgus {
namespace {

const std::string kCamera = R"("camera": {"eye": [0, 1, 3], "target": [0, 0.5, 0], "fov_y": 30, "near": 0.5, "far": 9})";

Scene parse(const std::string& animation) { return parse_scene("{" + kCamera + R"(, "animation": )" + animation + "}", "a.json"); }

TEST(AnimationParser, TurntableDefaultsToTheTargetAsCentre) {
  const Scene s = parse(R"({"turntable": {"degrees_per_frame": 10}})");
  EXPECT_EQ(s.camera_animation.kind, CameraAnimation::Kind::turntable);
  EXPECT_EQ(s.camera_animation.axis, glm::vec3(0, 1, 0));
  EXPECT_EQ(s.camera_animation.center, glm::vec3(0, 0.5f, 0));
  EXPECT_EQ(s.camera_animation.degrees_per_frame, 10.0f);
  const Scene t = parse(R"({"turntable": {"degrees_per_frame": -2.5, "axis": [0, 0, 2], "center": [1, 2, 3]}})");
  EXPECT_EQ(t.camera_animation.axis, glm::vec3(0, 0, 1));  // normalised
  EXPECT_EQ(t.camera_animation.center, glm::vec3(1, 2, 3));
}

TEST(AnimationParser, KeysTakeTheSceneCameraForWhatTheyOmit) {
  const Scene s = parse(R"({"camera_keys": [{"frame": 0, "eye": [0, 0, 5]}, {"frame": 24, "eye": [5, 0, 0], "fov_y": 60}]})");
  ASSERT_EQ(s.camera_animation.keys.size(), 2u);
  const CameraKey& k0 = s.camera_animation.keys[0];
  const CameraKey& k1 = s.camera_animation.keys[1];
  EXPECT_EQ(k0.frame, 0);
  EXPECT_EQ(k1.frame, 24);
  EXPECT_EQ(k0.camera.eye, glm::vec3(0, 0, 5));
  EXPECT_EQ(k0.camera.target, glm::vec3(0, 0.5f, 0));
  EXPECT_EQ(k0.camera.fov_y_deg, 30.0f);
  EXPECT_EQ(k1.camera.fov_y_deg, 60.0f);
  EXPECT_EQ(k1.camera.near, 0.5f);
  EXPECT_EQ(k1.camera.far, 9.0f);
}

void expect_error(const std::string& animation, const std::string& fragment) {
  try {
    parse(animation);
    ADD_FAILURE() << "accepted: " << animation;
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("a.json: ", 0), 0u) << m;
    EXPECT_NE(m.find(fragment), std::string::npos) << fragment << " | " << m;
  }
}

TEST(AnimationParser, ErrorsNameTheKey) {
  expect_error("{}", "animation: expected \"turntable\" or \"camera_keys\"");
  expect_error(R"({"turntable": {"degrees_per_frame": 1}, "camera_keys": []})", "not both");
  expect_error(R"({"turntable": {}})", "animation.turntable: missing required key \"degrees_per_frame\"");
  expect_error(R"({"turntable": {"degrees_per_frame": 1, "axis": [0, 0, 0]}})", "animation.turntable.axis: zero-length");
  expect_error(R"({"turntable": {"degrees_per_frame": 1, "speed": 2}})", "animation.turntable.speed");
  expect_error(R"({"camera_keys": []})", "animation.camera_keys: needs at least one camera key");
  expect_error(R"({"camera_keys": [{"eye": [1, 0, 0]}]})", "animation.camera_keys[0]: missing required key \"frame\"");
  expect_error(R"({"camera_keys": [{"frame": -1}]})", "animation.camera_keys[0].frame: must be an integer >= 0");
  expect_error(R"({"camera_keys": [{"frame": 3}, {"frame": 3}]})", "animation.camera_keys[1].frame: frames must increase");
  expect_error(R"({"camera_keys": [{"frame": 0, "near": 1}]})", "animation.camera_keys[0].near");
  expect_error(R"({"camera_keys": [{"frame": 0, "eye": [0, 0.5, 0]}]})", "eye and target are the same point");
}

}  // namespace
}  // namespace valgus
