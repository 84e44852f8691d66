// glTF 2.0 (.gltf and .glb) through check_gltf and assimp: the Khronos Box
// (tests/data/gltf/Box, CC BY 4.0), node transforms, materials,
// KHR_lights_punctual, and broken files.
#include "scene/mesh_file.h"
#include "scene/scene_test_util.h"

#include <valgus/scene_io.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace valgus {
namespace {

using nlohmann::json;

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

json box_json() { return json::parse(read_bytes(test::data_file("gltf/Box/Box.gltf"))); }
std::string box_bin() { return read_bytes(test::data_file("gltf/Box/Box0.bin")); }

// Writes a .gltf and its buffer into `dir`; returns the .gltf path.
std::string write_gltf(const test::TempDir& dir, json doc, const std::string& bin, const std::string& name = "box") {
  dir.write(name + ".bin", bin);
  doc["buffers"][0]["uri"] = name + ".bin";
  return dir.write(name + ".gltf", doc.dump(1));
}

// GLB: header, JSON chunk (space-padded), BIN chunk (zero-padded).
std::string make_glb(json doc, std::string bin) {
  doc["buffers"][0].erase("uri");
  std::string text = doc.dump();
  text.append((4 - text.size() % 4) % 4, ' ');
  bin.append((4 - bin.size() % 4) % 4, '\0');
  std::string out;
  const auto u32 = [&out](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  u32(static_cast<std::uint32_t>(text.size()));
  u32(0x4E4F534A);  // "JSON"
  out += text;
  u32(static_cast<std::uint32_t>(bin.size()));
  u32(0x004E4942);  // "BIN\0"
  out += bin;
  return out;
}

std::vector<glm::vec3> floats3(const std::string& bin, std::size_t offset, std::size_t count) {
  std::vector<glm::vec3> v(count);
  std::memcpy(v.data(), bin.data() + offset, count * 12);
  return v;
}

// The Box's root node matrix (column-major [1,0,0,0, 0,0,-1,0, 0,1,0,0, ...])
// takes (x, y, z) to (x, z, -y).
glm::vec3 box_root(const glm::vec3& p) { return {p.x, p.z, -p.y}; }

bool has_vertex(const Mesh& m, const glm::vec3& p, const glm::vec3& n) {
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    if (glm::length(m.positions[i] - p) < 1e-6f && glm::length(m.normals[i] - n) < 1e-6f) return true;
  }
  return false;
}

void expect_box(const MeshFile& f) {
  // Accessors of Box.gltf: NORMAL at byte 0, POSITION at byte 288, 24 each.
  const std::string bin = box_bin();
  const std::vector<glm::vec3> normals = floats3(bin, 0, 24), positions = floats3(bin, 288, 24);
  ASSERT_EQ(f.mesh.triangles.size(), 12u);
  ASSERT_EQ(f.mesh.positions.size(), 24u);  // each corner in 3 faces with 3 normals
  ASSERT_EQ(f.mesh.normals.size(), 24u);    // the file's, kept
  for (int i = 0; i < 24; ++i) {
    EXPECT_TRUE(has_vertex(f.mesh, box_root(positions[i]), box_root(normals[i]))) << i;
  }
  // Counter-clockwise front faces: each face's winding agrees with its normals.
  for (const glm::uvec3& t : f.mesh.triangles) {
    const auto& p = f.mesh.positions;
    const glm::vec3 n = glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
    EXPECT_GT(glm::dot(n, f.mesh.normals[t[0]]), 0);
  }
  ASSERT_EQ(f.materials.size(), 1u);
  const Material& red = f.materials[0];
  EXPECT_EQ(red.name, "Red");
  EXPECT_FLOAT_EQ(red.diffuse.x, 0.800000011920929f);  // baseColorFactor
  EXPECT_EQ(red.diffuse.y, 0);
  EXPECT_EQ(red.ambient, red.diffuse);
  EXPECT_EQ(red.specular, glm::vec3(0));
  EXPECT_FALSE(red.double_sided);
  EXPECT_EQ(f.mesh.triangle_material, std::vector<std::uint32_t>(12, 0));
  EXPECT_TRUE(f.lights.empty());
}

TEST(SceneGltf, BoxGltf) { expect_box(read_mesh_file(test::data_file("gltf/Box/Box.gltf"))); }

TEST(SceneGltf, BoxGlb) {
  test::TempDir dir;
  expect_box(read_mesh_file(dir.write("box.glb", make_glb(box_json(), box_bin()))));
}

TEST(SceneGltf, BoxInASceneUsesItsMaterial) {
  test::TempDir dir;
  write_gltf(dir, box_json(), box_bin());
  const Scene s = load_scene(dir.write("scene.json", R"({"objects": [{"mesh": "box.gltf"}]})"));
  ASSERT_EQ(s.materials.size(), 1u);  // Red, no default needed
  EXPECT_EQ(s.materials[0].name, "Red");
  EXPECT_EQ(s.meshes[0].triangle_material, std::vector<std::uint32_t>(12, 0));
}

TEST(SceneGltf, NodeHierarchyAndMirroring) {
  test::TempDir dir;
  json doc = box_json();
  // Root: translate by (10, 0, 0); child: mirror x and scale y by 2, under
  // which the mesh node sits. World = T * S, so (x, y, z) -> (10 - x, 2y, z).
  doc["nodes"] = json::array({
      {{"translation", {10, 0, 0}}, {"children", {1}}},
      {{"scale", {-1, 2, 1}}, {"children", {2}}},
      {{"mesh", 0}}});
  const MeshFile f = read_mesh_file(write_gltf(dir, doc, box_bin()));
  const std::string bin = box_bin();
  const std::vector<glm::vec3> normals = floats3(bin, 0, 24), positions = floats3(bin, 288, 24);
  for (int i = 0; i < 24; ++i) {
    const glm::vec3 p(10 - positions[i].x, 2 * positions[i].y, positions[i].z);
    // Normals transform by the inverse transpose: (-nx, ny / 2, nz), renormalised.
    const glm::vec3 n = glm::normalize(glm::vec3(-normals[i].x, normals[i].y / 2, normals[i].z));
    EXPECT_TRUE(has_vertex(f.mesh, p, n)) << i;
  }
  // The mirror would turn the faces clockwise; they must stay counter-clockwise.
  for (const glm::uvec3& t : f.mesh.triangles) {
    const auto& p = f.mesh.positions;
    EXPECT_GT(glm::dot(glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]), f.mesh.normals[t[0]]), 0);
  }
}

