// Shadows on textured Phong pixels (raster/textured_shadows.h): a textured
// quad lit head-on, half of it shadowed by an occluder behind the camera
// (outside the view, so only its shadow shows). Lit pixels show k_d x texel
// x L (n.l = 1), shadowed ones nothing (no ambient): worked out by hand.
#include "raster/pixel_scene.h"
#include "texture/texture_test_util.h"
#include "trace/embree_visibility.h"

#include <valgus/render.h>

#include <gtest/gtest.h>

namespace valgus {
namespace {

// The quad under a head-on light, half of it shadowed by an occluder behind
// the camera, rendered with Embree's shadow rays.
Image render_half_shadowed(const Material& quad_material) {
  Scene s = testing::pixel_scene(16);
  Light l;
  l.direction = {0, 0, -1};
  l.shadows = true;
  s.lights.push_back(l);
  s.materials.push_back(quad_material);
  s.materials.push_back(testing::emissive({1, 1, 1}));
  testing::add_textured_quad(s, 0, ShadingMode::phong);
  // The occluder: x in [-10, 0] at z = 2, behind the eye at z = 1, facing
  // the quad (-z).
  testing::add_triangles(s, {{-10, -10, 2}, {0, -10, 2}, {0, 10, 2}, {-10, 10, 2}}, {{0, 2, 1}, {0, 3, 2}}, 1);
  std::vector<float> texels;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) texels.push_back(float(1 + i + 4 * j) / 16);
  s.textures.push_back(grey_texture(4, 4, texels, {TextureWrap::repeat, TextureWrap::repeat, MagFilter::nearest,
                                                   MinFilter::nearest}));
  trace::EmbreeVisibility shadows(false, 1);
  shadows.update(s);
  Image image;
  Renderer(RenderOptions{1, &shadows}).render(s, image);
  return image;
}

float texel_at(int x, int y) { return float(1 + x / 4 + 4 * (y / 4)) / 16; }

TEST(TexturedShadows, HalfTheTexturedQuadInShadow) {
  const Image image = render_half_shadowed(testing::textured_diffuse());
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) ASSERT_FLOAT_EQ(image.at(x, y).x, x < 8 ? 0.0f : texel_at(x, y)) << x << "," << y;
}

// A BLEND quad of alpha 1/2 over the black background: alpha x its lit
// colour where the light reaches it, nothing in the shadow (blended pixels
// are shadowed like opaque ones).
TEST(TexturedShadows, BlendedQuadInShadow) {
  Material m = testing::textured_diffuse();
  m.alpha_mode = AlphaMode::blend;
  m.alpha = 0.5f;
  const Image image = render_half_shadowed(m);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      ASSERT_FLOAT_EQ(image.at(x, y).x, x < 8 ? 0.0f : 0.5f * texel_at(x, y)) << x << "," << y;
}

}  // namespace
}  // namespace valgus
