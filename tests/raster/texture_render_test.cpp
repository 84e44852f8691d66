// Textures through the whole rasterizer, against values worked out by hand:
// where a texel lands on screen for a quad viewed head-on (pixel_scene's
// affine map), KHR_texture_transform's matrix applied to a pixel's UV, and a
// textured sphere's pixels against the glTF BRDF evaluated in double with
// the texel the pixel's exact UV falls in (sRGB decoded by the formula); and
// a uniform texture against the same constant colour untextured.
#include "raster/pixel_scene.h"
#include "raster/sphere_scene.h"
#include "texture/texture_test_util.h"

#include <valgus/render.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace valgus {
namespace {

constexpr Sampler kNearest = {TextureWrap::repeat, TextureWrap::repeat, MagFilter::nearest, MinFilter::nearest};

// The quad [-1, 1]^2 on z = 0 fills pixel_scene's whole image; its
// TEXCOORD_0 is (u, v) = ((x + 1) / 2, (1 - y) / 2), so the image's pixel
// (X, Y) in window units sits at uv = (X / size, Y / size).
Scene textured_quad(int size, Texture texture, const TextureTransform& transform = {}) {
  Scene s = testing::pixel_scene(size);
  // Shows exactly E times the emissive texel: no light, no ambient.
  Material m = testing::emissive({1, 1, 1});
  m.textures[TextureSlot::emissive].index = 0;
  m.textures[TextureSlot::emissive].transform = transform;
  s.materials.push_back(m);
  s.textures.push_back(std::move(texture));
  testing::add_triangles(s, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}, 0,
                         ShadingMode::phong);
  s.meshes[0].uv0 = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  return s;
}

// Texel (i, j) of a w x h grey texture holds 1 + i + w j: each one names itself.
Texture numbered(int w, int h, const Sampler& sampler) {
  std::vector<float> texels;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) texels.push_back(float(1 + i + w * j));
  return grey_texture(w, h, texels, sampler);
}

// A 32 x 32 texture on a 32 x 32 image: texel (i, j)'s centre
// ((i + 1/2) / 32, (j + 1/2) / 32) is pixel (i, j)'s centre, so even bilinear
// magnification and trilinear minification (lambda = log2 1 = 0) return the
// texel itself, and the top row of the image (v = 0) is the image's first row.
TEST(TextureRender, TexelCentresLandOnPixelCentres) {
  const Sampler trilinear = {TextureWrap::repeat, TextureWrap::repeat, MagFilter::linear,
                             MinFilter::linear_mipmap_linear};
  const Image image = render(textured_quad(32, numbered(32, 32, trilinear)), {1});
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) ASSERT_NEAR(image.at(x, y).x, 1 + x + 32 * y, 1e-3) << x << "," << y;
}

// A map that reads TEXCOORD_1: the quad's second UV set mirrors the first
// (u1 = 1 - u0), so pixel (x, y) shows texel (31 - x, y); its centre is
// again a texel centre, and |du1/dx| = 1/32 keeps lambda = 0.
TEST(TextureRender, SecondUvSetReadWhereTheMapAsksForIt) {
  const Sampler trilinear = {TextureWrap::repeat, TextureWrap::repeat, MagFilter::linear,
                             MinFilter::linear_mipmap_linear};
  Scene s = textured_quad(32, numbered(32, 32, trilinear));
  s.meshes[0].uv1 = {{1, 1}, {0, 1}, {0, 0}, {1, 0}};
  s.materials[0].textures[TextureSlot::emissive].texcoord = 1;
  const Image image = render(s, {1});
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) ASSERT_NEAR(image.at(x, y).x, 1 + (31 - x) + 32 * y, 1e-3) << x << "," << y;
}

// A 4 x 4 texture magnified 8 times with NEAREST: pixel (x, y) shows texel
// (floor(x / 8), floor(y / 8)) (no pixel centre lies on a texel edge).
TEST(TextureRender, NearestMagnificationByEight) {
  const Image image = render(textured_quad(32, numbered(4, 4, kNearest)), {1});
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) ASSERT_EQ(image.at(x, y).x, float(1 + x / 8 + 4 * (y / 8))) << x << "," << y;
}

