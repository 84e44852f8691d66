// `valgus render` given each bad input of issue 2, run as a user would. Every
// refusal must show: exit status 1 (2 for misuse of the command line),
// nothing on stdout, ONE line on stderr starting "valgus: " and naming the
// file and the key (or line:column) at fault, no output file (nor a leftover
// temporary), and an output file that already exists left as it was: same
// bytes and same inode (so it was not replaced by a copy either).
// The expected messages are the ones docs/scene-format.md promises.
#include "app/cli.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace valgus {
namespace {

namespace fs = std::filesystem;
using testing::run_render;
using testing::shell_quote;

// What a refused run must leave: `status` and one line on stderr that starts
// with `prefix` and contains every fragment.
struct Refusal {
  int status = 1;
  std::string prefix;
  std::vector<std::string> fragments;
};

std::string listing(const fs::path& dir) {
  std::string names;
  for (const auto& entry : fs::directory_iterator(dir)) names += entry.path().filename().string() + " ";
  return names;
}

void expect_message(const testing::RenderRun& r, const Refusal& expected, const std::string& what) {
  EXPECT_EQ(r.status, expected.status) << what << ": " << r.err;
  EXPECT_EQ(r.out, "") << what;
  EXPECT_EQ(r.err.rfind(expected.prefix, 0), 0u) << what << ": " << r.err;
  ASSERT_FALSE(r.err.empty()) << what;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << what << ": not one line: " << r.err;
  for (const std::string& f : expected.fragments)
    EXPECT_NE(r.err.find(f), std::string::npos) << what << ": missing \"" << f << "\" in: " << r.err;
}

// Runs `valgus render ARGS -o out/OUTPUT` from `dir` twice: first with out/
// empty, then with an existing out/OUTPUT holding other bytes.
void expect_refused(const fs::path& dir, const std::string& args, const std::string& output, const Refusal& expected) {
  const fs::path out_dir = dir / "out";
  const fs::path target = out_dir / output;
  fs::remove_all(out_dir);
  fs::create_directories(out_dir);
  const std::string command = args + " -o " + shell_quote("out/" + output);

  expect_message(run_render(dir, command), expected, "without an output file");
  EXPECT_TRUE(fs::is_empty(out_dir)) << "left behind: " << listing(out_dir);

  const std::string before = "an earlier image, not to be touched\n";
  testing::write_bytes(target, before);
  struct stat old_stat {};
  ASSERT_EQ(stat(target.c_str(), &old_stat), 0);
  expect_message(run_render(dir, command), expected, "with an existing output file");
  struct stat new_stat {};
  ASSERT_EQ(stat(target.c_str(), &new_stat), 0) << "the existing output file is gone";
  EXPECT_EQ(new_stat.st_ino, old_stat.st_ino) << "the existing output file was replaced";
  EXPECT_EQ(testing::read_bytes(target), before);
  EXPECT_EQ(listing(out_dir), output + " ");
}

// ---- bad scene and mesh files -------------------------------------------

// A file a case writes into its folder; a name ending in '/' is a folder.
struct File {
  std::string name;
  std::string bytes;
};

struct BadInput {
  std::string name;
  std::vector<File> files;
  std::string input;                   // the file given to `valgus render`
  std::vector<std::string> fragments;  // each must be in the message
};

std::ostream& operator<<(std::ostream& os, const BadInput& b) { return os << b.name; }

std::string fixture(const std::string& name) {
  return testing::read_bytes(testing::source_path("tests/data/cli/" + name));
}

// `text` with its first `from` replaced by `to`. If `from` is missing the
// text stays valid, the case is accepted and its test fails.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Little-endian bytes, as binary PLY (binary_little_endian) and STL store them.
template <typename T>
std::string bytes_of(T value) {
  std::string b(sizeof(T), '\0');
  std::memcpy(b.data(), &value, sizeof(T));  // the test machines are little-endian (x86-64, arm64)
  return b;
}

// The square of tests/data/cli/square.ply as binary_little_endian.
std::string binary_ply() {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const float corners[4][3] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  for (const auto& c : corners)
    for (float x : c) ply += bytes_of(x);
  for (const auto& face : {std::vector<int>{0, 1, 2}, std::vector<int>{0, 2, 3}}) {
    ply += '\3';
    for (int i : face) ply += bytes_of(std::int32_t(i));
  }
  return ply;
}

// A binary STL whose header announces two facets but which holds one.
std::string binary_stl_missing_a_facet() {
  std::string stl(80, ' ');
  stl += bytes_of(std::uint32_t(2));
  for (float x : {0.f, 0.f, 1.f, -1.f, -1.f, 0.f, 1.f, -1.f, 0.f, 1.f, 1.f, 0.f}) stl += bytes_of(x);
  return stl + bytes_of(std::uint16_t(0));
}

const std::string kTri = R"({"positions": [[-1,-1,0],[1,-1,0],[0,1,0]], "triangles": [[0,1,2]]})";
const std::string kObject = R"("objects": [{"mesh": )" + kTri + "}]";

// A scene with one triangle and the given top-level keys.
std::string scene(const std::string& keys) { return "{" + keys + ", " + kObject + "}"; }
std::string with_camera(const std::string& keys) { return scene(R"("camera": {)" + keys + "}"); }
std::string with_light(const std::string& light) { return scene(R"("lights": [)" + light + "]"); }
std::string with_material(const std::string& keys) {
  return R"({"materials": {"m": {)" + keys + R"(}}, "objects": [{"mesh": )" + kTri + R"(, "material": "m"}]})";
}
const std::string kSpot = R"("type": "spot", "position": [0,0,2], "direction": [0,0,-1])";
const std::string kPoint = R"("type": "point", "position": [0,0,2])";

BadInput bad_scene(const std::string& name, const std::string& json, std::vector<std::string> fragments) {
  return {name, {{"scene.json", json}}, "scene.json", std::move(fragments)};
}

// tests/data/cli/square.gltf with TEXCOORD_0 (a second buffer, a data URI
// holding the 4 UVs (0,1) (1,1) (1,0) (0,0) as float32) and a material "Tiles"
// whose baseColorTexture reads `texcoord` from image `image` (its JSON).
std::string textured_gltf(const std::string& image, int texcoord = 0, const std::string& top = "") {
  std::string g = fixture("square.gltf");
  g = replaced(g, R"("attributes": {"POSITION": 0}, "indices": 1})",
               R"("attributes": {"POSITION": 0, "TEXCOORD_0": 2}, "indices": 1, "material": 0})");
  g = replaced(g, R"("byteLength": 60}])",
               R"("byteLength": 60}, {"byteLength": 32, "uri": "data:application/octet-stream;base64,)"
               R"(AAAAAAAAgD8AAIA/AACAPwAAgD8AAAAAAAAAAAAAAAA="}])");
  g = replaced(g, R"("byteLength": 12, "target": 34963})",
               R"("byteLength": 12, "target": 34963}, {"buffer": 1, "byteLength": 32})");
  g = replaced(g, R"("type": "SCALAR"})", R"("type": "SCALAR"}, {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"})");
  return replaced(g, R"("asset": {"version": "2.0"},)",
                  R"("asset": {"version": "2.0"},)" + top + R"( "images": [)" + image +
                      R"(], "textures": [{"source": 0}], "materials": [{"name": "Tiles", "pbrMetallicRoughness": )"
                      R"({"baseColorTexture": {"index": 0, "texCoord": )" + std::to_string(texcoord) + "}}}],");
}

