// Vertex attributes and material textures from glTF, OBJ+MTL and PLY files
// the test writes itself (values chosen here), the stored MikkTSpace
// tangents of the Khronos NormalTangentMirrorTest against ours, and the
// errors for missing or unusable textures.
#include "scene/mesh_file.h"
#include "scene/scene_meshes.h"
#include "scene/scene_test_util.h"
#include "texture/image_writers.h"

#include <valgus/image.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <png.h>

#include <cstring>
#include <fstream>
#include <iterator>

namespace valgus {
namespace {

using nlohmann::json;

std::string base64(const std::string& bytes) {
  const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 0; k < 4; ++k) out += k <= 1 || i + k - 1 < bytes.size() ? alphabet[v >> (18 - 6 * k) & 63] : '=';
  }
  return out;
}

template <typename T>
void append(std::string& bin, const std::vector<T>& values) {
  bin.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  bin.append((4 - bin.size() % 4) % 4, '\0');
}

std::string as_string(const std::vector<std::uint8_t>& v) { return std::string(v.begin(), v.end()); }

// 2 x 1 RGBA: codes (255, 128, 0, 255) and (0, 64, 255, 128).
const std::vector<std::uint16_t> kColourCodes = {255, 128, 0, 255, 0, 64, 255, 128};
std::string colour_png() { return as_string(write_test_png(2, 1, PNG_COLOR_TYPE_RGBA, 8, kColourCodes)); }
std::string grey_png() { return as_string(write_test_png(1, 1, PNG_COLOR_TYPE_GRAY, 8, {200})); }

// The unit quad facing +z: TEXCOORD_0 upright (u = x, v = 1 - y),
// TEXCOORD_1 mirrored (u = 1 - x), COLOR_0 as normalised unsigned bytes, and
// a material using every glTF texture slot.
json quad_gltf(std::string& bin) {
  const std::size_t image_at = 0;
  bin = colour_png();
  bin.append((4 - bin.size() % 4) % 4, '\0');
  const std::size_t image_length = colour_png().size();
  const std::size_t at_pos = bin.size();
  append(bin, std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  const std::size_t at_nrm = bin.size();
  append(bin, std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
  const std::size_t at_uv0 = bin.size();
  append(bin, std::vector<float>{0, 1, 1, 1, 1, 0, 0, 0});
  const std::size_t at_uv1 = bin.size();
  append(bin, std::vector<float>{1, 1, 0, 1, 0, 0, 1, 0});
  const std::size_t at_col = bin.size();
  append(bin, std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 255, 51, 102, 153, 0});
  const std::size_t at_idx = bin.size();
  append(bin, std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3});
  json doc;
  doc["asset"] = {{"version", "2.0"}};
  doc["extensionsUsed"] = {"KHR_texture_transform"};  // glTF 2.0 §3.12: every extension the file uses
  doc["buffers"] = json::array({{{"byteLength", bin.size()}}});
  const auto view = [&](std::size_t offset, std::size_t length) {
    return json{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
  };
  doc["bufferViews"] = json::array({view(image_at, image_length), view(at_pos, 48), view(at_nrm, 48), view(at_uv0, 32),
                                    view(at_uv1, 32), view(at_col, 16), view(at_idx, 12)});
  doc["accessors"] = json::array({
      {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
      {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
      {{"bufferView", 3}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
      {{"bufferView", 4}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
      {{"bufferView", 5}, {"componentType", 5121}, {"normalized", true}, {"count", 4}, {"type", "VEC4"}},
      {{"bufferView", 6}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}},
  });
  doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1},
      {"TEXCOORD_0", 2}, {"TEXCOORD_1", 3}, {"COLOR_0", 4}}}, {"indices", 5}, {"material", 0}}})}}});
  doc["nodes"] = json::array({{{"mesh", 0}}});
  doc["scenes"] = json::array({{{"nodes", {0}}}});
  doc["scene"] = 0;
  doc["images"] = json::array({{{"bufferView", 0}, {"mimeType", "image/png"}},
                               {{"uri", "data:image/png;base64," + base64(grey_png())}}});
  doc["samplers"] = json::array({{{"magFilter", 9728}, {"minFilter", 9986}, {"wrapS", 33071}, {"wrapT", 33648}}});
  doc["textures"] = json::array({{{"source", 0}, {"sampler", 0}}, {{"source", 1}}, {{"source", 0}}});
  doc["materials"] = json::array({{
      {"name", "Quad"},
      {"pbrMetallicRoughness",
       {{"baseColorTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform",
           {{"offset", {0.5, 0.25}}, {"rotation", 0.5}, {"scale", {2, 3}}}}}}}},
        {"metallicRoughnessTexture", {{"index", 1}}}}},
      {"normalTexture", {{"index", 1}, {"texCoord", 1}, {"scale", 0.7}}},
      {"occlusionTexture", {{"index", 1}, {"strength", 0.3}}},
      {"emissiveTexture", {{"index", 2}}},
  }});
  return doc;
}