TEST(SceneGltf, MaterialFlagsAndEmission) {
  test::TempDir dir;
  json doc = box_json();
  doc["materials"][0]["doubleSided"] = true;
  doc["materials"][0]["emissiveFactor"] = {0.25, 0.5, 1};
  const MeshFile f = read_mesh_file(write_gltf(dir, doc, box_bin()));
  EXPECT_TRUE(f.materials[0].double_sided);
  EXPECT_EQ(f.materials[0].emission, glm::vec3(0.25f, 0.5f, 1));
}

TEST(SceneGltf, MetallicRoughnessAndEmissiveStrength) {
  test::TempDir dir;
  json doc = box_json();
  doc["materials"][0]["pbrMetallicRoughness"] = {{"baseColorFactor", {0.5, 0.25, 1, 0.75}},
                                                 {"metallicFactor", 0.3},
                                                 {"roughnessFactor", 0.6}};
  doc["materials"][0]["emissiveFactor"] = {0.25, 0.5, 1};
  doc["materials"][0]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = 4;
  const MeshFile f = read_mesh_file(write_gltf(dir, doc, box_bin()));
  const Material& m = f.materials[0];
  EXPECT_EQ(m.model, ReflectionModel::gltf_pbr);
  EXPECT_EQ(m.base_color, glm::vec3(0.5f, 0.25f, 1));
  EXPECT_EQ(m.alpha, 0.75f);
  EXPECT_FLOAT_EQ(m.metallic, 0.3f);
  EXPECT_FLOAT_EQ(m.roughness, 0.6f);
  EXPECT_EQ(m.emission, glm::vec3(1, 2, 4));  // emissiveFactor x emissiveStrength
}

