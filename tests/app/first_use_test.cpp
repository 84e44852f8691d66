// First use of `valgus render` on model files no one here wrote: hard edges
// of an STL cube, the framing of Suzanne at any aspect, a floor a front
// view would see edge-on, and the command's messages (issue 8).
#include "app/cli.h"

#include <valgus/image.h>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <string>

namespace valgus {
namespace {

namespace fs = std::filesystem;
using testing::run_render;
using testing::shell_quote;

int code(double linear) {
  const double v = std::clamp(linear, 0.0, 1.0);
  const double e = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
  return int(std::floor(e * 255 + 0.5));
}

int green_code(const Image& image, int x, int y) { return int(std::lround(srgb_encode(image.at(x, y)[1]) * 255)); }

// The project's reference data, present in CI beside the checkout.
std::string shared_file(const std::string& relative) {
  for (const char* up : {"/../shared/data/", "/../../shared/data/"}) {
    const std::string path = std::string(VALGUS_SOURCE_DIR) + up + relative;
    if (fs::exists(path)) return path;
  }
  return {};
}

// An ASCII STL cube [-1, 1]^3 with its facet normals, 2 triangles a face.
std::string stl_cube() {
  std::string s = "solid cube\n";
  auto facet = [&](glm::vec3 n, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "facet normal %g %g %g\n outer loop\n  vertex %g %g %g\n  vertex %g %g %g\n  vertex %g %g %g\n"
                  " endloop\nendfacet\n",
                  n.x, n.y, n.z, a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z);
    s += buf;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (float sign : {-1.0f, 1.0f}) {
      glm::vec3 n(0), u(0), v(0);
      n[axis] = sign;
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = 1;
      if (sign < 0) std::swap(u, v);  // counter-clockwise seen from outside
      const glm::vec3 c = n;
      facet(n, c - u - v, c + u - v, c + u + v);
      facet(n, c - u - v, c + u + v, c - u + v);
    }
  return s + "endsolid cube\n";
}

// Each face of the cube must be one flat colour, the one its facet normal
// predicts under the documented default lights (docs/scene-format.md,
// "Model files"): the camera at azimuth 35°, elevation 25° has back axis
// b = (cos 25 sin 35, sin 25, cos 25 cos 35), right r = (cos 35, 0, −sin 35),
// up u = b × r; the key, fill and rim lights come from (−1, 1, 1), (1, −0.2,
// 0.8), (0.3, 1, −1.2) in (r, u, b), at 0.8, 0.25, 0.3. With k_d = 0.8,
// k_a = 1 and ambient 0.1 a face of normal n shows
// 0.1 + 0.8 Σ L max(n·l, 0). Smoothed normals would shade a gradient instead.
TEST(FirstUse, StlCubeKeepsHardEdges) {
  const fs::path dir = testing::temp_dir("first-use-stl");
  testing::write_bytes(dir / "cube.stl", stl_cube());
  const auto r = run_render(dir, "cube.stl --width 200 --height 150 -o cube.png");
  ASSERT_EQ(r.status, 0) << r.err;
  const double az = 35 * M_PI / 180, el = 25 * M_PI / 180;
  const glm::dvec3 b(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  const glm::dvec3 right(std::cos(az), 0, -std::sin(az));
  const glm::dvec3 up = glm::cross(b, right);
  const glm::dvec3 from[3] = {{-1, 1, 1}, {1, -0.2, 0.8}, {0.3, 1, -1.2}};
  const double power[3] = {0.8, 0.25, 0.3};
  auto shade = [&](glm::dvec3 n) {
    double sum = 0;
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3 l = glm::normalize(from[i].x * right + from[i].y * up + from[i].z * b);
      sum += power[i] * std::max(glm::dot(n, l), 0.0);
    }
    return code(0.1 + 0.8 * sum);
  };
  // The three faces the camera sees: +x, +y, +z.
  const int expected[3] = {shade({1, 0, 0}), shade({0, 1, 0}), shade({0, 0, 1})};
  const Image image = read_png((dir / "cube.png").string());
  std::map<int, int> count;
  int lit = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (const int g = green_code(image, x, y); g > 0) ++count[g], ++lit;
  int on_faces = 0;
  for (int e : expected) {
    EXPECT_GT(count[e], lit / 10) << "face colour " << e << " should cover a good part of the cube";
    on_faces += count[e];
  }
  // All but the anti-aliasing-free edges' few pixels are one of the three.
  EXPECT_EQ(on_faces, lit) << expected[0] << " " << expected[1] << " " << expected[2];
  EXPECT_NE(expected[0], expected[1]);
  EXPECT_NE(expected[1], expected[2]);
}

// The Cornell floor lies in y = 0: a camera on the horizon sees it edge-on
// (nothing). The default view from 25° above sees it as a quad covering more
// than a tenth of the image (a flat square at 25° fills about 14 %).
TEST(FirstUse, FloorSeenFromAbove) {
  const fs::path dir = testing::temp_dir("first-use-floor");
  const auto r = run_render(dir, shell_quote(testing::source_path("tests/data/cli/cbox_floor.obj")) +
                                     " --width 160 --height 120 -o floor.png");
  ASSERT_EQ(r.status, 0) << r.err;
  const Image image = read_png((dir / "floor.png").string());
  int lit = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) lit += green_code(image, x, y) > 0;
  EXPECT_GT(lit, image.width * image.height / 10);
  // Seen edge-on from the horizon, nothing is drawn, and the command says so.
  const auto flat = run_render(dir, shell_quote(testing::source_path("tests/data/cli/cbox_floor.obj")) +
                                        " --orbit 0,0 --width 160 --height 120 -o edge.png");
  EXPECT_EQ(flat.status, 0);
  EXPECT_NE(flat.err.find("valgus: warning: nothing visible: all 2 triangles were culled"), std::string::npos)
      << flat.err;
}

// Suzanne (Khronos sample, 3936 triangles) at 300 x 900: the framing fits the
// narrow width, so no pixel of the outermost rows and columns is covered.
// (Its metallic-roughness texture makes it glossy metal, whose highlights
// may clip; that the default lights do not clip a diffuse white is
// SceneModel.DefaultLightsDoNotClipWhite.)
TEST(FirstUse, SuzanneInFrameAtAnyAspect) {
  const std::string suzanne = shared_file("meshes/gltf/Suzanne/Suzanne.gltf");
  if (suzanne.empty()) GTEST_SKIP() << "../shared/data not found";
  const fs::path dir = testing::temp_dir("first-use-suzanne");
  for (const auto& [w, h] : {std::pair{300, 900}, std::pair{900, 300}}) {
    const std::string out = "s" + std::to_string(w) + ".png";
    const auto r = run_render(dir, shell_quote(suzanne) + " --width " + std::to_string(w) + " --height " +
                                       std::to_string(h) + " -o " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    const Image image = read_png((dir / out).string());
    int lit = 0, border = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int g = green_code(image, x, y);
        lit += g > 0;
        border += g > 0 && (x < 2 || y < 2 || x >= w - 2 || y >= h - 2);
      }
    EXPECT_EQ(border, 0) << w << "x" << h;
    EXPECT_GT(lit, w * h / 20) << w << "x" << h;
  }
}

TEST(FirstUse, Messages) {
  const fs::path dir = testing::temp_dir("first-use-messages");
  const std::string square = shell_quote(testing::source_path("tests/data/cli/square.obj"));
  // One line on success: name, size, triangles, time.
  const auto ok = run_render(dir, square + " --width 64 --height 48 -o out.png", "true", false);
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(std::regex_match(ok.err, std::regex("wrote out\\.png \\(64×48, 2 triangles, [0-9]+\\.[0-9] ms\\)\n")))
      << ok.err;
  const auto version = testing::run_valgus("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.output, "valgus 0.1\n");
  const auto bogus = testing::run_valgus("bogus");
  EXPECT_EQ(bogus.status, 2);
  EXPECT_NE(bogus.output.find("valgus: unknown subcommand 'bogus' (valgus has render, color"), std::string::npos)
      << bogus.output;
  testing::write_bytes(dir / "tri.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const auto off = run_render(dir, "tri.off -o tri.png");
  EXPECT_EQ(off.status, 1);
  EXPECT_EQ(off.err, "valgus: tri.off: unsupported input type .off (valgus reads .json .gltf .glb .obj .ply .stl, "
                     "or - for a JSON scene on stdin)\n");
  EXPECT_FALSE(fs::exists(dir / "tri.png"));
}

// glTF 2.0 §3.12: an extension the file only uses is ignored with one line;
// one it requires that valgus does not support is an error (no image).
TEST(FirstUse, GltfExtensions) {
  const fs::path dir = testing::temp_dir("first-use-gltf-ext");
  fs::copy_file(testing::source_path("tests/data/cli/square.bin"), dir / "square.bin");
  std::string gltf = testing::read_bytes(testing::source_path("tests/data/cli/square.gltf"));
  const std::size_t brace = gltf.find('{');
  testing::write_bytes(dir / "used.gltf", gltf.substr(0, brace + 1) +
                                              R"("extensionsUsed": ["KHR_materials_clearcoat", "KHR_lights_punctual"],)" +
                                              gltf.substr(brace + 1));
  const auto used = run_render(dir, "used.gltf -o used.png");
  EXPECT_EQ(used.status, 0) << used.err;
  EXPECT_NE(used.err.find("valgus: used.gltf: ignoring KHR_materials_clearcoat\n"), std::string::npos) << used.err;
  EXPECT_EQ(used.err.find("KHR_lights_punctual"), std::string::npos) << used.err;
  testing::write_bytes(dir / "required.gltf",
                       gltf.substr(0, brace + 1) +
                           R"("extensionsUsed": ["KHR_draco_mesh_compression"], "extensionsRequired": ["KHR_draco_mesh_compression"],)" +
                           gltf.substr(brace + 1));
  const auto required = run_render(dir, "required.gltf -o required.png");
  EXPECT_EQ(required.status, 1);
  // One line naming the required extension and that valgus cannot draw it.
  EXPECT_NE(required.err.find("extensionsRequired[0]: KHR_draco_mesh_compression"), std::string::npos) << required.err;
  EXPECT_NE(required.err.find("is not supported"), std::string::npos) << required.err;
  EXPECT_EQ(std::count(required.err.begin(), required.err.end(), '\n'), 1) << required.err;
  EXPECT_FALSE(fs::exists(dir / "required.png"));
}

// "-" reads the scene from stdin; "-o -" writes the image to stdout in the
// --format given: a PPM of the same pixels as the PNG.
TEST(FirstUse, StdinAndStdout) {
  const fs::path dir = testing::temp_dir("first-use-stdio");
  testing::write_bytes(dir / "scene.json", R"({"image": {"width": 8, "height": 6, "background": [1, 0, 0]}})");
  const auto png = run_render(dir, "- -o in.png < scene.json");
  ASSERT_EQ(png.status, 0) << png.err;
  EXPECT_EQ(green_code(read_png((dir / "in.png").string()), 3, 3), 0);
  const auto ppm = testing::run_shell("cd " + shell_quote(dir.string()) + " && " + VALGUS_BINARY +
                                      " render --quiet - -o - --format ppm < scene.json");
  ASSERT_EQ(ppm.status, 0);
  // P6, 8 x 6, 255, then 48 red pixels.
  const std::string header = "P6\n8 6\n255\n";
  ASSERT_EQ(ppm.output.substr(0, header.size()), header);
  ASSERT_EQ(ppm.output.size(), header.size() + 8 * 6 * 3);
  EXPECT_EQ(static_cast<unsigned char>(ppm.output[header.size()]), 255);
  EXPECT_EQ(static_cast<unsigned char>(ppm.output[header.size() + 1]), 0);
  EXPECT_EQ(run_render(dir, "- -o - < scene.json").status, 2);  // -o - needs --format
  for (const auto& entry : fs::directory_iterator(fs::temp_directory_path()))
    EXPECT_EQ(entry.path().filename().string().rfind("valgus-stdout-", 0), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace valgus