std::string write_quad(const test::TempDir& dir, const json& doc, const std::string& bin) {
  dir.write("quad.bin", bin);
  json d = doc;
  d["buffers"][0]["uri"] = "quad.bin";
  return dir.write("quad.gltf", d.dump(1));
}

std::size_t vertex_at(const Mesh& m, glm::vec3 p) {
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    if (m.positions[i] == p) return i;
  ADD_FAILURE() << "no vertex at " << p.x << "," << p.y << "," << p.z;
  return 0;
}

TEST(SceneTextures, GltfVertexAttributes) {
  test::TempDir dir;
  std::string bin;
  const MeshFile f = read_mesh_file(write_quad(dir, quad_gltf(bin), bin));
  const Mesh& m = f.mesh;
  ASSERT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.uv0.size(), 4u);
  ASSERT_EQ(m.uv1.size(), 4u);
  ASSERT_EQ(m.colors.size(), 4u);
  EXPECT_TRUE(m.tangents.empty());  // none in the file
  const std::size_t c = vertex_at(m, {1, 1, 0});
  EXPECT_EQ(m.uv0[c], glm::vec2(1, 0));  // glTF's own values, unflipped
  EXPECT_EQ(m.uv1[c], glm::vec2(0, 0));
  EXPECT_EQ(m.colors[vertex_at(m, {1, 0, 0})], glm::vec4(0, 1, 0, 128 / 255.0f));  // normalised: code / 255
  EXPECT_EQ(m.colors[vertex_at(m, {0, 1, 0})], glm::vec4(51 / 255.0f, 102 / 255.0f, 153 / 255.0f, 0));
}