// A valid 2 x 2 RGB PNG (red, green; blue, white) as a data URI.
const std::string kPngUri =
    R"({"uri": "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAIAAAD91JpzAAAAEklEQVR4nGP4z8DAAMIM/4EAAB/uBfsL2WiLAAAAAElFTkSuQmCC"})";

BadInput bad_mesh(const std::string& name, const std::string& file, const std::string& bytes,
                  std::vector<std::string> fragments) {
  return {name, {{file, bytes}}, file, std::move(fragments)};
}

std::vector<BadInput> bad_inputs() {
  const std::string gltf = fixture("square.gltf"), bin = fixture("square.bin"), glb = fixture("square.glb");
  std::string bad_index_bin = bin;
  if (bad_index_bin.size() == 60) bad_index_bin[58] = 7;  // the last index (uint16 at byte 48 + 2·5): 7 of 4 vertices
  return {
      // Malformed JSON, positions counted by hand: line 3 is
      // `  "ambient": [0.2, 0.2, 0.2]]`, its second ']' is column 29.
      bad_scene("MalformedJsonLineColumn", "{\n  \"image\": {\"width\": 64},\n  \"ambient\": [0.2, 0.2, 0.2]]\n}",
                {"scene.json:3:29: malformed JSON"}),
      // 22 characters: the input ends at column 23.
      bad_scene("TruncatedJson", R"({"image": {"width": 64)", {"scene.json:1:23: malformed JSON", "end of input"}),
      bad_scene("EmptySceneFile", "", {"scene.json:1:1: malformed JSON"}),
      bad_scene("BinaryGarbageScene", std::string("\x89PNG\r\n\x1a\n\0\0", 10), {"scene.json:1:1: malformed JSON"}),
      bad_scene("TopLevelList", "[]", {"scene.json: top level: expected an object, got an array"}),
      // Unknown keys, named by their full path.
      bad_scene("UnknownTopLevelKey", scene(R"("lihgts": [])"), {"scene.json: lihgts: unknown key"}),
      bad_scene("UnknownCameraKey", with_camera(R"("fov": 45)"), {"scene.json: camera.fov: unknown key"}),
      bad_scene("UnknownLightKey", with_light("{" + kPoint + R"(, "colour": [1,1,1]})"),
                {"scene.json: lights[0].colour: unknown key"}),
      bad_scene("KeyOfAnotherLightType", with_light("{" + kPoint + R"(, "cutoff": 30})"),
                {"scene.json: lights[0].cutoff: unknown key"}),
      bad_scene("UnknownMaterialKey", with_material(R"("kd": [1,0,0])"), {"scene.json: materials.m.kd: unknown key"}),
      bad_scene("UnknownObjectKey", R"({"objects": [{"mesh": )" + kTri + R"(, "rotation": [0,0,0]}]})",
                {"scene.json: objects[0].rotation: unknown key"}),
      // Unknown names.
      bad_scene("UnknownLightType", with_light(R"({"type": "area", "position": [0,0,2]})"),
                {"scene.json: lights[0].type: unknown light type \"area\""}),
      bad_scene("UnknownMaterialName",
                R"({"materials": {"red": {}}, "objects": [{"mesh": )" + kTri + R"(, "material": "blue"}]})",
                {"scene.json: objects[0].material: unknown material \"blue\""}),
      bad_scene("UnknownShading", scene(R"("shading": "toon")"), {"scene.json: shading:", "toon"}),
      bad_scene("UnknownReflectionModel", with_material(R"("model": "oren-nayar")"),
                {"scene.json: materials.m.model:", "oren-nayar"}),
      // Wrong types.
      bad_scene("WidthString", scene(R"("image": {"width": "64"})"),
                {"scene.json: image.width: expected an integer, got a string"}),
      bad_scene("WidthFraction", scene(R"("image": {"width": 64.5})"),
                {"scene.json: image.width: expected an integer"}),
      bad_scene("EyeString", with_camera(R"("eye": "origin")"),
                {"scene.json: camera.eye: expected 3 numbers [x, y, z], got a string"}),
      bad_scene("ComponentBoolean", scene(R"("ambient": [1, true, 1])"), {"scene.json: ambient[1]: expected a number"}),
      bad_scene("ShininessString", with_material(R"("shininess": "high")"),
                {"scene.json: materials.m.shininess: expected a number, got a string"}),
      bad_scene("MeshNumber", R"({"objects": [{"mesh": 3}]})", {"scene.json: objects[0].mesh: expected"}),
      bad_scene("DoubleSidedString", with_material(R"("double_sided": "yes")"),
                {"scene.json: materials.m.double_sided: expected true or false"}),
      // A list where an object belongs.
      bad_scene("CameraList", scene(R"("camera": [0, 0, 3])"),
                {"scene.json: camera: expected an object, got an array"}),
      bad_scene("ImageList", scene(R"("image": [64, 48])"), {"scene.json: image: expected an object, got an array"}),
      bad_scene("LightList", with_light("[0, 0, 2]"), {"scene.json: lights[0]: expected an object, got an array"}),
      bad_scene("MaterialsList", scene(R"("materials": [])"),
                {"scene.json: materials: expected an object, got an array"}),
      bad_scene("MaterialList", scene(R"("materials": {"m": [1, 0, 0]})"),
                {"scene.json: materials.m: expected an object, got an array"}),
      bad_scene("ObjectList", R"({"objects": [["tri.obj"]]})",
                {"scene.json: objects[0]: expected an object, got an array"}),
      // Colours with the wrong number of components.
      bad_scene("AmbientTwoComponents", scene(R"("ambient": [0.2, 0.2])"),
                {"scene.json: ambient: expected 3 numbers [r, g, b], got 2 values"}),
      bad_scene("LightColorFourComponents", with_light("{" + kPoint + R"(, "color": [1, 1, 1, 1]})"),
                {"scene.json: lights[0].color: expected 3 numbers [r, g, b], got 4 values"}),
      bad_scene("DiffuseOneComponent", with_material(R"("diffuse": [0.5])"),
                {"scene.json: materials.m.diffuse: expected 3 numbers [r, g, b]"}),
      bad_scene("BackgroundNumber", scene(R"("image": {"background": 0})"),
                {"scene.json: image.background: expected 3 numbers [r, g, b]"}),
      // NaN and infinity: JSON has no literal for them; 1e999 overflows a
      // double (the parser refuses it), 1e39 a float (the loader refuses it),
      // and strings are not numbers.
      bad_scene("Overflow1e999", scene(R"("ambient": [1e999, 0, 0])"), {"scene.json:1:", "malformed JSON", "1e999"}),
      bad_scene("NegativeOverflow", with_camera(R"("fov_y": -1e999)"), {"scene.json:1:", "malformed JSON"}),
      bad_scene("NaNLiteral", scene(R"("ambient": [NaN, 0, 0])"), {"scene.json:1:", "malformed JSON"}),
      bad_scene("InfinityLiteral", with_camera(R"("far": Infinity)"), {"scene.json:1:", "malformed JSON"}),
      bad_scene("NaNString", scene(R"("ambient": ["NaN", 0, 0])"),
                {"scene.json: ambient[0]: expected a number, got a string"}),
      bad_scene("InfString", with_camera(R"("far": "inf")"),
                {"scene.json: camera.far: expected a number, got a string"}),
      bad_scene("FloatOverflow", with_light("{" + kPoint + R"(, "color": [1e39, 1, 1]})"),
                {"scene.json: lights[0].color[0]: number out of range"}),
      // Negative where forbidden.
      bad_scene("NegativeShininess", with_material(R"("shininess": -1)"),
                {"scene.json: materials.m.shininess: must be >= 0, got -1"}),
      bad_scene("NegativeConstantAttenuation", with_light("{" + kPoint + R"(, "attenuation": [-1, 0, 0]})"),
                {"scene.json: lights[0].attenuation[0]: must be >= 0, got -1"}),
      bad_scene("NegativeQuadraticAttenuation", with_light("{" + kSpot + R"(, "attenuation": [1, 0, -0.5]})"),
                {"scene.json: lights[0].attenuation[2]: must be >= 0, got -0.5"}),
      bad_scene("AllZeroAttenuation", with_light("{" + kPoint + R"(, "attenuation": [0, 0, 0]})"),
                {"scene.json: lights[0].attenuation: at least one attenuation coefficient must be > 0"}),
      bad_scene("NegativeExponent", with_light("{" + kSpot + R"(, "exponent": -2})"),
                {"scene.json: lights[0].exponent: must be >= 0, got -2"}),
      // Image size: zero, negative, above 16384.
      bad_scene("WidthZero", scene(R"("image": {"width": 0})"),
                {"scene.json: image.width: must be an integer from 1 to 16384, got 0"}),
      bad_scene("HeightZero", scene(R"("image": {"height": 0})"),
                {"scene.json: image.height: must be an integer from 1 to 16384, got 0"}),
      bad_scene("WidthNegative", scene(R"("image": {"width": -64})"),
                {"scene.json: image.width: must be an integer from 1 to 16384"}),
      bad_scene("WidthAbsurd", scene(R"("image": {"width": 16385})"),
                {"scene.json: image.width: must be an integer from 1 to 16384, got 16385"}),
      bad_scene("HeightAbsurd", scene(R"("image": {"width": 16384, "height": 100000})"),
                {"scene.json: image.height: must be an integer from 1 to 16384, got 100000"}),
      bad_scene("WidthBeyondInt", scene(R"("image": {"width": 10000000000})"),
                {"scene.json: image.width: must be an integer from 1 to 16384"}),
      // Anti-aliasing: only the standard sample counts; N x N up to 16.
      bad_scene("MsaaThree", scene(R"("image": {"msaa": 3})"),
                {"scene.json: image.msaa: must be 1, 2, 4, 8 or 16 samples, got 3"}),
      bad_scene("MsaaBeyondInt", scene(R"("image": {"msaa": 4294967300})"),
                {"scene.json: image.msaa: must be 1, 2, 4, 8 or 16 samples, got 4294967300"}),
      bad_scene("SsaaZero", scene(R"("image": {"ssaa": 0})"),
                {"scene.json: image.ssaa: must be an integer from 1 to 16, got 0"}),
      // Zero-length direction vectors.
      bad_scene("DirectionalZeroDirection", with_light(R"({"type": "directional", "direction": [0, 0, 0]})"),
                {"scene.json: lights[0].direction: zero-length direction vector"}),
      bad_scene("SpotZeroDirection", with_light(R"({"type": "spot", "position": [0,0,2], "direction": [0, 0, 0]})"),
                {"scene.json: lights[0].direction: zero-length direction vector"}),
      // The camera.
      bad_scene("EyeEqualsTarget", with_camera(R"("eye": [1, 2, 3], "target": [1, 2, 3])"),
                {"scene.json: camera: eye and target are the same point"}),
      bad_scene("UpParallel", with_camera(R"("eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 0, 1])"),
                {"scene.json: camera.up: up is parallel to the view direction"}),
      bad_scene("UpAntiParallel", with_camera(R"("eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 2, 0])"),
                {"scene.json: camera.up: up is parallel to the view direction"}),
      bad_scene("UpZero", with_camera(R"("up": [0, 0, 0])"), {"scene.json: camera.up: zero-length up vector"}),
      bad_scene("NearZero", with_camera(R"("near": 0)"), {"scene.json: camera.near: must be > 0, got 0"}),
      bad_scene("NearNegative", with_camera(R"("near": -0.5)"), {"scene.json: camera.near: must be > 0, got -0.5"}),
      bad_scene("NearEqualsFar", with_camera(R"("near": 5, "far": 5)"),
                {"scene.json: camera.far: near (5) must be less than far (5)"}),
      bad_scene("NearBeyondFar", with_camera(R"("near": 10, "far": 1)"),
                {"scene.json: camera.far: near (10) must be less than far (1)"}),
      bad_scene("NearBeyondDefaultFar", with_camera(R"("near": 200)"),
                {"scene.json: camera.near: near (200) must be less than far (100)"}),
      bad_scene("FovZero", with_camera(R"("fov_y": 0)"), {"scene.json: camera.fov_y: must be in (0, 180), got 0"}),
      bad_scene("Fov180", with_camera(R"("fov_y": 180)"), {"scene.json: camera.fov_y: must be in (0, 180), got 180"}),
      bad_scene("FovNegative", with_camera(R"("fov_y": -45)"),
                {"scene.json: camera.fov_y: must be in (0, 180), got -45"}),
      bad_scene("FovAbove180", with_camera(R"("fov_y": 270)"),
                {"scene.json: camera.fov_y: must be in (0, 180), got 270"}),
      // Spot cutoff outside [0, 90].
      bad_scene("CutoffAbove90", with_light("{" + kSpot + R"(, "cutoff": 90.5})"),
                {"scene.json: lights[0].cutoff: must be in [0, 90], got 90.5"}),
      bad_scene("CutoffNegative", with_light("{" + kSpot + R"(, "cutoff": -1})"),
                {"scene.json: lights[0].cutoff: must be in [0, 90], got -1"}),
      // Inline meshes.
      bad_scene("InlineIndexOutOfRange",
                R"({"objects": [{"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1,3]]}}]})",
                {"scene.json: objects[0].mesh.triangles[0][2]: vertex index 3 out of range (3 positions)"}),
      bad_scene("InlineNegativeIndex",
                R"({"objects": [{"mesh": {"positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,-1,2]]}}]})",
                {"scene.json: objects[0].mesh.triangles[0][1]:"}),
      bad_scene("InlineNoTriangles", R"({"objects": [{"mesh": {"positions": [[0,0,0]], "triangles": []}}]})",
                {"scene.json: objects[0].mesh.triangles: a mesh needs at least one triangle"}),

      // Files that are missing or folders.
      {"MissingScene", {}, "missing.json", {"missing.json: no such file"}},
      {"SceneIsFolder", {{"scene.json/", ""}}, "scene.json", {"scene.json: is a directory, not a file"}},
      {"MissingMeshInScene",
       {{"scene.json", R"({"objects": [{"mesh": "gone.obj"}]})"}},
       "scene.json",
       {"scene.json: objects[0].mesh: gone.obj: no such file"}},
      {"MeshIsFolderInScene",
       {{"scene.json", R"({"objects": [{"mesh": "sub.ply"}]})"}, {"sub.ply/", ""}},
       "scene.json",
       {"scene.json: objects[0].mesh: sub.ply: is a directory, not a file"}},
      {"GarbageMeshInScene",
       {{"scene.json", R"({"objects": [{"mesh": "g.ply"}]})"}, {"g.ply", "#!garbage\n"}},
       "scene.json",
       {"scene.json: objects[0].mesh: g.ply: not a PLY file"}},
      {"MissingMesh", {}, "missing.obj", {"missing.obj: no such file"}},
      {"MeshIsFolder", {{"d.glb/", ""}}, "d.glb", {"d.glb: is a directory, not a file"}},
      // Garbage and empty mesh files.
      bad_mesh("GarbageObj", "g.obj", "\x7f\x01 binary garbage \xff\xfe", {"g.obj: contains no triangles"}),
      bad_mesh("GarbagePly", "g.ply", "\x7f\x01 binary garbage \xff\xfe", {"g.ply: not a PLY file"}),
      bad_mesh("GarbageStl", "g.stl", "\x7f\x01 binary garbage \xff\xfe", {"g.stl: cannot import"}),
      bad_mesh("GarbageGltf", "g.gltf", "\x7f\x01 binary garbage \xff\xfe", {"g.gltf:1:1: malformed JSON"}),
      bad_mesh("GarbageGlb", "g.glb", "\x7f\x01 binary garbage \xff\xfe", {"g.glb: not a binary glTF file"}),
      bad_mesh("EmptyObj", "e.obj", "", {"e.obj: cannot import"}),
      bad_mesh("EmptyPly", "e.ply", "", {"e.ply: not a PLY file"}),
      bad_mesh("EmptyStl", "e.stl", "", {"e.stl: cannot import"}),
      bad_mesh("EmptyGlb", "e.glb", "", {"e.glb: "}),
      // Truncated mesh files.
      // Cut inside the first face: "f 1 2" is a line, which assimp rejects.
      bad_mesh("TruncatedObj", "t.obj", fixture("square.obj").substr(0, fixture("square.obj").find("f 1 2 3") + 5),
               {"t.obj: cannot import"}),
      bad_mesh("TruncatedAsciiPly", "t.ply", fixture("square.ply").substr(0, fixture("square.ply").find("1 1 0")),
               {"t.ply: truncated: the file ends in vertex 2 of 4"}),
      bad_mesh("TruncatedBinaryPly", "t.ply", binary_ply().substr(0, binary_ply().size() - 6),
               {"t.ply: truncated: the file ends in face 1 of 2"}),
      bad_mesh("TruncatedAsciiStl", "t.stl", fixture("square.stl").substr(0, 150), {"t.stl: cannot import"}),
      bad_mesh("TruncatedBinaryStl", "t.stl", binary_stl_missing_a_facet(), {"t.stl: cannot import"}),
      bad_mesh("TruncatedGltf", "t.gltf", gltf.substr(0, gltf.size() / 2), {"t.gltf:", "malformed JSON"}),
      bad_mesh("TruncatedGlb", "t.glb", glb.substr(0, 500),
               {"t.glb: corrupt GLB: the header says 576 bytes, the file has 500"}),
      // Face indices out of range.
      bad_mesh("ObjIndexOutOfRange", "i.obj", replaced(fixture("square.obj"), "f 1 3 4", "f 1 3 5"),
               {"i.obj: cannot import", "index out of range"}),
      bad_mesh("PlyIndexOutOfRange", "i.ply", replaced(fixture("square.ply"), "3 0 2 3", "3 0 2 4"),
               {"i.ply: triangle 1: vertex index 4 out of range (4 vertices)"}),
      bad_mesh("PlyNegativeIndex", "i.ply", replaced(fixture("square.ply"), "3 0 2 3", "3 0 -1 3"),
               {"i.ply: ", "negative vertex index -1"}),
      {"GltfIndexOutOfRange",
       {{"i.gltf", replaced(gltf, "square.bin", "bad.bin")}, {"bad.bin", bad_index_bin}},
       "i.gltf",
       {"i.gltf: meshes[0].primitives[0].indices: index 7 (element 5) out of range: 4 vertices"}},
      // Meshes without faces.
      bad_mesh("ObjNoFaces", "n.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", {"n.obj: contains no triangles"}),
      bad_mesh("ObjOnlyLines", "n.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n", {"n.obj: contains no triangles"}),
      bad_mesh("PlyNoFaces", "n.ply",
               replaced(replaced(fixture("square.ply"), "element face 2", "element face 0"), "3 0 1 2\n3 0 2 3\n", ""),
               {"n.ply: contains no triangles"}),
      bad_mesh("StlNoFacets", "n.stl", "solid empty\nendsolid empty\n", {"n.stl: "}),
      {"GltfOnlyPoints",
       {{"n.gltf", replaced(gltf, R"("indices": 1})", R"("indices": 1, "mode": 0})")}, {"square.bin", bin}},
       "n.gltf",
       {"n.gltf: contains no triangles"}},
      // glTF buffers shorter than their accessors need.
      {"GltfBinShorterThanBuffer",
       {{"s.gltf", gltf}, {"square.bin", bin.substr(0, 40)}},
       "s.gltf",
       {"s.gltf: buffers[0]: byteLength is 60 but", "square.bin has only 40 bytes"}},
      {"GltfAccessorPastItsView",
       {{"s.gltf", replaced(gltf, R"("count": 4)", R"("count": 5)")}, {"square.bin", bin}},
       "s.gltf",
       {"s.gltf: accessors[0]: needs 60 bytes of bufferViews[0]", "but the view has 48"}},
      {"GltfViewPastItsBuffer",
       {{"s.gltf", replaced(gltf, R"("byteOffset": 48, "byteLength": 12)", R"("byteOffset": 52, "byteLength": 12)")},
        {"square.bin", bin}},
       "s.gltf",
       {"s.gltf: bufferViews[1]"}},
      {"GltfMissingBuffer", {{"s.gltf", gltf}}, "s.gltf", {"s.gltf: buffers[0].uri: ", "no such file"}},
      // Textures: one line naming the material and the image file.
      {"GltfTextureFileMissing",
       {{"t.gltf", textured_gltf(R"({"uri": "tiles.png"})")}, {"square.bin", bin}},
       "t.gltf",
       {"t.gltf: material \"Tiles\"", "baseColorTexture", "tiles.png: no such file"}},
      {"GltfTextureFileCorrupt",
       {{"t.gltf", textured_gltf(R"({"uri": "tiles.png"})")}, {"square.bin", bin},
        {"tiles.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0", 18)}},
       "t.gltf",
       {"t.gltf: material \"Tiles\"", "tiles.png: corrupt PNG"}},
      {"GltfTextureNotAnImage",
       {{"t.gltf", textured_gltf(R"({"uri": "tiles.png"})")}, {"square.bin", bin}, {"tiles.png", "just text\n"}},
       "t.gltf",
       {"t.gltf: material \"Tiles\"", "tiles.png: not a PNG or JPEG image"}},
      {"GltfTexcoordTheMeshLacks",
       {{"t.gltf", textured_gltf(kPngUri, 1)}, {"square.bin", bin}},
       "t.gltf",
       {"t.gltf: material \"Tiles\": its baseColor texture reads TEXCOORD_1, which the mesh does not have"}},
      {"GltfBasisuRequired",
       {{"t.gltf", textured_gltf(kPngUri, 0, R"( "extensionsUsed": ["KHR_texture_basisu"], )"
                                             R"("extensionsRequired": ["KHR_texture_basisu"],)")},
        {"square.bin", bin}},
       "t.gltf",
       {"t.gltf: extensionsRequired[0]", "KHR_texture_basisu", "is not supported"}},
      bad_mesh("GlbBinChunkShorterThanBuffer", "s.glb", replaced(glb, R"("byteLength":60})", R"("byteLength":64})"),
               {"s.glb: buffers[0]: byteLength is 64"}),
  };
}

class AppRenderBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(AppRenderBadInput, OneLineNoOutputFile) {
  const BadInput& b = GetParam();
  const fs::path dir = testing::temp_dir("render-bad-" + b.name);
  for (const File& f : b.files) {
    if (f.name.back() == '/')
      fs::create_directories(dir / f.name);
    else
      testing::write_bytes(dir / f.name, f.bytes);
  }
  expect_refused(dir, shell_quote(b.input), "image.png", {1, "valgus: " + b.input + ":", b.fragments});
}

INSTANTIATE_TEST_SUITE_P(AppRender, AppRenderBadInput, ::testing::ValuesIn(bad_inputs()),
                         [](const auto& info) { return info.param.name; });

// ---- files the command must not block on or cannot read -----------------

TEST(AppRenderFiles, FifoAsSceneDoesNotHang) {
  const fs::path dir = testing::temp_dir("render-fifo");
  ASSERT_EQ(mkfifo((dir / "scene.json").c_str(), 0644), 0);
  // Opening a FIFO for reading blocks until a writer comes: the loader must
  // refuse it unopened (the 20 s timeout turns a hang into status 124).
  expect_refused(dir, "scene.json", "image.png", {1, "valgus: scene.json: is not a regular file", {}});
}

TEST(AppRenderFiles, DeviceAsMesh) {
  const fs::path dir = testing::temp_dir("render-device");
  testing::write_bytes(dir / "scene.json", R"({"objects": [{"mesh": "/dev/zero"}]})");
  expect_refused(dir, "scene.json", "image.png",
                 {1, "valgus: scene.json: objects[0].mesh: /dev/zero: is not a regular file", {}});
}

