// Issue 9 for textures: the memory a texture will hold (codes, float texels,
// mip chain) is charged against --max-memory from its header, before its
// samples are allocated, and a glTF image or MTL map outside the model's
// folder is refused unless --allow-outside-paths. Files written here.
#include "image/height_png.h"
#include "scene/mesh_file.h"
#include "scene/scene_test_util.h"
#include "texture/image_header.h"
#include "texture/image_writers.h"

#include <valgus/scene_io.h>
#include <valgus/texture.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <png.h>
#include <zlib.h>

#include <fstream>
#include <iterator>

namespace valgus {
namespace {

using nlohmann::json;

std::string as_string(const std::vector<std::uint8_t>& v) { return std::string(v.begin(), v.end()); }

void put32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xff);
}

// A PNG that stops right after the header of its first IDAT chunk: libpng
// reads the whole header (IHDR) from it and fails only when it reads the
// image data. A check made from the header therefore fires; one made after
// decoding would report the truncation instead.
std::string png_header_only(std::uint32_t width, std::uint32_t height, int color_type) {
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string ihdr = "IHDR";
  put32(ihdr, width);
  put32(ihdr, height);
  ihdr += {8, static_cast<char>(color_type), 0, 0, 0};  // 8 bits, deflate, adaptive filters, no interlace
  put32(png, 13);
  png += ihdr;
  put32(png, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(ihdr.data()), ihdr.size())));
  put32(png, 1000);
  png += "IDAT";
  return png;
}

json square_gltf() {
  std::ifstream in(test::data_file("cli/square.gltf"));
  return json::parse(in);
}