TEST(SceneTextures, GltfMaterialTexturesAndSamplers) {
  test::TempDir dir;
  std::string bin;
  const MeshFile f = read_mesh_file(write_quad(dir, quad_gltf(bin), bin));
  ASSERT_EQ(f.material_textures.size(), 1u);
  const MaterialTextures& t = f.material_textures[0];
  // Texture 0 (sRGB), texture 1 (linear, used three times), texture 2 (sRGB).
  ASSERT_EQ(f.textures.size(), 3u);
  const TextureRef& base = t[TextureSlot::base_color];
  ASSERT_TRUE(base.present());
  EXPECT_EQ(base.texcoord, 0u);
  EXPECT_EQ(base.transform.offset, glm::vec2(0.5f, 0.25f));
  EXPECT_EQ(base.transform.rotation, 0.5f);
  EXPECT_EQ(base.transform.scale, glm::vec2(2, 3));
  const Texture& colour = f.textures[base.index];
  EXPECT_EQ(colour.encoding, TextureEncoding::srgb);
  EXPECT_EQ(colour.width, 2);
  EXPECT_EQ(colour.channels, 4);
  EXPECT_EQ(colour.sampler.mag, MagFilter::nearest);
  EXPECT_EQ(colour.sampler.min, MinFilter::nearest_mipmap_linear);
  EXPECT_EQ(colour.sampler.wrap_s, TextureWrap::clamp_to_edge);
  EXPECT_EQ(colour.sampler.wrap_t, TextureWrap::mirrored_repeat);
  EXPECT_EQ(colour.levels.size(), 2u);  // 2x1, 1x1
  EXPECT_EQ(colour.storage, TexelStorage::rgba8);  // an 8-bit PNG
  EXPECT_EQ(texel(colour, 0, 0, 0).y, srgb_code_to_linear(128, 255));
  EXPECT_EQ(texel(colour, 0, 1, 0).w, 128 / 255.0f);  // alpha, linear
  const TextureRef& normal = t[TextureSlot::normal];
  EXPECT_EQ(normal.texcoord, 1u);
  EXPECT_FLOAT_EQ(normal.scale, 0.7f);
  EXPECT_FLOAT_EQ(t[TextureSlot::occlusion].scale, 0.3f);
  EXPECT_EQ(t[TextureSlot::occlusion].index, normal.index);
  EXPECT_EQ(t[TextureSlot::metallic_roughness].index, normal.index);
  const Texture& grey = f.textures[normal.index];
  EXPECT_EQ(grey.encoding, TextureEncoding::linear);
  EXPECT_EQ(texel(grey, 0, 0, 0).x, 200 / 255.0f);
  // No sampler: repeat and the Sample Viewer's auto filtering.
  EXPECT_EQ(grey.sampler.wrap_s, TextureWrap::repeat);
  EXPECT_EQ(grey.sampler.min, MinFilter::linear_mipmap_linear);
  const TextureRef& emissive = t[TextureSlot::emissive];
  EXPECT_NE(emissive.index, base.index);  // texture 2: same image, its own sampler (none)
  EXPECT_EQ(f.textures[emissive.index].encoding, TextureEncoding::srgb);
  EXPECT_FALSE(t[TextureSlot::specular].present());
}

TEST(SceneTextures, TangentsGeneratedForTheNormalMapsUvSet) {
  test::TempDir dir;
  std::string bin;
  MeshFile f = read_mesh_file(write_quad(dir, quad_gltf(bin), bin));
  const Mesh m = scene_mesh(std::move(f), NormalRecipe{}, nullptr, false);
  ASSERT_EQ(m.tangents.size(), m.positions.size());
  ASSERT_EQ(m.uv0.size(), m.positions.size());
  // The normal map reads TEXCOORD_1, mirrored (u = 1 - x): tangent -x, w = -1.
  for (const glm::vec4& t : m.tangents) {
    EXPECT_NEAR(t.x, -1.0f, 1e-6f);
    EXPECT_EQ(t.w, -1.0f);
  }
}

TEST(SceneTextures, JoinFileTexturesOffsetsTheIndices) {
  test::TempDir dir;
  std::string bin;
  MeshFile f = read_mesh_file(write_quad(dir, quad_gltf(bin), bin));
  Scene scene;
  scene.textures.resize(5);
  const std::vector<MaterialTextures> refs = join_file_textures(scene, f);
  EXPECT_EQ(scene.textures.size(), 8u);
  ASSERT_EQ(refs.size(), 1u);
  EXPECT_GE(refs[0][TextureSlot::base_color].index, 5);
  EXPECT_EQ(scene.textures[refs[0][TextureSlot::normal].index].encoding, TextureEncoding::linear);
}

