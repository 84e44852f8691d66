// glTF alpha modes and textures in every shading mode, rendered, against
// values computed by hand: OpenGL's over operator a src + (1 - a) dst for
// BLEND in back-to-front order, MASK's cutoff per texel, and a base colour
// texture under a head-on light that every shading mode must show as the
// texel itself.
#include "raster/pixel_scene.h"
#include "texture/texture_test_util.h"

#include <valgus/render.h>

#include <gtest/gtest.h>

#include <cmath>

namespace valgus {
namespace {

using testing::add_triangles;
using testing::emissive;
using testing::pixel_scene;

constexpr int kSize = 16;
const glm::vec3 kBackground(0.2f, 0.4f, 0.6f);
constexpr Sampler kNearest = {TextureWrap::repeat, TextureWrap::repeat, MagFilter::nearest, MinFilter::nearest};

// A quad in the plane z spanning [x0, x1] x [-h, h] (h large: all rows).
void add_quad(Scene& s, float x0, float x1, float z, std::uint32_t material, ShadingMode mode = ShadingMode::phong) {
  const float h = 10;
  add_triangles(s, {{x0, -h, z}, {x1, -h, z}, {x1, h, z}, {x0, h, z}}, {{0, 1, 2}, {0, 2, 3}}, material, mode);
  s.meshes.back().uv0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
}

std::uint32_t add_material(Scene& s, Material m) {
  s.materials.push_back(std::move(m));
  return static_cast<std::uint32_t>(s.materials.size() - 1);
}

Material blended(glm::vec3 e, float alpha) {
  Material m = emissive(e);
  m.alpha_mode = AlphaMode::blend;
  m.alpha = alpha;
  return m;
}

Scene blend_scene() {
  Scene s = pixel_scene(kSize);
  s.background = kBackground;
  return s;
}

// IEC 61966-2-1 encoding written out, and the nearest 8-bit code.
int srgb_code(double v) {
  const double e = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
  return int(std::lround(255 * e));
}

void expect_pixel(const Scene& s, int x, int y, glm::dvec3 want) {
  const Image image = render(s, {1});
  SrgbImage codes;
  Renderer(RenderOptions{1}).render(s, codes);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(image.at(x, y)[c], want[c], 1e-6) << x << "," << y << " channel " << c;
    EXPECT_EQ(int(codes.rgb[3 * (std::size_t(y) * kSize + x) + c]), srgb_code(want[c])) << x << "," << y << " channel " << c;
  }
}

// 50 % blue over the background (right half) and over an opaque red quad
// farther away (left half): 0.5 (0, 0, 1) + 0.5 dst, in the float image and
// as 8-bit codes.
TEST(AlphaRender, HalfBlendOverOpaqueAndBackground) {
  Scene s = blend_scene();
  add_quad(s, -20, 0, -0.5f, add_material(s, emissive({1, 0, 0})));
  add_quad(s, -20, 20, 0, add_material(s, blended({0, 0, 1}, 0.5f)));
  expect_pixel(s, 3, 5, {0.5, 0, 0.5});
  expect_pixel(s, 12, 9, {0.1, 0.2, 0.8});
}

// Two 50 % layers submitted near first: drawn back to front, the far blue
// first, then the near green over it: 0.5 g + 0.5 (0.5 b + 0.5 bg).
// Submission order would give 0.5 b + 0.5 (0.5 g + 0.5 bg) instead.
TEST(AlphaRender, BlendLayersSortedBackToFront) {
  Scene s = blend_scene();
  add_quad(s, -20, 20, 0, add_material(s, blended({0, 1, 0}, 0.5f)));
  add_quad(s, -20, 20, -0.5f, add_material(s, blended({0, 0, 1}, 0.5f)));
  const glm::dvec3 bg(kBackground);
  expect_pixel(s, 8, 8, 0.5 * glm::dvec3(0, 1, 0) + 0.5 * (0.5 * glm::dvec3(0, 0, 1) + 0.5 * bg));
}

// Depth-tested without depth writes: a blend quad behind an opaque one is
// hidden, and one in front of another blend quad does not hide it.
TEST(AlphaRender, BlendIsDepthTested) {
  Scene s = blend_scene();
  add_quad(s, -20, 20, 0, add_material(s, emissive({1, 1, 0})));
  add_quad(s, -20, 20, -0.5f, add_material(s, blended({0, 0, 1}, 0.5f)));
  expect_pixel(s, 8, 8, {1, 1, 0});
}

// Alpha = baseColorFactor.a x texture alpha x COLOR_0 alpha = 0.8 x 0.5 x 0.5.
TEST(AlphaRender, AlphaIsFactorTimesTextureTimesVertexColour) {
  Scene s = blend_scene();
  Material m = blended({1, 1, 1}, 0.8f);
  m.textures[TextureSlot::base_color].index = 0;
  const std::uint32_t id = add_material(s, m);
  add_quad(s, -20, 20, 0, id);
  s.meshes.back().colors.assign(4, glm::vec4(1, 1, 1, 0.5f));
  Texture t = grey_texture(1, 1, {1, 0.5f}, kNearest);  // grey + alpha: (1, 0.5)
  t.channels = 2;
  s.textures.push_back(t);
  const double a = 0.8 * 0.5 * 0.5;
  expect_pixel(s, 8, 8, a * glm::dvec3(1) + (1 - a) * glm::dvec3(kBackground));
}

// MASK: a 4 x 4 texture whose texel (i, j) has alpha (i + 4 j) / 15 on a
// quad filling the image (texel (i, j) on pixels [4i, 4i + 4) x [4j, 4j + 4));
// a pixel shows the quad's E where alpha >= cutoff, else the opaque green
// quad behind it (the cut pixels wrote no depth).
TEST(AlphaRender, MaskCutoffPerTexel) {
  for (float cutoff : {0.5f, 0.25f}) {
    Scene s = blend_scene();
    add_quad(s, -20, 20, -0.5f, add_material(s, emissive({0, 1, 0})));
    Material m = emissive({1, 0, 1});
    m.alpha_mode = AlphaMode::mask;
    m.alpha_cutoff = cutoff;
    m.textures[TextureSlot::base_color].index = 0;
    const std::uint32_t id = add_material(s, m);
    add_triangles(s, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}, id, ShadingMode::phong);
    s.meshes.back().uv0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    std::vector<float> texels;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) texels.insert(texels.end(), {1, float(i + 4 * j) / 15});
    Texture t = grey_texture(4, 4, texels, kNearest);
    t.channels = 2;
    s.textures.push_back(t);
    const Image image = render(s, {1});
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const bool kept = double(x / 4 + 4 * (y / 4)) / 15 >= cutoff;
        EXPECT_EQ(image.at(x, y), kept ? glm::vec3(1, 0, 1) : glm::vec3(0, 1, 0)) << x << "," << y << " " << cutoff;
      }
  }
}

// A base colour texture under a white light shining straight at the quad
// (n.l = 1, k_d = 1, no ambient or specular): Phong lights each pixel with
// k_d x texel, flat and Gouraud modulate their lit colour 1 by the texel
// (GL_MODULATE); all three show texel (floor(x / 4), floor(y / 4)) exactly.
TEST(AlphaRender, BaseColourTextureInEveryShadingMode) {
  for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
    Scene s = pixel_scene(kSize);
    Light l;
    l.direction = {0, 0, -1};
    s.lights.push_back(l);
    s.materials.push_back(testing::textured_diffuse());
    testing::add_textured_quad(s, 0, mode);
    std::vector<float> texels;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) texels.push_back(float(1 + i + 4 * j) / 16);
    s.textures.push_back(grey_texture(4, 4, texels, kNearest));
    const Image image = render(s, {1});
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        ASSERT_FLOAT_EQ(image.at(x, y).x, float(1 + x / 4 + 4 * (y / 4)) / 16) << int(mode) << " " << x << "," << y;
  }
}

}  // namespace
}  // namespace valgus
