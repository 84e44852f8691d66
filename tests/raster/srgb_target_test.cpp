// Rendering straight to 8-bit sRGB gives exactly the float image encoded:
// the same pixels, whatever the shading mode, light type or background.
#include <valgus/image.h>
#include <valgus/render.h>
#include <valgus/scene_io.h>

#include <gtest/gtest.h>

#include <string>

namespace valgus {
namespace {

TEST(RasterSrgbTarget, EqualsTheFloatImageEncoded) {
  for (const char* name : {"demo", "flat", "gouraud", "spot", "emission", "overlap", "near-plane"}) {
    Scene scene = load_scene(std::string(VALGUS_SOURCE_DIR) + "/examples/" + name + ".json");
    scene.width = 200;  // a partial tile at the right and the bottom
    scene.height = 150;
    Renderer renderer({1});
    Image linear;
    SrgbImage codes;
    renderer.render(scene, linear, nullptr);
    renderer.render(scene, codes, nullptr);
    ASSERT_EQ(codes.width, 200);
    ASSERT_EQ(codes.height, 150);
    const SrgbImage expected = to_srgb(linear);
    int differing = 0, lit = 0;
    for (std::size_t i = 0; i < codes.rgb.size(); ++i) {
      differing += codes.rgb[i] != expected.rgb[i];
      lit += codes.rgb[i] != codes.rgb[0];
    }
    EXPECT_EQ(differing, 0) << name;
    EXPECT_GT(lit, 1000) << name << ": the scene should show something besides its background";
  }
}

// The background is copied into the 8-bit rows in pieces of 16, 8, 4 or 3
// bytes: frames 1 ... 7 and 62 ... 70 pixels wide have rows (and partial
// tiles) whose background runs are every length from 1 pixel on, each
// against the float image encoded.
TEST(RasterSrgbTarget, EveryBackgroundRunLength) {
  Scene scene = load_scene(std::string(VALGUS_SOURCE_DIR) + "/examples/demo.json");
  Renderer renderer({1});
  for (int width = 1; width <= 70; width += width == 7 ? 55 : 1) {
    scene.width = width;
    scene.height = 40;
    Image linear;
    SrgbImage codes;
    renderer.render(scene, linear, nullptr);
    renderer.render(scene, codes, nullptr);
    const SrgbImage expected = to_srgb(linear);
    ASSERT_EQ(codes.rgb.size(), expected.rgb.size());
    EXPECT_TRUE(codes.rgb == expected.rgb) << "width " << width;
  }
}

}  // namespace
}  // namespace valgus
