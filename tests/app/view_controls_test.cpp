// The viewer's camera moves and overrides, against cameras worked out by
// hand: a yaw of +90 about +y takes the eye from +z to +x, a pitch of 30
// lifts it to height d·sin 30, a pan of one view height moves by
// 2·d·tan(fov/2).
#include "app/view_controls.h"
#include "expect_vec.h"

#include <gtest/gtest.h>

#include <cmath>

namespace valgus::app {
namespace {

Camera at(glm::vec3 eye) {
  Camera c;
  c.eye = eye;
  c.target = {0, 0, 0};
  return c;
}

TEST(ViewControls, OrbitTurnsAboutUpAndPitchesTowardsIt) {
  expect_near_vec(orbit(at({0, 0, 3}), 90, 0).eye, {3, 0, 0}, 1e-5f);
  expect_near_vec(orbit(at({0, 0, 3}), 0, 30).eye, {0, 1.5f, 3 * std::sqrt(3.0f) / 2}, 1e-5f);
  expect_near_vec(orbit(at({0, 0, 3}), 0, -30).eye, {0, -1.5f, 3 * std::sqrt(3.0f) / 2}, 1e-5f);
  // Clamped 1 degree short of the pole: never parallel to up.
  const glm::vec3 top = orbit(at({0, 0, 3}), 0, 120).eye;
  EXPECT_NEAR(top.y, 3 * std::cos(glm::radians(1.0f)), 1e-5f);
  EXPECT_NEAR(glm::length(top), 3, 1e-5f);
}

TEST(ViewControls, PanMovesEyeAndTargetByViewHeights) {
  Camera c = at({0, 0, 4});
  c.fov_y_deg = 90;  // view height at the target: 2 * 4 * tan 45 = 8
  const Camera p = pan(c, 0.5f, 0.25f);
  expect_near_vec(p.eye, {4, 2, 4}, 1e-5f);
  expect_near_vec(p.target, {4, 2, 0}, 1e-5f);
}

TEST(ViewControls, ZoomScalesTheDistance) {
  expect_near_vec(zoom(at({0, 3, 4}), 0.5f).eye, {0, 1.5f, 2}, 1e-6f);
}

TEST(ViewControls, OverridesCycleAndApplyToTheShownSceneOnly) {
  EXPECT_EQ(next_shading(std::nullopt), ShadingMode::flat);
  EXPECT_EQ(next_shading(ShadingMode::flat), ShadingMode::gouraud);
  EXPECT_EQ(next_shading(ShadingMode::gouraud), ShadingMode::phong);
  EXPECT_EQ(next_shading(ShadingMode::phong), std::nullopt);
  EXPECT_EQ(next_model(std::nullopt), ReflectionModel::phong);
  EXPECT_EQ(next_model(ReflectionModel::phong), ReflectionModel::blinn_phong);
  EXPECT_EQ(next_model(ReflectionModel::blinn_phong), std::nullopt);

  Scene s;
  s.objects.resize(2);
  s.objects[1].shading = ShadingMode::flat;
  s.materials.resize(1);
  s.lights.resize(3);
  s.lights[2].color = {0, 0, 1};
  ViewScene view(s);
  ViewSettings settings;
  settings.shading = ShadingMode::phong;
  settings.model = ReflectionModel::blinn_phong;
  settings.light_off = {true, false};
  view.apply(settings);
  EXPECT_EQ(view.shown().objects[0].shading, ShadingMode::phong);
  EXPECT_EQ(view.shown().objects[1].shading, ShadingMode::phong);
  EXPECT_EQ(view.shown().materials[0].model, ReflectionModel::blinn_phong);
  ASSERT_EQ(view.shown().lights.size(), 2u);
  EXPECT_EQ(view.shown().lights[1].color, glm::vec3(0, 0, 1));
  view.apply({});
  EXPECT_EQ(view.shown().objects[1].shading, ShadingMode::flat);
  EXPECT_EQ(view.shown().materials[0].model, ReflectionModel::phong);
  EXPECT_EQ(view.shown().lights.size(), 3u);
}

TEST(ViewControls, OutlineOverrideCyclesAndBuildsTheEdgesOnce) {
  EXPECT_EQ(next_outlines(std::nullopt), true);
  EXPECT_EQ(next_outlines(true), false);
  EXPECT_EQ(next_outlines(false), std::nullopt);
  Scene s;
  Mesh quad;  // two triangles: 5 edges, the diagonal shared
  quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  quad.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.meshes.push_back(quad);
  s.objects.resize(2);
  s.objects[1].outline.enabled = true;
  s.objects[1].outline.width_px = 3;
  ViewScene view(s);
  ViewSettings settings;
  settings.outlines = true;
  view.apply(settings);
  EXPECT_TRUE(view.shown().objects[0].outline.enabled);
  EXPECT_EQ(view.shown().objects[1].outline.width_px, 3);  // the object's own style kept
  EXPECT_EQ(view.shown().meshes[0].edges.size(), 5u);
  settings.outlines = false;
  view.apply(settings);
  EXPECT_FALSE(view.shown().objects[1].outline.enabled);
  view.apply({});
  EXPECT_FALSE(view.shown().objects[0].outline.enabled);
  EXPECT_TRUE(view.shown().objects[1].outline.enabled);
}

TEST(ViewControls, ProgressivePassesQuadrupleUpToTheMost) {
  EXPECT_EQ(next_pass_spp(0, 16), 1);
  EXPECT_EQ(next_pass_spp(1, 16), 4);
  EXPECT_EQ(next_pass_spp(4, 16), 16);
  EXPECT_EQ(next_pass_spp(16, 16), 16);
  EXPECT_EQ(next_pass_spp(4, 9), 9);  // the last pass is exactly --spp
  EXPECT_EQ(next_pass_spp(0, 1), 1);
}

}  // namespace
}  // namespace valgus::app