std::string square_bin() {
  std::ifstream in(test::data_file("cli/square.bin"), std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The square with a material whose base colour is the image at `uri`.
std::string write_textured_square(const test::TempDir& dir, const std::string& name, const std::string& uri) {
  dir.write("model/square.bin", square_bin());
  json doc = square_gltf();
  doc["images"] = json::array({{{"uri", uri}}});
  doc["textures"] = json::array({{{"source", 0}}});
  doc["materials"] = json::array({{{"name", "Tex"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
  return dir.write("model/" + name, doc.dump());
}

TEST(TextureMemory, BytesOfTheMipChainLevelByLevel) {
  Sampler mipmapped;  // glTF's default: trilinear
  Sampler flat;
  flat.min = MinFilter::linear;
  // 8-bit images keep rgba8 codes, 4 bytes a texel whatever the channels;
  // with a chain, their float level 0 (channels x 4 bytes a texel) is held
  // while it is built. 4 x 4 RGBA: levels of 16, 4 and 1 texels.
  EXPECT_EQ(texture_bytes({4, 4, 4, 8}, mipmapped), (16u + 4 + 1) * 4 + 16 * 16);
  EXPECT_EQ(texture_bytes({4, 4, 4, 8}, flat), 16u * 4);
  // 16-bit images become floats: 4 floats of 4 bytes each.
  EXPECT_EQ(texture_bytes({4, 4, 4, 16}, mipmapped), (16u + 4 + 1) * 16);
  EXPECT_EQ(texture_bytes({4, 4, 1, 16}, flat), 16u * 4);
  // 16384 x 1 grey: 16384 + 8192 + ... + 1 = 32767 texels, twice level 0
  // (a 4/3 bound would be wrong here).
  EXPECT_EQ(texture_bytes({16384, 1, 1, 8}, mipmapped), 32767u * 4 + 16384 * 4);
  // 5 x 3: 15, then 2 x 1, then 1 x 1 (floor, never below 1); RGB in 4 bytes.
  EXPECT_EQ(texture_bytes({5, 3, 3, 8}, mipmapped), (15u + 2 + 1) * 4 + 15 * 12);
  EXPECT_EQ(texture_bytes({5, 3, 3, 16}, mipmapped), (15u + 2 + 1) * 12);
  EXPECT_EQ(decoded_image_bytes({5, 3, 3, 16}), 90u);
}

TEST(TextureMemory, HeaderCheckSeesTheDeliveredChannelsBeforeDecoding) {
  // A palette image with tRNS arrives as RGBA: 4 channels of 8 bits.
  const std::vector<std::uint8_t> palette = {255, 0, 0, 0, 255, 0};
  const std::vector<std::uint8_t> png = write_test_png(2, 1, PNG_COLOR_TYPE_PALETTE, 8, {0, 1}, palette, {128, 255});
  ImageHeader seen;
  const DecodedImage image =
      decode_image(png.data(), png.size(), "p.png", [&](const ImageHeader& h) { seen = h; });
  EXPECT_EQ(seen.width, 2);
  EXPECT_EQ(seen.height, 1);
  EXPECT_EQ(seen.channels, 4);
  EXPECT_EQ(seen.bit_depth, 8);
  EXPECT_EQ(image.samples.size(), decoded_image_bytes(seen));
  const std::vector<std::uint8_t> jpeg = write_test_jpeg(8, 8, 1, std::vector<std::uint8_t>(64, 7));
  decode_image(jpeg.data(), jpeg.size(), "g.jpg", [&](const ImageHeader& h) { seen = h; });
  EXPECT_EQ(seen.channels, 1);
  EXPECT_EQ(seen.width, 8);
  // A check that refuses stops the decoder with its own message, from the
  // header of a file that holds no image data at all.
  const std::string head = png_header_only(100, 50, PNG_COLOR_TYPE_RGB);
  test::error_of([&] {
    decode_image(reinterpret_cast<const std::uint8_t*>(head.data()), head.size(), "h.png",
                 [](const ImageHeader& h) {
                   throw Error("refused " + std::to_string(h.width) + " x " + std::to_string(h.height) + " x " +
                               std::to_string(h.channels));
                 });
  }, {"refused 100 x 50 x 3"});
}

// 4096 x 4096 RGBA announced by a 60-byte file: codes 64 MiB, rgba8 level 0
// 64 MiB, its mip chain (4^-1 + 4^-2 + ... of it) 21.3 MiB more, the float
// level 0 the chain is built from 256 MiB: 405.3 MiB, refused under a
// 128 MiB limit from the header alone.
TEST(TextureMemory, GltfTextureBeyondTheMemoryLimitFromItsHeader) {
  test::TempDir dir;
  dir.write("model/big.png", png_header_only(4096, 4096, PNG_COLOR_TYPE_RGBA));
  const std::string path = write_textured_square(dir, "s.gltf", "big.png");
  LoadOptions limit;
  limit.max_memory = 128ull << 20;
  test::error_of([&] { read_mesh_file(path, limit); },
                 {path + ": material \"Tex\": ", "big.png: a 4096 x 4096 image with 4 channels: loading would need about 405.3",
                  "more than the memory limit of 128.0 MiB (--max-memory)"});
  // With room for it, the same file gets as far as its (missing) pixels.
  limit.max_memory = 1ull << 30;
  test::error_of([&] { read_mesh_file(path, limit); }, {"big.png: corrupt PNG: "});
}

// Textures add up: two 256 x 256 RGBA images cost 256 KiB of codes,
// 4 x 87381 bytes = 341.3 KiB of rgba8 texels and 1 MiB of float level 0
// while the chain is built, each (1.58 MiB); both fit 4 MiB, the second
// does not fit 2.5 MiB.
TEST(TextureMemory, TexturesOfOneFileAddUp) {
  test::TempDir dir;
  const std::string png = as_string(write_test_png(256, 256, PNG_COLOR_TYPE_RGBA, 8, std::vector<std::uint16_t>(256 * 256 * 4, 7)));
  dir.write("model/a.png", png);
  dir.write("model/b.png", png);
  dir.write("model/square.bin", square_bin());
  json doc = square_gltf();
  doc["images"] = json::array({{{"uri", "a.png"}}, {{"uri", "b.png"}}});
  doc["textures"] = json::array({{{"source", 0}}, {{"source", 1}}});
  doc["materials"] = json::array({{{"name", "Two"},
                                   {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
                                   {"emissiveTexture", {{"index", 1}}}}});
  const std::string path = dir.write("model/two.gltf", doc.dump());
  LoadOptions limit;
  limit.max_memory = 4ull << 20;
  EXPECT_EQ(read_mesh_file(path, limit).textures.size(), 2u);
  limit.max_memory = 5ull << 19;
  test::error_of([&] { read_mesh_file(path, limit); }, {"emissive", "b.png: a 256 x 256 image with 4 channels"});
}

// Height maps read through the same decoder: the size and the colour type
// are refused from the header (files with no image data at all), the
// limit is 4096 per side.
TEST(HeightMapPng, RefusedFromTheHeader) {
  test::TempDir dir;
  const std::string wide = dir.write("wide.png", png_header_only(5000, 10, PNG_COLOR_TYPE_GRAY));
  test::error_of([&] { read_height_png(wide, 1u << 20); },
                 {wide + ": a height map must be 2 to 4096 pixels on each side, got 5000 x 10"});
  const std::string colour = dir.write("rgb.png", png_header_only(4, 4, PNG_COLOR_TYPE_RGB));
  test::error_of([&] { read_height_png(colour, 1u << 20); }, {colour + ": a height map must be a grayscale PNG"});
  const std::string fine = dir.write("grey.png", png_header_only(4, 4, PNG_COLOR_TYPE_GRAY));
  test::error_of([&] { read_height_png(fine, 1u << 20); }, {fine + ": corrupt PNG: "});
}

// The texture loader reads only what the file-access policy allows
// (file_access.h): "../x.png" is refused, and read with --allow-outside-paths.
TEST(TextureFileAccess, GltfImageOutsideTheFolder) {
  test::TempDir dir;
  dir.write("x.png", as_string(write_test_png(2, 1, PNG_COLOR_TYPE_RGB, 8, {1, 2, 3, 4, 5, 6})));
  const std::string path = write_textured_square(dir, "s.gltf", "../x.png");
  test::error_of([&] { read_mesh_file(path); },
                 {path + ": images[0].uri: \"../x.png\" leaves the folder of", "(--allow-outside-paths allows it)"});
  LoadOptions allow;
  allow.allow_outside_paths = true;
  const MeshFile f = read_mesh_file(path, allow);
  ASSERT_EQ(f.textures.size(), 1u);
  EXPECT_EQ(f.textures[0].width, 2);
  EXPECT_EQ(f.textures[0].height, 1);
  EXPECT_EQ(f.textures[0].channels, 3);
}

TEST(TextureFileAccess, MtlMapOutsideTheFolder) {
  test::TempDir dir;
  dir.write("x.png", as_string(write_test_png(1, 1, PNG_COLOR_TYPE_GRAY, 8, {9})));
  dir.write("model/m.mtl", "newmtl red\nKd 1 0 0\nmap_Kd ../x.png\n");
  const std::string path = dir.write("model/a.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                                    "usemtl red\nf 1/1 2/2 3/3\n");
  test::error_of([&] { read_mesh_file(path); }, {":3: map_Kd: \"../x.png\" leaves the folder of"});
  LoadOptions allow;
  allow.allow_outside_paths = true;
  const MeshFile f = read_mesh_file(path, allow);
  ASSERT_EQ(f.textures.size(), 1u);
  EXPECT_EQ(f.textures[0].channels, 1);
}

}  // namespace
}  // namespace valgus
