// Issue 9: hand-made hostile model files, each written here as a small
// generated file. Every one must be refused with one error line naming the
// file and what is wrong, before the memory it asks for is allocated.
// (The ones that crashed the process are run through the command instead:
// tests/app/hostile_input_test.cpp.)
#include "scene/mesh_file.h"
#include "scene/scene_test_util.h"

#include <valgus/scene_io.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace valgus {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string square_bin() {
  std::ifstream in(test::data_file("cli/square.bin"), std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

json square_gltf() {
  std::ifstream in(test::data_file("cli/square.gltf"));
  return json::parse(in);
}

// Finding 1: two vertex elements, only the first with normals, used to give
// 3 normals for 6 positions and a heap overflow in the vertex stage.
TEST(HostilePly, SecondVertexElementIsRefused) {
  test::TempDir dir;
  const std::string path = dir.write("two.ply",
                                     "ply\nformat ascii 1.0\n"
                                     "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                     "property float nx\nproperty float ny\nproperty float nz\n"
                                     "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                     "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                                     "0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n"
                                     "0 0 1\n1 0 1\n0 1 1\n3 0 1 2\n3 3 4 5\n");
  test::error_of([&] { read_mesh_file(path); }, {path + ": more than one vertex element"});
}

// Limits: a 2^31-vertex header on a tiny file fails on the counts alone, and
// counts the body could hold but memory could not fail on the memory limit.
TEST(HostilePly, HeaderCountsAgainstFileSizeAndMemory) {
  test::TempDir dir;
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex ";
  const std::string props = "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  const std::string huge = dir.write("huge.ply", head + "2147483648" + props + std::string(36, '\0'));
  test::error_of([&] { read_mesh_file(huge); }, {huge + ": truncated: the header announces 2147483648 vertex items"});
  // 100000 vertices of 12 bytes: 1.2 MB of body; the mesh needs 24 bytes a
  // vertex (position and normal), 2.4 MB (2.29 MiB), above a 2 MiB limit.
  const std::string big = dir.write("big.ply", head + "100000" + props + std::string(1200000, '\0'));
  LoadOptions small;
  small.max_memory = 2 << 20;
  test::error_of([&] { read_mesh_file(big, small); }, {big + ": the header's counts would need about 2.3 MiB",
                                                       "more than the memory limit of 2.0 MiB"});
  // A file bigger than the limit is not even read.
  small.max_memory = 1 << 20;
  test::error_of([&] { read_mesh_file(big, small); }, {big + ": is 1.1 MiB, more than the memory limit of 1.0 MiB"});
}

// Finding 4: buffer URIs that leave the model's folder read any file.
struct OutsideUri {
  const char* uri;  // "ABS": the absolute path of the outside file
  bool assimp_reads_it;  // assimp 5.2 neither decodes %2e nor reads absolute uris
};

class HostileGltfUri : public testing::TestWithParam<OutsideUri> {};

TEST_P(HostileGltfUri, IsRefusedWithoutSayingAnythingOfTheFile) {
  test::TempDir dir;
  dir.write("outside/square.bin", square_bin());
  json doc = square_gltf();
  const std::string written = GetParam().uri;
  const std::string uri = written == "ABS" ? dir.path("outside/square.bin") : written;
  doc["buffers"][0]["uri"] = uri;
  const std::string path = dir.write("model/s.gltf", doc.dump());
  const std::string message = test::error_of([&] { read_mesh_file(path); },
                                             {path + ": buffers[0].uri: \"" + uri + "\"", "--allow-outside-paths"});
  // Nothing of the outside file: not its size, not that it exists.
  EXPECT_EQ(message.find("60 bytes"), std::string::npos) << message;
  EXPECT_EQ(message.find("no such"), std::string::npos) << message;
  // Allowed on request, the same file loads: the square's 2 triangles.
  if (!GetParam().assimp_reads_it) return;
  LoadOptions allow;
  allow.allow_outside_paths = true;
  EXPECT_EQ(read_mesh_file(path, allow).mesh.triangles.size(), 2u);
}

INSTANTIATE_TEST_SUITE_P(Hostile, HostileGltfUri,
                         testing::Values(OutsideUri{"../outside/square.bin", true},
                                         OutsideUri{"%2e%2e/outside/square.bin", false},
                                         OutsideUri{"%2E%2E%2Foutside%2Fsquare.bin", false},
                                         OutsideUri{"..\\outside\\square.bin", true}, OutsideUri{"ABS", false}));

TEST(HostileGltf, SymlinkLeavingTheFolderIsRefused) {
  test::TempDir dir;
  dir.write("outside/square.bin", square_bin());
  json doc = square_gltf();
  const std::string path = dir.write("model/s.gltf", doc.dump());
  fs::create_symlink(dir.path("outside/square.bin"), dir.path("model/square.bin"));
  test::error_of([&] { read_mesh_file(path); }, {path + ": buffers[0].uri: \"square.bin\" leaves the folder of",
                                                 "through a symlink"});
  // A symlink that stays inside is fine.
  test::TempDir inside;
  inside.write("model/data/real.bin", square_bin());
  const std::string ok = inside.write("model/s.gltf", doc.dump());
  fs::create_symlink("data/real.bin", inside.path("model/square.bin"));
  EXPECT_EQ(read_mesh_file(ok).mesh.triangles.size(), 2u);
}

TEST(HostileGltf, ImageUriLeavingTheFolderIsRefused) {
  test::TempDir dir;
  json doc = square_gltf();
  doc["images"] = json::array({{{"uri", "../../../../etc/passwd"}}});
  dir.write("square.bin", square_bin());
  const std::string path = dir.write("s.gltf", doc.dump());
  test::error_of([&] { read_mesh_file(path); }, {path + ": images[0].uri: \"../../../../etc/passwd\" leaves"});
}

TEST(HostileGltf, BadBase64NamesTheBuffer) {
  test::TempDir dir;
  json doc = square_gltf();
  for (const char* data : {"data:application/octet-stream;base64,AAA*", "data:application/octet-stream;base64,A",
                           "data:application/octet-stream;base64,AA=A"}) {
    doc["buffers"][0]["uri"] = data;
    const std::string path = dir.write("s.gltf", doc.dump());
    test::error_of([&] { read_mesh_file(path); }, {path + ": buffers[0].uri: invalid base64 data"});
  }
}

// Finding 5: one file named by 64 buffers: assimp holds each buffer on its
// own, so loading needs 64 x its size. Refused at the buffer that crosses the
// limit: 1000 bytes each against 10000 bytes, the 11th (11000 > 10000).
TEST(HostileGltf, BuffersBeyondTheMemoryLimit) {
  test::TempDir dir;
  dir.write("square.bin", square_bin() + std::string(940, '\0'));
  json doc = square_gltf();
  doc["buffers"][0]["byteLength"] = 1000;
  for (int i = 1; i < 64; ++i) doc["buffers"].push_back(doc["buffers"][0]);
  const std::string path = dir.write("s.gltf", doc.dump());
  LoadOptions small;
  small.max_memory = 10000;
  test::error_of([&] { read_mesh_file(path, small); },
                 {path + ": buffers[10].byteLength: loading would need about 10.7 KiB",
                  "more than the memory limit of 9.8 KiB"});
}

// Finding 5: nodes listing the same child twice, 20 levels: 2^21 - 1 node
// copies from a 1 KB file. Counted without building them, and refused.
TEST(HostileGltf, NodeGraphCopiesAreLimited) {
  test::TempDir dir;
  dir.write("square.bin", square_bin());
  json doc = square_gltf();
  json nodes = json::array();
  for (int i = 0; i < 20; ++i) nodes.push_back({{"children", {i + 1, i + 1}}});
  nodes.push_back({{"mesh", 0}});
  doc["nodes"] = nodes;
  const std::string path = dir.write("s.gltf", doc.dump());
  test::error_of([&] { read_mesh_file(path); },
                 {path + ": nodes: the node graph makes 2097151 node copies", "limit of 1000000"});
}

TEST(HostileGltf, NodeCycleIsRefused) {
  test::TempDir dir;
  dir.write("square.bin", square_bin());
  json doc = square_gltf();
  doc["nodes"] = json::array({{{"mesh", 0}, {"children", {1}}}, {{"children", {2}}}, {{"children", {1}}}});
  const std::string path = dir.write("s.gltf", doc.dump());
  test::error_of([&] { read_mesh_file(path); }, {path + ": nodes[2].children: node 1 is its own ancestor"});
}

// An accessor without a bufferView is all zeros as big as its count: assimp
// would allocate 2^31 x 12 bytes.
TEST(HostileGltf, AccessorWithoutViewCountsAgainstMemory) {
  test::TempDir dir;
  dir.write("square.bin", square_bin());
  json doc = square_gltf();
  doc["accessors"].push_back({{"componentType", 5126}, {"count", 2147483648u}, {"type", "VEC3"}});
  const std::string path = dir.write("s.gltf", doc.dump());
  LoadOptions limit;
  limit.max_memory = 1ull << 30;
  test::error_of([&] { read_mesh_file(path, limit); }, {path + ": accessors[2].count: loading would need about 24.0 GiB"});
}

// Finding 4: an OBJ's mtllib (and an MTL's textures) outside the folder.
TEST(HostileObj, MtllibOutsideIsRefusedWithoutQuotingIt) {
  test::TempDir dir;
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  for (const std::string& lib : {std::string("/etc/passwd"), std::string("../secret.mtl")}) {
    const std::string path = dir.write("model/a.obj", "mtllib " + lib + "\n" + obj);
    const std::string message = test::error_of([&] { read_mesh_file(path); }, {path + ":1: mtllib: \"" + lib + "\""});
    EXPECT_EQ(message.find("root:"), std::string::npos) << message;
  }
  dir.write("model/m.mtl", "newmtl red\nKd 1 0 0\nmap_Kd -bm 1 ../../tex.png\n");
  const std::string path = dir.write("model/a.obj", "mtllib m.mtl\n" + obj);
  test::error_of([&] { read_mesh_file(path); }, {dir.path("model/m.mtl") + ":3: map_Kd: \"../../tex.png\" leaves"});
}

// Finding 7: many degenerate triangles as OBJ: assimp needs ~300 bytes a
// corner. 30000 faces x 3 corners x 300 = 27 MB (plus 3 vertices x 64 bytes)
// against a 16 MiB limit.
TEST(HostileObj, FacesBeyondTheMemoryLimit) {
  test::TempDir dir;
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int i = 0; i < 30000; ++i) obj += "f 1 1 1\n";
  const std::string path = dir.write("deg.obj", obj);
  LoadOptions small;
  small.max_memory = 16 << 20;
  test::error_of([&] { read_mesh_file(path, small); },
                 {path + ": 90000 face corners and 3 vertices would need about 25.7 MiB to import",
                  "more than the memory limit of 16.0 MiB"});
}

// Binary STL: the count in its header, 1500 bytes a triangle.
TEST(HostileStl, TrianglesBeyondTheMemoryLimit) {
  test::TempDir dir;
  std::string stl(80, '\0');
  const std::uint32_t count = 1000;
  stl.append(reinterpret_cast<const char*>(&count), 4);
  stl.append(50 * count, '\0');
  const std::string path = dir.write("t.stl", stl);
  LoadOptions small;
  small.max_memory = 1 << 20;
  test::error_of([&] { read_mesh_file(path, small); }, {path + ": 1000 triangles would need about 1.4 MiB"});
}

}  // namespace
}  // namespace valgus