// The same with 4x multisampling and with 2 x 2 supersampling. MSAA: the
// quad's diagonal splits the samples of the pixels it crosses between its
// two triangles; each is shaded once at the pixel centre, on the same UV
// plane, so both give the pixel's texel and the weights k/4 + (4 - k)/4 add
// back to it exactly. SSAA: the 4 fine pixels of a pixel lie in its texel
// (texel edges fall on every 8th pixel edge).
TEST(TextureRender, NearestMagnificationMultisampledAndSupersampled) {
  for (const auto& [msaa, ssaa] : {std::pair{4, 1}, std::pair{1, 2}}) {
    Scene s = textured_quad(32, numbered(4, 4, kNearest));
    s.msaa = msaa, s.ssaa = ssaa;
    const Image image = render(s, {1});
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x)
        ASSERT_EQ(image.at(x, y).x, float(1 + x / 8 + 4 * (y / 8))) << msaa << "x, " << ssaa << "^2: " << x << "," << y;
  }
}

// KHR_texture_transform with offset (0.25, 0.5), rotation pi/2, scale 2:
// uv' = offset + R S uv with R (u, v) = (cos r u + sin r v, -sin r u + cos r v),
// so uv' = (0.25 + 2 v, 0.5 - 2 u), then REPEAT and NEAREST on the 4 x 4
// texture. 4 u' = 1 + (2 Y + 1) / 8 and 4 v' = 2 - (2 X + 1) / 8 are never
// integers, so no pixel sits on a texel edge.
TEST(TextureRender, TextureTransformInARender) {
  TextureTransform t;
  t.offset = {0.25f, 0.5f};
  t.rotation = float(std::numbers::pi / 2);
  t.scale = {2, 2};
  const Image image = render(textured_quad(32, numbered(4, 4, kNearest), t), {1});
  const auto texel = [](double c) {  // REPEAT: the index of floor(4 c) mod 4
    const int i = int(std::floor(4 * c)) % 4;
    return i < 0 ? i + 4 : i;
  };
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const double u = (x + 0.5) / 32, v = (y + 0.5) / 32;
      const int i = texel(0.25 + 2 * v), j = texel(0.5 - 2 * u);
      ASSERT_EQ(image.at(x, y).x, float(1 + i + 4 * j)) << x << "," << y;
    }
}

