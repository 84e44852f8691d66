// Scene-file materials whose colours and factors name texture files
// (docs/scene-format.md, "Textures"): the texel a pixel shows against the
// sRGB formula, and one-line errors naming the JSON key and the file.
#include "scene/scene_test_util.h"
#include "texture/image_writers.h"

#include <valgus/render.h>
#include <valgus/scene_io.h>

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>

namespace valgus {
namespace {

std::string png_bytes(int w, int h, int type, const std::vector<std::uint16_t>& samples) {
  const std::vector<std::uint8_t> b = write_test_png(w, h, type, 8, samples);
  return std::string(b.begin(), b.end());
}

// The quad [-1, 1]^2 on z = 0 seen head-on by a 90-degree camera from
// (0, 0, 1) (pixel (X, Y) of the 8 x 8 image at uv = (X, Y) / 8), lit
// straight on by a white directional light: n.l = 1, no ambient.
std::string quad_scene(const std::string& material, const std::string& object_extra = "") {
  return R"({"image": {"width": 8, "height": 8},
  "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fov_y": 90, "near": 0.1, "far": 10},
  "lights": [{"type": "directional", "direction": [0, 0, -1], "color": [1, 1, 1]}],
  "materials": {"wood": )" + material + R"(},
  "objects": [{"material": "wood", "shading": "phong", )" + object_extra + R"("mesh": {
    "positions": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], "triangles": [[0, 1, 2], [0, 2, 3]],
    "uvs": [[0, 1], [1, 1], [1, 0], [0, 0]]}}]})";
}

double srgb_decode(int code) {
  const double c = code / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// A 2 x 2 RGB texture, NEAREST: pixel (X, Y) shows texel (X / 4, Y / 4),
// sRGB-decoded, times the factor [0.5, 1, 1], times L n.l = 1.
TEST(SceneTextures, DiffuseTextureInAPhongMaterial) {
  test::TempDir dir;
  const std::vector<std::uint16_t> codes = {200, 10, 60, 30, 128, 255, 0, 90, 180, 255, 255, 255};
  dir.write("wood.png", png_bytes(2, 2, PNG_COLOR_TYPE_RGB, codes));
  const std::string path = dir.write(
      "scene.json",
      quad_scene(R"({"diffuse": {"texture": "wood.png", "factor": [0.5, 1, 1], "filter": "nearest"}, "ambient": [0, 0, 0]})"));
  const Scene scene = load_scene(path);
  ASSERT_EQ(scene.textures.size(), 1u);
  const Image image = render(scene, {1});
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const int texel = (x / 4) + 2 * (y / 4);
      const double factor[3] = {0.5, 1, 1};
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(image.at(x, y)[c], factor[c] * srgb_decode(codes[3 * texel + c]), 1e-5) << x << "," << y;
    }
}

// gltf-pbr: base_color and one metallic-roughness texture named by both
// factors (G = roughness, B = metallic); the same file and sampler is
// decoded once per encoding.
TEST(SceneTextures, GltfPbrTexturesShareOneFile) {
  test::TempDir dir;
  dir.write("c.png", png_bytes(1, 1, PNG_COLOR_TYPE_RGB, {255, 128, 0}));
  const std::string path = dir.write(
      "scene.json", quad_scene(R"({"model": "gltf-pbr", "base_color": {"texture": "c.png"},
        "metallic": {"texture": "c.png", "factor": 0.5}, "roughness": {"texture": "c.png"}})"));
  const Scene scene = load_scene(path);
  const Material& m = scene.materials[0];
  EXPECT_EQ(scene.textures.size(), 2u);  // sRGB for the colour, linear for the data
  EXPECT_FLOAT_EQ(m.metallic, 0.5f);
  EXPECT_FLOAT_EQ(m.roughness, 1.0f);
  EXPECT_EQ(m.base_color, glm::vec3(1));
  EXPECT_EQ(scene.textures[m.textures[TextureSlot::base_color].index].encoding, TextureEncoding::srgb);
  EXPECT_EQ(scene.textures[m.textures[TextureSlot::metallic_roughness].index].encoding, TextureEncoding::linear);
}

TEST(SceneTextures, SceneTextureErrors) {
  test::TempDir dir;
  dir.write("ok.png", png_bytes(1, 1, PNG_COLOR_TYPE_GRAY, {7}));
  dir.write("bad.png", png_bytes(1, 1, PNG_COLOR_TYPE_GRAY, {7}).substr(0, 20));
  const auto fails = [&](const std::string& material, std::initializer_list<std::string> fragments,
                         const std::string& extra = "") {
    const std::string path = dir.write("s.json", quad_scene(material, extra));
    test::error_of([&] { load_scene(path); }, fragments);
  };
  fails(R"({"diffuse": {"texture": "none.png"}})", {"s.json: materials.wood.diffuse.texture: ", "none.png: no such file"});
  fails(R"({"diffuse": {"texture": "bad.png"}})", {"materials.wood.diffuse.texture", "bad.png: corrupt PNG"});
  fails(R"({"diffuse": {"texture": "../ok.png"}})", {"materials.wood.diffuse.texture", "leaves the folder"});
  fails(R"({"diffuse": {"texture": "ok.png", "wrap": "tile"}})",
        {"materials.wood.diffuse.wrap: unknown wrap \"tile\" (expected one of: repeat, clamp, mirror)"});
  fails(R"({"diffuse": {"texture": "ok.png", "texcoord": 2}})", {"materials.wood.diffuse.texcoord: must be 0 or 1"});
  fails(R"({"diffuse": {"texture": "ok.png", "scale": 2}})", {"materials.wood.diffuse.scale: unknown key"});
  fails(R"({"diffuse": {"factor": [1, 1, 1]}})", {"materials.wood.diffuse", "texture"});
  fails(R"({"model": "gltf-pbr", "metallic": {"texture": "ok.png", "factor": 2}})",
        {"materials.wood.metallic.factor: must be in [0, 1], got 2"});
  fails(R"({"diffuse": {"texture": "ok.png", "texcoord": 1}})",
        {"objects[0].material: material \"wood\" has a baseColor texture on TEXCOORD_1, which this object's mesh does not have"});
}

}  // namespace
}  // namespace valgus
