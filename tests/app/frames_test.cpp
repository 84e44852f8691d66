// `valgus render --frames A:B`: numbered files, each exactly the still that
// a scene with that frame's camera renders (worked out by hand from the keys:
// linear mixing of exactly representable eyes), and command-line misuse.
#include "app/cli.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace valgus {
namespace {

namespace fs = std::filesystem;
using testing::read_bytes;
using testing::run_render;

std::string scene(const std::string& camera_and_animation) {
  return std::string(R"({"image": {"width": 64, "height": 48},
             "lights": [{"type": "directional", "direction": [-1, -2, -3]}],
             "materials": {"m": {"specular": [0.5, 0.5, 0.5], "shininess": 20}},
             "objects": [{"mesh": )") +
         "\"" +
         testing::source_path("examples/meshes/sphere.obj") + R"(", "material": "m", "shading": "phong"}],
             )" + camera_and_animation + "}";
}

TEST(RenderFrames, KeyFramesAreTheStillsOfTheirCameras) {
  const fs::path dir = testing::temp_dir("frames-keys");
  testing::write_bytes(dir / "anim.json",
                       scene(R"("animation": {"camera_keys": [{"frame": 2, "eye": [0, 0, 4]}, {"frame": 4, "eye": [4, 0, 0]}]})"));
  ASSERT_EQ(run_render(dir, "anim.json --frames 1:5 -o 'f_%03d.png'").status, 0);
  for (int f = 1; f <= 5; ++f) EXPECT_TRUE(fs::exists(dir / ("f_00" + std::to_string(f) + ".png"))) << f;
  EXPECT_FALSE(fs::exists(dir / "f_000.png"));
  EXPECT_FALSE(fs::exists(dir / "f_006.png"));
  // Frame 3 is halfway: eye (2, 0, 2). Frames before 2 hold the first key.
  const std::pair<int, std::string> stills[] = {{1, "[0, 0, 4]"}, {2, "[0, 0, 4]"}, {3, "[2, 0, 2]"}, {4, "[4, 0, 0]"},
                                                {5, "[4, 0, 0]"}};
  for (const auto& [f, eye] : stills) {
    testing::write_bytes(dir / "still.json", scene(R"("camera": {"eye": )" + eye + "}"));
    ASSERT_EQ(run_render(dir, "still.json -o still.png").status, 0);
    EXPECT_EQ(read_bytes(dir / ("f_00" + std::to_string(f) + ".png")), read_bytes(dir / "still.png")) << f;
  }
  EXPECT_NE(read_bytes(dir / "f_002.png"), read_bytes(dir / "f_003.png"));
}

TEST(RenderFrames, DefaultNamesAndATurntableThatComesBackRound) {
  const fs::path dir = testing::temp_dir("frames-turntable");
  testing::write_bytes(dir / "turn.json", scene(R"("camera": {"eye": [0, 1, 3]},
      "animation": {"turntable": {"degrees_per_frame": 90}})"));
  ASSERT_EQ(run_render(dir, "turn.json --frames 0:4").status, 0);
  for (int f = 0; f <= 4; ++f) EXPECT_TRUE(fs::exists(dir / ("turn_000" + std::to_string(f) + ".png"))) << f;
  ASSERT_EQ(run_render(dir, "turn.json -o still.png").status, 0);
  EXPECT_EQ(read_bytes(dir / "turn_0000.png"), read_bytes(dir / "still.png"));
  // The light stays, the camera goes round: a quarter turn shows another side.
  EXPECT_NE(read_bytes(dir / "turn_0001.png"), read_bytes(dir / "turn_0000.png"));
}

TEST(RenderFrames, TheRayTracerRendersFramesAsItRendersStills) {
  const fs::path dir = testing::temp_dir("frames-ray");
  testing::write_bytes(dir / "anim.json",
                       scene(R"("animation": {"camera_keys": [{"frame": 0, "eye": [0, 0, 4]}, {"frame": 1, "eye": [4, 0, 0]}]})"));
  ASSERT_EQ(run_render(dir, "anim.json --renderer ray --quiet --frames 0:1 -o 'r%d.png'").status, 0);
  testing::write_bytes(dir / "still.json", scene(R"("camera": {"eye": [4, 0, 0]})"));
  ASSERT_EQ(run_render(dir, "still.json --renderer ray --quiet -o still.png").status, 0);
  EXPECT_EQ(read_bytes(dir / "r1.png"), read_bytes(dir / "still.png"));
  EXPECT_NE(read_bytes(dir / "r0.png"), read_bytes(dir / "still.png"));
}

// A floor larger than the view under a directional light and a spot, both
// casting shadows, a sphere over it; the camera holds still from frame 0 to
// 1 and then slides 2 units along x (frames 2 and 3), its far plane (5)
// inside the floor, so that the part of the floor in view (and with it the
// directional light's fitted map) moves while the geometry and the spot's
// cone do not.
std::string shadow_scene(const std::string& camera) {
  return std::string(R"({"image": {"width": 64, "height": 48}, "ambient": [0.2, 0.2, 0.2], "shading": "phong",
    "lights": [{"type": "directional", "direction": [-1, -2, -1], "color": [0.4, 0.4, 0.4], "shadows": true},
               {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "cutoff": 40, "color": [0.4, 0.4, 0.4], "shadows": true}],
    "materials": {"m": {"diffuse": [0.6, 0.6, 0.6], "specular": [0.3, 0.3, 0.3], "shininess": 20}},
    "objects": [{"mesh": {"positions": [[-6, 0, -6], [6, 0, -6], [6, 0, 6], [-6, 0, 6]], "triangles": [[0, 2, 1], [0, 3, 2]]}, "material": "m"},
                {"mesh": ")") + testing::source_path("examples/meshes/sphere.obj") +
         R"(", "material": "m", "translate": [0, 1, 0], "scale": 0.5, "shading": "phong"}],
    )" + camera + "}";
}

