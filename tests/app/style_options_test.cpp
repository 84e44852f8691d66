// `valgus render MESH` with the style options (docs/npr.md, "From the command
// line"): a mesh file rendered as toon or with outlines without a scene file.
// Positions are worked out from the documented framing of a model file
// (render_command_test.cpp: the square fixture seen head-on has its half
// side at (H / 2) cos(22.5 deg) / (1.05 sqrt 2) pixels from the centre).
#include "app/cli.h"

#include <valgus/image.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

namespace valgus {
namespace {

namespace fs = std::filesystem;
using testing::run_render;
using testing::shell_quote;

SrgbImage render_codes(const std::string& name, const std::string& mesh, const std::string& options) {
  const fs::path dir = testing::temp_dir("style-" + name);
  const auto r = run_render(dir, shell_quote(testing::source_path(mesh)) + " " + options + " -o out.png");
  EXPECT_EQ(r.status, 0) << r.err;
  const Image linear = read_png((dir / "out.png").string());
  SrgbImage codes(linear.width, linear.height);
  for (int i = 0; i < linear.width * linear.height; ++i)
    for (int c = 0; c < 3; ++c) codes.rgb[3 * i + c] = srgb_encode_8bit(linear.pixels[i][c]);
  return codes;
}

std::tuple<int, int, int> code_at(const SrgbImage& image, int x, int y) {
  const std::uint8_t* p = image.rgb.data() + 3 * (y * image.width + x);
  return {p[0], p[1], p[2]};
}

TEST(AppStyleOptions, OutlineOptionsDrawTheSquaresBoundaryInTheirColour) {
  // W = 80, H = 60: the left edge at X = 40 - 30 cos(22.5 deg) / (1.05 sqrt 2)
  // = 21.33; a 3-pixel line covers pixel 21 (centre 0.17 from it) fully.
  const double edge = 40 - 30 * std::cos(glm::radians(22.5)) / (1.05 * std::sqrt(2.0));
  const int x = int(std::floor(edge));
  ASSERT_EQ(x, 21);
  const std::string view = "--orbit 0,0 --width 80 --height 60 ";
  const SrgbImage lined = render_codes("boundary", "tests/data/cli/square.obj",
                                       view + "--outline-width 3 --outline-color 1,0,0");
  EXPECT_EQ(code_at(lined, x, 30), std::make_tuple(255, 0, 0));
  EXPECT_NE(code_at(lined, 40, 30), std::make_tuple(255, 0, 0));  // the inside is not outlined
  // A single flat face has boundary edges but no silhouette: asking for
  // silhouettes only leaves no line.
  const SrgbImage none = render_codes("silhouette", "tests/data/cli/square.obj",
                                      view + "--outline-width 3 --outline-color 1,0,0 --outline-edges silhouette");
  EXPECT_NE(code_at(none, x, 30), std::make_tuple(255, 0, 0));
}

TEST(AppStyleOptions, ToonModelQuantisesTheSphere) {
  // With N bands a toon surface takes at most N diffuse tones, each with or
  // without the highlight and the rim: at most 4N colours and the background.
  auto colours = [](const SrgbImage& image) {
    std::set<std::tuple<int, int, int>> set;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) set.insert(code_at(image, x, y));
    return set.size();
  };
  const std::string view = "--width 160 --height 120 ";
  const std::size_t toon = colours(render_codes("toon", "examples/meshes/sphere.obj", view + "--model toon --toon-bands 2"));
  EXPECT_GE(toon, 3u);
  EXPECT_LE(toon, 9u);
  const std::size_t phong = colours(render_codes("phong", "examples/meshes/sphere.obj", view));
  EXPECT_GT(phong, 50u);  // the same sphere in smooth Phong shading
}

}  // namespace
}  // namespace valgus
