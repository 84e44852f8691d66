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

}  // namespace
}  // namespace valgus