// A file may require KHR_texture_transform (the Khronos SheenChair does): it
// loads, with the transform read, instead of being refused as unsupported.
TEST(SceneTextures, GltfRequiringTextureTransformLoads) {
  test::TempDir dir;
  std::string bin;
  json doc = quad_gltf(bin);
  doc["extensionsRequired"] = {"KHR_texture_transform"};
  const MeshFile f = read_mesh_file(write_quad(dir, doc, bin));
  ASSERT_EQ(f.material_textures.size(), 1u);
  const TextureRef& base = f.material_textures[0][TextureSlot::base_color];
  EXPECT_EQ(base.transform.offset, glm::vec2(0.5f, 0.25f));
  EXPECT_EQ(base.transform.scale, glm::vec2(2, 3));
}

TEST(SceneTextures, GltfTextureErrors) {
  test::TempDir dir;
  std::string bin;
  const json good = quad_gltf(bin);
  json missing = good;
  missing["images"][1] = {{"uri", "no%20such.png"}};
  test::error_of([&] { read_mesh_file(write_quad(dir, missing, bin)); },
                 {"quad.gltf: material \"Quad\": ", "no such.png: no such file"});
  json corrupt = good;
  corrupt["images"][1] = {{"uri", "bad.png"}};
  dir.write("bad.png", grey_png().substr(0, 30));
  test::error_of([&] { read_mesh_file(write_quad(dir, corrupt, bin)); }, {"material \"Quad\"", "bad.png: corrupt PNG"});
  json jpeg_as_png = good;
  dir.write("text.png", "just text");
  jpeg_as_png["images"][1] = {{"uri", "text.png"}};
  test::error_of([&] { read_mesh_file(write_quad(dir, jpeg_as_png, bin)); }, {"text.png: not a PNG or JPEG image"});
  json set2 = good;
  set2["materials"][0]["normalTexture"]["texCoord"] = 2;
  test::error_of([&] { read_mesh_file(write_quad(dir, set2, bin)); },
                 {"materials[0].normalTexture.texCoord", "TEXCOORD_2 is not supported"});
  json lacks = good;
  lacks["meshes"][0]["primitives"][0]["attributes"].erase("TEXCOORD_1");
  test::error_of([&] { read_mesh_file(write_quad(dir, lacks, bin)); },
                 {"quad.gltf: material \"Quad\": its normal texture reads TEXCOORD_1, which the mesh does not have"});
  json basisu = good;
  basisu["extensionsUsed"] = {"KHR_texture_basisu"};
  basisu["extensionsRequired"] = {"KHR_texture_basisu"};
  test::error_of([&] { read_mesh_file(write_quad(dir, basisu, bin)); },
                 {"quad.gltf: extensionsRequired[0]", "KHR_texture_basisu (KTX2/Basis textures) is not supported"});
  json draco = good;
  draco["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  test::error_of([&] { read_mesh_file(write_quad(dir, draco, bin)); },
                 {"KHR_draco_mesh_compression (Draco meshes) is not supported"});
  json no_source = good;
  no_source["textures"][1] = {{"extensions", {{"KHR_texture_basisu", {{"source", 0}}}}}};
  test::error_of([&] { read_mesh_file(write_quad(dir, no_source, bin)); }, {"textures[1]", "KHR_texture_basisu"});
  json bad_wrap = good;
  bad_wrap["samplers"][0]["wrapS"] = 10;
  test::error_of([&] { read_mesh_file(write_quad(dir, bad_wrap, bin)); }, {"samplers[0].wrapS", "unknown wrap mode 10"});
}