TEST(SceneGltf, MetallicRoughnessDefaultsAreOne) {
  test::TempDir dir;
  json doc = box_json();
  doc["materials"][0].erase("pbrMetallicRoughness");
  const MeshFile f = read_mesh_file(write_gltf(dir, doc, box_bin()));
  EXPECT_EQ(f.materials[0].metallic, 1);
  EXPECT_EQ(f.materials[0].roughness, 1);
  EXPECT_EQ(f.materials[0].base_color, glm::vec3(1));
}

TEST(SceneGltf, PrimitiveWithoutMaterialGetsTheDefault) {
  test::TempDir dir;
  json doc = box_json();
  doc["meshes"][0]["primitives"][0].erase("material");
  const MeshFile f = read_mesh_file(write_gltf(dir, doc, box_bin()));
  EXPECT_TRUE(f.materials.empty());
  EXPECT_TRUE(f.mesh.triangle_material.empty());
}

// assimp loads only the materials primitives use, in the order they are
// first used, then appends its default: the mapping must not rely on glTF
// indices. Two primitives (the Box twice) use materials[2] and materials[0].
TEST(SceneGltf, MaterialsInOrderOfUse) {
  test::TempDir dir;
  json doc = box_json();
  json red = doc["materials"][0];
  json green = red, blue = red;
  green["name"] = "Green";
  green["pbrMetallicRoughness"]["baseColorFactor"] = {0, 1, 0, 1};
  blue["name"] = "Blue";
  blue["pbrMetallicRoughness"]["baseColorFactor"] = {0, 0, 1, 1};
  doc["materials"] = {green, red, blue};
  json second = doc["meshes"][0]["primitives"][0];
  doc["meshes"][0]["primitives"][0]["material"] = 2;
  second["material"] = 0;
  json third = second;
  third.erase("material");
  doc["meshes"][0]["primitives"].push_back(second);
  doc["meshes"][0]["primitives"].push_back(third);
  const MeshFile f = read_mesh_file(write_gltf(dir, doc, box_bin()));
  ASSERT_EQ(f.mesh.triangle_material.size(), 36u);
  EXPECT_EQ(f.materials[f.mesh.triangle_material[0]].name, "Blue");
  EXPECT_EQ(f.materials[f.mesh.triangle_material[12]].name, "Green");
  EXPECT_EQ(f.mesh.triangle_material[24], kNoFileMaterial);  // no material: the scene's default
  EXPECT_EQ(f.materials[f.mesh.triangle_material[12]].diffuse, glm::vec3(0, 1, 0));

  // In a scene, and rendered directly: the file's two materials plus the
  // default for the primitive without one.
  dir.write("scene.json", R"({"objects": [{"mesh": "box.gltf"}]})");
  for (const Scene& s : {load_scene(dir.path("scene.json")), load_model_scene(dir.path("box.gltf"))}) {
    ASSERT_EQ(s.materials.size(), 3u);
    const std::vector<std::uint32_t>& tm = s.meshes[0].triangle_material;
    ASSERT_EQ(tm.size(), 36u);
    EXPECT_EQ(s.materials[tm[0]].name, "Blue");
    EXPECT_EQ(s.materials[tm[12]].name, "Green");
    EXPECT_EQ(s.materials[tm[24]].name, "default");
  }
}