// IEC 61966-2-1, written out here: code / 255 to linear light.
double srgb_decode(int code) {
  const double c = code / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// An 8 x 4 baseColor texture (sRGB codes) and an 8 x 4 metallicRoughness
// texture (G = roughness, B = metallic codes) on the sphere's
// (u, v) = (phi / 2 pi, theta / pi), NEAREST: each pixel whose exact UV lies
// well inside a texel must equal L (n.l) f(n, l, v) for the glTF BRDF with
// base = factor x decoded texel, roughness and metallic = factor x code / 255.
TEST(TextureRender, TexturedSphereAgainstTheBrdfByHand) {
  using namespace testing;
  const auto base_code = [](int i, int j, int c) { return (37 * i + 61 * j + 90 * c + 40) % 256; };
  const auto roughness_code = [](int i, int j) { return 90 + 20 * i + 5 * j; };
  const auto metallic_code = [](int i, int j) { return (i + j) % 2 ? 255 : 30 * j; };
  DecodedImage base, mr;
  base.width = mr.width = 8;
  base.height = mr.height = 4;
  base.channels = 4, mr.channels = 3;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 8; ++i) {
      for (int c = 0; c < 3; ++c) base.samples.push_back(std::uint8_t(base_code(i, j, c)));
      base.samples.push_back(255);
      mr.samples.insert(mr.samples.end(), {0, std::uint8_t(roughness_code(i, j)), std::uint8_t(metallic_code(i, j))});
    }
  Material m;
  m.model = ReflectionModel::gltf_pbr;
  m.ambient = glm::vec3(0);
  m.base_color = {0.9f, 0.8f, 1.0f};
  m.metallic = 1, m.roughness = 0.9f;
  m.textures[TextureSlot::base_color].index = 0;
  m.textures[TextureSlot::metallic_roughness].index = 1;
  Scene s = sphere_scene(m);
  s.textures.push_back(make_texture(base, TextureEncoding::srgb, kNearest, "base"));
  s.textures.push_back(make_texture(mr, TextureEncoding::linear, kNearest, "mr"));
  const Image image = render(s, {1});
  int checked = 0;
  for (int y = 4; y < kSphereImage; y += 3)
    for (int x = 4; x < kSphereImage; x += 3) {
      const auto p = sphere_hit(x, y);
      if (!p || glm::dot(*p, glm::normalize(kSphereEye - *p)) < 0.3) continue;
      const dvec3 n = *p, v = glm::normalize(kSphereEye - *p), l = -kSphereLightDirection;
      double phi = std::atan2(-n.z, n.x);
      if (phi < 0) phi += 2 * kPi;
      const double su = 8 * phi / (2 * kPi), sv = 4 * std::acos(n.y) / kPi;
      // Well inside one texel: the tessellation moves UVs by far less.
      const auto inside = [](double t) { return std::abs(t - std::round(t)) > 0.08; };
      if (!inside(su) || !inside(sv)) continue;
      const int i = int(su), j = int(sv);
      const dvec3 albedo(0.9 * srgb_decode(base_code(i, j, 0)), 0.8 * srgb_decode(base_code(i, j, 1)),
                         1.0 * srgb_decode(base_code(i, j, 2)));
      const double roughness = 0.9 * roughness_code(i, j) / 255.0, metallic = metallic_code(i, j) / 255.0;
      const double n_dot_l = glm::dot(n, l);
      const dvec3 want = n_dot_l > 0 ? kSphereLightColor * n_dot_l * gltf_pbr_brdf(albedo, metallic, roughness, n, l, v)
                                     : dvec3(0);
      const glm::vec3 got = image.at(x, y);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], want[c], 0.01 * want[c] + 2e-4) << "pixel " << x << "," << y << " texel " << i << "," << j;
      ++checked;
    }
  EXPECT_GT(checked, 150);
}

// A baseColor texture whose texels all hold one code is the material with
// that code's decoded colour as its factor: the textured sphere (maps
// sampled and combined in lanes, per-point materials) must light every
// pixel as the untextured one (one material for the batch), to float
// rounding. (This catches a textured normal that is interpolated but not
// made unit length: on this sphere that is off by about 1e-4.)
TEST(TextureRender, UniformTextureLightsAsItsColour) {
  using namespace testing;
  DecodedImage uniform;
  uniform.width = uniform.height = 4, uniform.channels = 4;
  for (int k = 0; k < 16; ++k) uniform.samples.insert(uniform.samples.end(), {200, 120, 40, 255});
  Material textured;
  textured.model = ReflectionModel::gltf_pbr;
  textured.ambient = glm::vec3(0);
  textured.metallic = 0.3f, textured.roughness = 0.6f;
  textured.textures[TextureSlot::base_color].index = 0;
  Material plain = textured;
  plain.textures[TextureSlot::base_color].index = -1;
  plain.base_color = {srgb_code_to_linear(200, 255), srgb_code_to_linear(120, 255), srgb_code_to_linear(40, 255)};
  Scene a = sphere_scene(textured);
  a.textures.push_back(make_texture(uniform, TextureEncoding::srgb, Sampler{}, "uniform"));
  const Image got = render(a, {1}), want = render(sphere_scene(plain), {1});
  int lit = 0;
  for (int y = 0; y < kSphereImage; ++y)
    for (int x = 0; x < kSphereImage; ++x)
      for (int c = 0; c < 3; ++c) {
        const float w = want.at(x, y)[c];
        EXPECT_NEAR(got.at(x, y)[c], w, 1e-5f * w + 1e-7f) << x << "," << y << " channel " << c;
        lit += w > 0.01f;
      }
  EXPECT_GT(lit, 3000);
}

}  // namespace
}  // namespace valgus