TEST(SceneTextures, ObjMtlTextureMaps) {
  test::TempDir dir;
  dir.write("tex/kd.png", colour_png());
  dir.write("bump.png", grey_png());
  dir.write("m.mtl", "newmtl painted\nKd 1 1 1\nmap_Kd tex/kd.png\nmap_Bump bump.png\n");
  const std::string obj = dir.write("m.obj",
                                    "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\n"
                                    "vn 0 0 1\nusemtl painted\nf 1/1/1 2/2/1 3/3/1\n");
  const MeshFile f = read_mesh_file(obj);
  ASSERT_EQ(f.material_textures.size(), 1u);
  const MaterialTextures& t = f.material_textures[0];
  ASSERT_TRUE(t[TextureSlot::base_color].present());
  ASSERT_TRUE(t[TextureSlot::normal].present());
  EXPECT_EQ(f.textures[t[TextureSlot::base_color].index].encoding, TextureEncoding::srgb);
  EXPECT_EQ(f.textures[t[TextureSlot::normal].index].encoding, TextureEncoding::linear);
  EXPECT_EQ(f.textures[t[TextureSlot::base_color].index].width, 2);
  // vt 1 1 -> glTF (1, 0).
  EXPECT_EQ(f.mesh.uv0[vertex_at(f.mesh, {1, 1, 0})], glm::vec2(1, 0));
  dir.write("m.mtl", "newmtl painted\nmap_Kd gone.png\n");
  test::error_of([&] { read_mesh_file(obj); }, {"m.obj: material \"painted\": map_Kd: ", "gone.png: no such file"});
}

TEST(SceneTextures, PlyColoursAndUvs) {
  test::TempDir dir;
  const std::string ply = dir.write("c.ply",
                                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                    "property float z\nproperty float u\nproperty float v\nproperty uchar red\n"
                                    "property uchar green\nproperty uchar blue\nproperty uchar alpha\n"
                                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                    "0 0 0 0 0 255 128 0 51\n1 0 0 1 0 0 0 0 255\n0 1 0 0 1 10 20 30 0\n3 0 1 2\n");
  const MeshFile f = read_mesh_file(ply);
  ASSERT_EQ(f.mesh.colors.size(), 3u);
  // Byte colours are sRGB codes, alpha linear.
  EXPECT_EQ(f.mesh.colors[0], glm::vec4(1.0f, srgb_code_to_linear(128, 255), 0.0f, 51 / 255.0f));
  EXPECT_EQ(f.mesh.colors[2].x, srgb_code_to_linear(10, 255));
  ASSERT_EQ(f.mesh.uv0.size(), 3u);
  EXPECT_EQ(f.mesh.uv0[2], glm::vec2(0, 0));  // v = 1 up the image -> glTF 0
  EXPECT_EQ(f.mesh.uv0[0], glm::vec2(0, 1));
  const std::string bad = dir.write("d.ply",
                                    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                    "property float z\nproperty short red\nproperty short green\nproperty short blue\n"
                                    "end_header\n0 0 0 -1 0 0\n");
  test::error_of([&] { read_mesh_file(bad); }, {"d.ply", "vertex colour red out of range"});
}