// What frames_test reads from a --stats-json line: the integer after "key":.
long stat(const std::string& line, const std::string& key) {
  const std::size_t at = line.find("\"" + key + "\":");
  return at == std::string::npos ? -1 : std::stol(line.substr(at + key.size() + 3));
}

TEST(RenderFrames, WhatIsBuiltFromTheGeometryIsBuiltOnceForAllFrames) {
  const fs::path dir = testing::temp_dir("frames-builds");
  const std::string keys = R"("camera": {"far": 5},
      "animation": {"camera_keys": [{"frame": 1, "eye": [0, 3, 3], "target": [0, 0, 0]},
                                    {"frame": 3, "eye": [2, 3, 3], "target": [2, 0, 0]}]})";
  testing::write_bytes(dir / "anim.json", shadow_scene(keys));
  // Shadow maps: the spot's once; the directional light's at frame 0, not
  // at frame 1 (the same view), again at frames 2 and 3 (the view moved).
  auto r = run_render(dir, "anim.json --shadow-method map --stats-json --frames 0:3 -o 'm%d.png'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(stat(r.out, "frames"), 4) << r.out;
  EXPECT_EQ(stat(r.out, "shadow_maps_rendered"), 1 + 3) << r.out;
  EXPECT_EQ(stat(r.out, "scene_builds"), -1) << r.out;  // no Embree scene
  // Embree shadow rays and the ray tracer: one Embree scene for all frames.
  r = run_render(dir, "anim.json --stats-json --frames 0:3 -o 'e%d.png'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(stat(r.out, "scene_builds"), 1) << r.out;
  r = run_render(dir, "anim.json --renderer ray --quiet --stats-json --frames 0:3 -o 'r%d.png'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(stat(r.out, "scene_builds"), 1) << r.out;
  // What was kept is what a still would build: each frame equals the still
  // of its camera (frame 3 with the spot's map from frame 0).
  const std::pair<int, std::string> stills[] = {{1, R"([0, 3, 3], "target": [0, 0, 0])"},
                                                {3, R"([2, 3, 3], "target": [2, 0, 0])"}};
  for (const auto& [f, eye] : stills) {
    testing::write_bytes(dir / "still.json", shadow_scene(R"("camera": {"far": 5, "eye": )" + eye + "}"));
    for (const std::string& prefix : {"m", "e", "r"}) {
      const std::string options = prefix == "m" ? "--shadow-method map" : prefix == "r" ? "--renderer ray --quiet" : "";
      ASSERT_EQ(run_render(dir, "still.json " + options + " -o still.png").status, 0);
      EXPECT_EQ(read_bytes(dir / (prefix + std::to_string(f) + ".png")), read_bytes(dir / "still.png")) << prefix << f;
    }
  }
  EXPECT_NE(read_bytes(dir / "m1.png"), read_bytes(dir / "m3.png"));
}

TEST(RenderFrames, MisuseIsOneLineAndExitTwoBeforeAnyFile) {
  const fs::path dir = testing::temp_dir("frames-misuse");
  testing::write_bytes(dir / "s.json", scene(R"("camera": {"eye": [0, 0, 3]})"));
  const std::pair<std::string, std::string> cases[] = {
      {"--frames 3:1 -o 'a%d.png'", "--frames: the last frame 1 is before the first 3"},
      {"--frames 1-3 -o 'a%d.png'", "expected A:B"},
      {"--frames :3 -o 'a%d.png'", "expected A:B"},
      {"--frames 0:3 -o a.png", "needs a frame number such as %04d"},
      {"--frames 0:3 -o 'a%d_%d.png'", "more than one frame number"},
      {"--frames 0:3 -o 'a%s.png'", "only %d, %0Nd"},
      {"--frames 0:3 --repeat 2 -o 'a%d.png'", "excludes"},
  };
  for (const auto& [args, fragment] : cases) {
    const auto r = run_render(dir, "s.json " + args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << args << " | " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // only s.json
  // %% is a literal percent sign.
  ASSERT_EQ(run_render(dir, "s.json --frames 7:7 -o 'p%%_%02d.ppm'").status, 0);
  EXPECT_TRUE(fs::exists(dir / "p%_07.ppm"));
}

}  // namespace
}  // namespace valgus