TEST(AppRenderFiles, UnreadableSceneAndMesh) {
  if (geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  const fs::path dir = testing::temp_dir("render-unreadable");
  testing::write_bytes(dir / "scene.json", R"({"objects": [{"mesh": "square.obj"}]})");
  fs::copy_file(testing::source_path("tests/data/cli/square.obj"), dir / "square.obj");
  fs::permissions(dir / "square.obj", fs::perms::none);
  expect_refused(dir, "scene.json", "image.png",
                 {1, "valgus: scene.json: objects[0].mesh: square.obj: cannot be read: Permission denied", {}});
  expect_refused(dir, "square.obj", "image.png", {1, "valgus: square.obj: cannot be read: Permission denied", {}});
  fs::permissions(dir / "scene.json", fs::perms::none);
  expect_refused(dir, "scene.json", "image.png", {1, "valgus: scene.json: cannot be read: Permission denied", {}});
}

// ---- the output path -----------------------------------------------------

// A valid scene, so that only the output can be at fault.
fs::path good_scene_dir(const std::string& name) {
  const fs::path dir = testing::temp_dir("render-out-" + name);
  testing::write_bytes(dir / "scene.json", scene(R"("image": {"width": 16, "height": 16})"));
  return dir;
}

TEST(AppRenderOutput, UnknownExtension) {
  expect_refused(good_scene_dir("bmp"), "scene.json", "image.bmp",
                 {1, "valgus: out/image.bmp: unknown image format '.bmp' (use .png, .ppm or .exr)", {}});
}

TEST(AppRenderOutput, UnknownExtensionIsReportedBeforeTheSceneIsRead) {
  // The scene does not exist: the output's format is what gets reported, so
  // no time is spent loading and rendering an image that cannot be written.
  const fs::path dir = testing::temp_dir("render-out-first");
  const auto r = run_render(dir, "missing.json -o image.tga");
  expect_message(r, {1, "valgus: image.tga: unknown image format '.tga' (use .png, .ppm or .exr)", {}}, "format first");
}

TEST(AppRenderOutput, NoExtension) {
  expect_refused(good_scene_dir("noext"), "scene.json", "image", {1, "valgus: out/image: unknown image format", {}});
}

TEST(AppRenderOutput, OutputIsAFolder) {
  const fs::path dir = good_scene_dir("folder");
  fs::create_directories(dir / "image.png");
  const auto r = run_render(dir, "scene.json -o image.png");
  expect_message(r, {1, "valgus: image.png: is a directory", {}}, "output is a folder");
  EXPECT_TRUE(fs::is_directory(dir / "image.png"));
  EXPECT_TRUE(fs::is_empty(dir / "image.png"));
}

TEST(AppRenderOutput, FolderOfOutputMissing) {
  const fs::path dir = good_scene_dir("nofolder");
  const auto r = run_render(dir, "scene.json -o missing/image.png");
  expect_message(r, {1, "valgus: missing/image.png: cannot create file", {}}, "folder missing");
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

// ---- misuse of the command line: status 2 --------------------------------

struct Misuse {
  std::string name;
  std::string args;      // after `valgus render`, before `-o out/image.png`
  std::string mentions;  // the option or problem the message must name
};

std::ostream& operator<<(std::ostream& os, const Misuse& m) { return os << m.name; }

class AppRenderMisuse : public ::testing::TestWithParam<Misuse> {};

TEST_P(AppRenderMisuse, ExitsTwoNoOutputFile) {
  const Misuse& m = GetParam();
  expect_refused(good_scene_dir("misuse-" + m.name), m.args, "image.png", {2, "valgus: ", {m.mentions}});
}

INSTANTIATE_TEST_SUITE_P(AppRender, AppRenderMisuse,
                         ::testing::Values(Misuse{"NoInput", "", "input"},
                                           Misuse{"UnknownFlag", "scene.json --bogus", "--bogus"},
                                           Misuse{"ThreadsZero", "scene.json --threads 0", "--threads"},
                                           Misuse{"ThreadsNegative", "scene.json --threads -3", "--threads"},
                                           Misuse{"RepeatZero", "scene.json --repeat 0", "--repeat"},
                                           Misuse{"RepeatNotANumber", "scene.json --repeat many", "--repeat"},
                                           Misuse{"WidthZero", "scene.json --width 0", "--width"},
                                           Misuse{"HeightZero", "scene.json --height 0", "--height"},
                                           Misuse{"WidthAbsurd", "scene.json --width 16385", "--width"},
                                           Misuse{"HeightAbsurd", "scene.json --height 1000000", "--height"},
                                           Misuse{"WidthFraction", "scene.json --width 64.5", "--width"},
                                           Misuse{"TwoInputs", "scene.json scene.json", "scene.json"},
                                           Misuse{"RendererUnknown", "scene.json --renderer path", "--renderer"},
                                           Misuse{"ModelUnknown", "scene.json --model plastic", "--model"},
                                           Misuse{"ToonBandsWithoutToon", "scene.json --toon-bands 3", "--toon-bands"},
                                           Misuse{"ArtUnknown", "scene.json --art watercolour", "--art"},
                                           Misuse{"OutlineWidthZero", "scene.json --outline-width 0", "--outline-width"},
                                           Misuse{"OutlineColorTwo", "scene.json --outline-color 1,0", "--outline-color"},
                                           Misuse{"OutlineColorAboveOne", "scene.json --outline-color 2,0,0", "--outline-color"},
                                           Misuse{"OutlineEdgesUnknown", "scene.json --outline-edges ridge", "--outline-edges"},
                                           Misuse{"OutlineHiddenUnknown", "scene.json --outline-hidden dotted", "--outline-hidden"},
                                           Misuse{"OutlineMethodUnknown", "scene.json --outline-method sobel", "--outline-method"},
                                           Misuse{"OutlineScreenDashed", "scene.json --outline-method screen --outline-hidden dashed", "--outline-hidden"},
                                           Misuse{"SppZero", "scene.json --renderer ray --spp 0", "--spp"},
                                           Misuse{"MaxDepthOverCap", "scene.json --renderer ray --max-depth 65",
                                                  "--max-depth"},
                                           Misuse{"MaxDepthNegative", "scene.json --max-depth -1", "--max-depth"},
                                           Misuse{"ShadowSamplesZero", "scene.json --shadow-samples 0",
                                                  "--shadow-samples"},
                                           Misuse{"ShadowMethodUnknown", "scene.json --shadow-method stencil",
                                                  "--shadow-method"},
                                           Misuse{"ShadowMapSizeZero", "scene.json --shadow-method map --shadow-map-size 0",
                                                  "--shadow-map-size"},
                                           Misuse{"ShadowMapSizeOverCap", "scene.json --shadow-map-size 8193",
                                                  "--shadow-map-size"},
                                           Misuse{"RayTracedFrames", "scene.json --renderer ray --frames 0:1",
                                                  "--frames"},
                                           Misuse{"MsaaThree", "scene.json --msaa 3", "--msaa"},
                                           Misuse{"MsaaZero", "scene.json --msaa 0", "--msaa"},
                                           Misuse{"SsaaZero", "scene.json --ssaa 0", "--ssaa"},
                                           Misuse{"SsaaOverCap", "scene.json --ssaa 17", "--ssaa"},
                                           Misuse{"MsaaRayTraced", "scene.json --renderer ray --msaa 4", "--spp"}),
                         [](const auto& info) { return info.param.name; });

TEST(AppRenderMisuseOutput, OutputFlagWithoutValue) {
  const fs::path dir = good_scene_dir("o-without-value");
  const auto r = run_render(dir, "scene.json -o");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--output"), std::string::npos) << r.err;
  EXPECT_EQ(listing(dir), "scene.json ");
}

}  // namespace
}  // namespace valgus