// Blender's MikkTSpace tangents stored in the Khronos file against ours,
// generated from the same positions, normals and UVs. Our code follows
// MikkTSpace's rules, not its every detail (it also merges vertices by
// position before averaging), so the comparison allows small differences in
// direction, but the handedness must agree: it is what mirrored UVs need.
TEST(SceneTextures, GeneratedTangentsMatchTheFilesOnTheMirrorTest) {
  std::ifstream in(test::data_file("gltf/NormalTangentMirrorTest/NormalTangentMirrorTest.gltf"));
  json doc = json::parse(in);
  for (const char* key : {"materials", "textures", "images", "samplers"}) doc.erase(key);
  doc["meshes"][0]["primitives"][0].erase("material");
  test::TempDir dir;
  const std::string bin_path = test::data_file("gltf/NormalTangentMirrorTest/NormalTangentMirrorTest.bin");
  std::ifstream bin_in(bin_path, std::ios::binary);
  dir.write("m.bin", std::string(std::istreambuf_iterator<char>(bin_in), {}));
  doc["buffers"][0]["uri"] = "m.bin";
  const std::string with = dir.write("with.gltf", doc.dump());
  doc["meshes"][0]["primitives"][0]["attributes"].erase("TANGENT");
  const std::string without = dir.write("without.gltf", doc.dump());
  const MeshFile stored = read_mesh_file(with);
  MeshFile ours = read_mesh_file(without);
  ASSERT_EQ(stored.mesh.tangents.size(), stored.mesh.positions.size());
  const int mirrored = static_cast<int>(std::count_if(stored.mesh.tangents.begin(), stored.mesh.tangents.end(),
                                                      [](const glm::vec4& t) { return t.w < 0; }));
  EXPECT_EQ(mirrored, 80);  // the TANGENT accessor holds 80 entries with w = -1 (counted with numpy)
  Mesh& m = ours.mesh;
  const std::size_t original = m.positions.size();
  compute_vertex_tangents(m);
  ASSERT_EQ(m.tangents.size(), m.positions.size());
  // Match each stored vertex with ours by position, normal and UV.
  int same_sign = 0, close = 0, compared = 0;
  for (std::size_t i = 0; i < stored.mesh.positions.size(); ++i) {
    for (std::size_t j = 0; j < m.positions.size(); ++j) {
      if (m.positions[j] != stored.mesh.positions[i] || m.uv0[j] != stored.mesh.uv0[i] ||
          m.normals[j] != stored.mesh.normals[i]) {
        continue;
      }
      const glm::vec4& a = stored.mesh.tangents[i];
      const glm::vec4& b = m.tangents[j];
      if (a.w != b.w) continue;  // a split copy: look for the one of the same handedness
      ++same_sign;
      if (glm::dot(glm::vec3(a), glm::vec3(b)) > 0.95f) ++close;
      break;
    }
    ++compared;
  }
  EXPECT_EQ(original, stored.mesh.positions.size());
  EXPECT_EQ(same_sign, compared);
  EXPECT_GE(close, compared * 99 / 100) << close << " of " << compared;
}

}  // namespace
}  // namespace valgus

namespace valgus {
namespace {

// assimp numbers glTF materials in the order the default scene first uses
// them: here the scene lists node 1 (material "Second", BLEND, untextured)
// before node 0 (material "Quad", MASK at 0.3, textured). Each material must
// still get its own alphaMode, alphaCutoff and textures.
TEST(SceneTextures, GltfMaterialsKeepTheirOwnPropertiesWhateverAssimpsOrder) {
  test::TempDir dir;
  std::string bin;
  json doc = quad_gltf(bin);
  doc["materials"][0]["alphaMode"] = "MASK";
  doc["materials"][0]["alphaCutoff"] = 0.3;
  doc["materials"].push_back({{"name", "Second"}, {"alphaMode", "BLEND"}});
  json second = doc["meshes"][0];
  second["primitives"][0]["material"] = 1;
  doc["meshes"].push_back(second);
  doc["nodes"].push_back({{"mesh", 1}, {"translation", {2, 0, 0}}});
  doc["scenes"][0]["nodes"] = {1, 0};
  const MeshFile f = read_mesh_file(write_quad(dir, doc, bin));
  ASSERT_EQ(f.materials.size(), 2u);
  ASSERT_EQ(f.material_textures.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const Material& m = f.materials[i];
    const bool quad = m.name == "Quad";
    EXPECT_TRUE(quad || m.name == "Second") << m.name;
    EXPECT_EQ(m.alpha_mode, quad ? AlphaMode::mask : AlphaMode::blend) << m.name;
    EXPECT_FLOAT_EQ(m.alpha_cutoff, quad ? 0.3f : 0.5f) << m.name;
    EXPECT_EQ(f.material_textures[i][TextureSlot::base_color].present(), quad) << m.name;
  }
  json bad = quad_gltf(bin);
  bad["materials"][0]["alphaMode"] = "CLEAR";
  test::error_of([&] { read_mesh_file(write_quad(dir, bad, bin)); },
                 {"quad.gltf: materials[0].alphaMode: unknown alphaMode \"CLEAR\" (OPAQUE, MASK or BLEND)"});
}

}  // namespace
}  // namespace valgus
