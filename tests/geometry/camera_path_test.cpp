// camera_at_frame against cameras worked out by hand: a right-handed turn of
// +90 degrees about +y takes +z to +x; keys mix linearly and hold outside.
#include "expect_vec.h"

#include <valgus/camera_path.h>
#include <valgus/error.h>

#include <gtest/gtest.h>

namespace valgus {
namespace {

Camera camera(glm::vec3 eye, glm::vec3 target, float fov = 45) {
  Camera c;
  c.eye = eye;
  c.target = target;
  c.fov_y_deg = fov;
  return c;
}

TEST(CameraPath, NoAnimationIsTheSceneCameraAtEveryFrame) {
  const Camera c = camera({1, 2, 3}, {0, 0, 0});
  const Camera at = camera_at_frame(c, {}, 57);
  EXPECT_EQ(at.eye, c.eye);
  EXPECT_EQ(at.target, c.target);
  EXPECT_EQ(at.up, c.up);
}

TEST(CameraPath, TurntableTurnsEyeTargetAndUpAboutTheAxisThroughTheCentre) {
  CameraAnimation a;
  a.kind = CameraAnimation::Kind::turntable;
  a.axis = {0, 1, 0};
  a.center = {0, 0, 0};
  a.degrees_per_frame = 10;
  const Camera base = camera({0, 1, 3}, {0, 0, 0});
  expect_near_vec(camera_at_frame(base, a, 0).eye, base.eye, 0.0f);
  expect_near_vec(camera_at_frame(base, a, 9).eye, {3, 1, 0}, 1e-5f);     // +90: z -> x
  expect_near_vec(camera_at_frame(base, a, 18).eye, {0, 1, -3}, 1e-5f);   // +180
  expect_near_vec(camera_at_frame(base, a, 36 * 1000 + 27).eye, {-3, 1, 0}, 1e-4f);  // 270 after 1000 turns
  // A centre off the target moves the target too; up turns with the rig.
  a.center = {1, 0, 0};
  a.axis = {0, 0, 1};
  Camera tilted = camera({1, 0, 5}, {2, 0, 0});
  tilted.up = {1, 0, 0};
  const Camera c = camera_at_frame(tilted, a, 9);  // +90 about z: x -> y
  expect_near_vec(c.eye, {1, 0, 5}, 1e-5f);        // on the axis: stays
  expect_near_vec(c.target, {1, 1, 0}, 1e-5f);
  expect_near_vec(c.up, {0, 1, 0}, 1e-5f);
}

TEST(CameraPath, KeysInterpolateLinearlyAndHoldOutside) {
  CameraAnimation a;
  a.kind = CameraAnimation::Kind::keys;
  a.keys = {{10, camera({0, 0, 4}, {0, 0, 0}, 40)}, {20, camera({4, 0, 0}, {0, 2, 0}, 60)}};
  const Camera base = camera({9, 9, 9}, {0, 0, 0});
  expect_near_vec(camera_at_frame(base, a, 0).eye, {0, 0, 4}, 0.0f);
  expect_near_vec(camera_at_frame(base, a, 99).eye, {4, 0, 0}, 0.0f);
  const Camera mid = camera_at_frame(base, a, 15);
  expect_near_vec(mid.eye, {2, 0, 2}, 1e-6f);
  expect_near_vec(mid.target, {0, 1, 0}, 1e-6f);
  EXPECT_NEAR(mid.fov_y_deg, 50, 1e-5);
  expect_near_vec(camera_at_frame(base, a, 12).eye, {0.8f, 0, 3.2f}, 1e-6f);
}

TEST(CameraPath, AKeyMixThatLooksNowhereIsAnErrorNamingTheFrame) {
  CameraAnimation a;
  a.kind = CameraAnimation::Kind::keys;
  // Eye and target swap places: at frame 1 both are at the origin.
  a.keys = {{0, camera({0, 0, 1}, {0, 0, -1})}, {2, camera({0, 0, -1}, {0, 0, 1})}};
  try {
    camera_at_frame(Camera{}, a, 1);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("frame 1:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace valgus