TEST(SceneGltf, PunctualLights) {
  test::TempDir dir;
  json doc = box_json();
  doc["extensionsUsed"] = {"KHR_lights_punctual"};
  doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({
      {{"type", "spot"}, {"color", {1, 0.5, 0.25}}, {"intensity", 2},
       {"spot", {{"innerConeAngle", 0.0}, {"outerConeAngle", std::acos(0.0)}}}},
      {{"type", "point"}, {"intensity", 10}, {"range", 7.5}},
      {{"type", "directional"}, {"color", {0, 1, 0}}}});
  // Spot at (1, 2, 3) turned by -90 deg about x (quaternion x, y, z, w):
  // its -Z axis then points along -Y. Point light at (0, 4, 0). The
  // directional light under a node turned +90 deg about y: -Z becomes -X.
  const double h = std::sqrt(0.5);
  doc["nodes"].push_back({{"translation", {1, 2, 3}}, {"rotation", {-h, 0, 0, h}},
                          {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  doc["nodes"].push_back({{"translation", {0, 4, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  doc["nodes"].push_back({{"rotation", {0, h, 0, h}}, {"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
  doc["scenes"][0]["nodes"] = {0, 2, 3, 4};
  const MeshFile f = read_mesh_file(write_gltf(dir, doc, box_bin()));
  ASSERT_EQ(f.lights.size(), 3u);
  const Light& spot = f.lights[0];
  EXPECT_EQ(spot.type, LightType::spot);
  EXPECT_EQ(spot.color, glm::vec3(2, 1, 0.5f));  // colour x intensity
  EXPECT_NEAR(glm::length(spot.position - glm::vec3(1, 2, 3)), 0, 1e-6f);
  EXPECT_NEAR(glm::length(spot.direction - glm::vec3(0, -1, 0)), 0, 1e-6f);
  // KHR_lights_punctual's own falloff, cone angles in degrees.
  EXPECT_EQ(spot.falloff, LightFalloff::gltf);
  EXPECT_NEAR(spot.inner_cone_deg, 0, 1e-5f);
  EXPECT_NEAR(spot.cutoff_deg, 90, 1e-4f);
  EXPECT_EQ(spot.range, 0);  // none given: infinite
  const Light& point = f.lights[1];
  EXPECT_EQ(point.type, LightType::point);
  EXPECT_EQ(point.color, glm::vec3(10));
  EXPECT_NEAR(glm::length(point.position - glm::vec3(0, 4, 0)), 0, 1e-6f);
  EXPECT_EQ(point.falloff, LightFalloff::gltf);
  EXPECT_EQ(point.range, 7.5f);
  const Light& sun = f.lights[2];
  EXPECT_EQ(sun.type, LightType::directional);
  EXPECT_EQ(sun.color, glm::vec3(0, 1, 0));
  EXPECT_NEAR(glm::length(sun.direction - glm::vec3(-1, 0, 0)), 0, 1e-6f);
}

TEST(SceneGltf, PunctualLightsComeAlongIntoAJsonScenePlacedByTheObject) {
  test::TempDir dir;
  json doc = box_json();
  doc["extensionsUsed"] = {"KHR_lights_punctual"};
  doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array(
      {{{"type", "point"}, {"intensity", 10}, {"range", 7.5}}, {{"type", "directional"}, {"color", {0, 1, 0}}}});
  const double h = std::sqrt(0.5);
  doc["nodes"].push_back({{"translation", {0, 4, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  doc["nodes"].push_back({{"rotation", {0, h, 0, h}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  doc["scenes"][0]["nodes"] = {0, 2, 3};
  write_gltf(dir, doc, box_bin());
  // The scene's own light first, then the file's for each object naming it:
  // the second object is scaled by 2, turned 90 deg about y (x -> -z) and
  // moved by (1, 0, 0); the third leaves the file's lights out.
  const Scene s = load_scene(dir.write("scene.json", R"({"lights": [{"type": "point", "position": [9, 9, 9]}],
      "objects": [{"mesh": "box.gltf"}, {"mesh": "box.gltf", "scale": 2, "rotate": [0, 90, 0], "translate": [1, 0, 0]},
                  {"mesh": "box.gltf", "file_lights": false}]})"));
  ASSERT_EQ(s.lights.size(), 5u);
  EXPECT_EQ(s.lights[0].position, glm::vec3(9, 9, 9));
  EXPECT_NEAR(glm::length(s.lights[1].position - glm::vec3(0, 4, 0)), 0, 1e-6f);
  EXPECT_EQ(s.lights[1].range, 7.5f);
  EXPECT_EQ(s.lights[1].falloff, LightFalloff::gltf);
  EXPECT_NEAR(glm::length(s.lights[2].direction - glm::vec3(-1, 0, 0)), 0, 1e-6f);
  // (0, 4, 0) scaled to (0, 8, 0), the turn keeps it, then + (1, 0, 0).
  EXPECT_NEAR(glm::length(s.lights[3].position - glm::vec3(1, 8, 0)), 0, 1e-5f);
  EXPECT_NEAR(s.lights[3].range, 15, 1e-5f);
  // -x turned 90 deg about y: +z.
  EXPECT_NEAR(glm::length(s.lights[4].direction - glm::vec3(0, 0, 1)), 0, 1e-5f);
  EXPECT_EQ(s.lights[4].color, glm::vec3(0, 1, 0));
}

struct BadGltf {
  const char* name;
  std::function<void(json&, std::string&)> edit;  // of Box.gltf and Box0.bin
  std::string fragment;
};

std::ostream& operator<<(std::ostream& os, const BadGltf& b) { return os << b.name; }

class SceneGltfErrors : public testing::TestWithParam<BadGltf> {};

TEST_P(SceneGltfErrors, OneLineNamingTheFile) {
  test::TempDir dir;
  json doc = box_json();
  std::string bin = box_bin();
  GetParam().edit(doc, bin);
  const std::string path = write_gltf(dir, doc, bin);
  test::error_of([&] { read_mesh_file(path); }, {path + ": ", GetParam().fragment});
}

void set_u16(std::string& bin, std::size_t at, std::uint16_t v) { std::memcpy(bin.data() + at, &v, 2); }

const BadGltf kBadGltf[] = {
    {"BinShorterThanByteLength", [](json&, std::string& bin) { bin.resize(600); },
     "buffers[0]: byteLength is 648 but"},
    {"BufferViewPastBuffer", [](json& d, std::string&) { d["bufferViews"][0]["byteLength"] = 80; },
     "bufferViews[0]: bytes 576 to 656 reach past the end of buffers[0] (648 bytes)"},
    {"AccessorPastView", [](json& d, std::string&) { d["accessors"][2]["count"] = 44; },
     "accessors[2]: needs 816 bytes of bufferViews[1]"},
    {"StridePastView", [](json& d, std::string&) { d["bufferViews"][1]["byteStride"] = 24; },
     "accessors[2]: needs 852 bytes of bufferViews[1]"},
    {"IndexOutOfRange", [](json&, std::string& bin) { set_u16(bin, 576 + 2 * 5, 24); },
     "meshes[0].primitives[0].indices: index 24 (element 5) out of range: 24 vertices"},
    {"AttributeCountMismatch", [](json& d, std::string&) { d["accessors"][1]["count"] = 20; },
     "meshes[0].primitives[0].attributes.NORMAL: has 20 elements but POSITION has 24"},
    {"NoPosition", [](json& d, std::string&) { d["meshes"][0]["primitives"][0]["attributes"].erase("POSITION"); },
     "meshes[0].primitives[0].attributes: missing POSITION"},
    {"BadAccessorIndex", [](json& d, std::string&) { d["meshes"][0]["primitives"][0]["indices"] = 9; },
     "meshes[0].primitives[0].indices: no accessors[9] (there are 3)"},
    {"CountNotInteger", [](json& d, std::string&) { d["accessors"][0]["count"] = "36"; },
     "accessors[0].count: expected an integer, got a string"},
    {"UnknownComponentType", [](json& d, std::string&) { d["accessors"][0]["componentType"] = 5000; },
     "accessors[0].componentType: unknown componentType 5000"},
    {"SignedIndices", [](json& d, std::string&) { d["accessors"][0]["componentType"] = 5122; },
     "indices must be unsigned byte, short or int scalars"},
    {"OnlyPoints", [](json& d, std::string&) { d["meshes"][0]["primitives"][0]["mode"] = 0; },
     "contains no triangles"},
    {"NegativeEmissiveStrength",
     [](json& d, std::string&) {
       d["materials"][0]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = -1;
     },
     "materials[0].extensions.KHR_materials_emissive_strength.emissiveStrength: must be >= 0"},
    {"ZeroLightRange",
     [](json& d, std::string&) {
       d["extensions"]["KHR_lights_punctual"]["lights"] = json::array({{{"type", "point"}, {"range", 0}}});
     },
     "extensions.KHR_lights_punctual.lights[0].range: must be > 0"},
    {"RoughnessAboveOne",
     [](json& d, std::string&) { d["materials"][0]["pbrMetallicRoughness"]["roughnessFactor"] = 1.5; },
     "material \"Red\": metallicFactor and roughnessFactor must be in [0, 1]"},
};

INSTANTIATE_TEST_SUITE_P(Scene, SceneGltfErrors, testing::ValuesIn(kBadGltf),
                         [](const testing::TestParamInfo<BadGltf>& info) { return std::string(info.param.name); });

TEST(SceneGltfFiles, MissingBuffer) {
  test::TempDir dir;
  json doc = box_json();
  doc["buffers"][0]["uri"] = "gone.bin";
  const std::string path = dir.write("box.gltf", doc.dump());
  test::error_of([&] { read_mesh_file(path); }, {path + ": buffers[0].uri: ", "gone.bin: no such file"});
}

TEST(SceneGltfFiles, MalformedJsonGivesLineAndColumn) {
  test::TempDir dir;
  // Line 3 is `  "asset": {"version": "2.0"},,`: the second comma, column 31,
  // is where the parser gives up.
  const std::string path = dir.write("bad.gltf", "{\n  \"scene\": 0,\n  \"asset\": {\"version\": \"2.0\"},,\n}\n");
  test::error_of([&] { read_mesh_file(path); }, {path + ":3:31: malformed JSON"});
}

TEST(SceneGltfFiles, TruncatedGlb) {
  test::TempDir dir;
  const std::string glb = make_glb(box_json(), box_bin());
  const std::string path = dir.write("cut.glb", glb.substr(0, glb.size() - 100));
  test::error_of([&] { read_mesh_file(path); }, {path + ": corrupt GLB: the header says"});
}

TEST(SceneGltfFiles, GlbChunkLongerThanFile) {
  test::TempDir dir;
  std::string glb = make_glb(box_json(), box_bin());
  const std::uint32_t huge = 0x7fffffff;
  std::memcpy(glb.data() + 12, &huge, 4);  // JSON chunk length
  const std::string path = dir.write("long.glb", glb);
  test::error_of([&] { read_mesh_file(path); }, {path + ": corrupt GLB: chunk 0 runs past the end of the file"});
}

TEST(SceneGltfFiles, GlbWithoutMagic) {
  test::TempDir dir;
  const std::string path = dir.write("text.glb", "hello world, not a glb");
  test::error_of([&] { read_mesh_file(path); }, {path + ": not a binary glTF file"});
}

TEST(SceneGltfFiles, EmbeddedBase64Buffer) {
  test::TempDir dir;
  json doc = box_json();
  // Encode Box0.bin as a data URI by hand (RFC 4648 alphabet).
  const std::string bin = box_bin();
  const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (std::size_t i = 0; i < bin.size(); i += 3) {
    std::uint32_t v = static_cast<unsigned char>(bin[i]) << 16;
    if (i + 1 < bin.size()) v |= static_cast<unsigned char>(bin[i + 1]) << 8;
    if (i + 2 < bin.size()) v |= static_cast<unsigned char>(bin[i + 2]);
    b64 += alphabet[v >> 18 & 63];
    b64 += alphabet[v >> 12 & 63];
    b64 += i + 1 < bin.size() ? alphabet[v >> 6 & 63] : '=';
    b64 += i + 2 < bin.size() ? alphabet[v & 63] : '=';
  }
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + b64;
  expect_box(read_mesh_file(dir.write("embedded.gltf", doc.dump())));
  // One byte short of byteLength: caught by our check.
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + b64.substr(0, b64.size() - 4);
  const std::string path = dir.write("short.gltf", doc.dump());
  test::error_of([&] { read_mesh_file(path); }, {path + ": buffers[0]: byteLength is 648 but its data URI has only 645 bytes"});
}

}  // namespace
}  // namespace valgus
