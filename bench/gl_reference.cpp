// gl_reference: renders a valgus scene file with OpenGL on Mesa's llvmpipe,
// the reference valgus is measured against (issue 4, docs/performance.md).
//
//   gl_reference SCENE [-o out.png] [--width W] [--height H] [--repeat N]
//                [--warmup K] [--msaa N] [--stats-json] [--shadow-map-size N]
//                [--texture-format half|unorm8]
//                                                   (LP_NUM_THREADS=T sets llvmpipe's threads)
//
// The scene is read by valgus::load_scene itself, so meshes, normals,
// materials, lights and camera are exactly what valgus renders. Timing: K
// untimed frames (shader JIT, first-touch of buffers), then N frames each
// glClear + every draw (+ the multisample resolve blit with --msaa) + glFinish
// into a GL_SRGB8_ALPHA8 target. The image
// for --output is one more frame into an RGBA32F target, encoded with the
// exact IEC 61966-2-1 curve by valgus::write_image (llvmpipe's own sRGB8
// encoding is approximate, a code off for some values).
#include "gl_api.h"
#include "gl_context.h"
#include "gl_scene.h"
#include "gl_target.h"

#include <valgus/error.h>
#include <valgus/image.h>
#include <valgus/scene_io.h>

#include <CLI/CLI.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <cstdio>
#include <string>
#include <vector>

namespace {

struct Options {
  std::string scene;
  std::string output;
  int width = 0, height = 0;  // 0: the scene's own
  int repeat = 1;
  int warmup = 3;
  int msaa = 1;  // samples per pixel; valgus's scene image.msaa is ignored here
  bool stats_json = false;
  int shadow_map_size = 0;  // 0: no shadows
  valgus::bench::TexelFormat texels = valgus::bench::TexelFormat::half;
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Peak resident set size of this process so far, in MiB (2^20 bytes).
double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux reports KiB
}

// Bytes of the mesh data as valgus::load_scene holds it (positions, normals,
// triangles, per-triangle materials): the base of issue 4's memory budget.
double mesh_mb(const valgus::Scene& scene) {
  size_t bytes = 0;
  for (const valgus::Mesh& m : scene.meshes)
    bytes += (m.positions.size() + m.normals.size()) * sizeof(glm::vec3) + m.triangles.size() * sizeof(glm::uvec3) +
             m.triangle_material.size() * sizeof(std::uint32_t);
  return bytes / (1024.0 * 1024.0);
}

// Bytes of the decoded textures as valgus holds them (every mip level, as
// float texels or as 8-bit codes): part of what a textured scene must keep
// in memory.
double texture_mb(const valgus::Scene& scene) {
  size_t bytes = 0;
  for (const valgus::Texture& t : scene.textures)
    for (const valgus::TextureLevel& level : t.levels)
      bytes += level.texels.size() * sizeof(float) + level.rgba8.size() * sizeof(level.rgba8[0]);
  return bytes / (1024.0 * 1024.0);
}

std::string json_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

void check_gl(const char* when) {
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    throw valgus::Error(std::string("OpenGL: error ") + std::to_string(error) + " " + when);
}

void run(const Options& options) {
  using namespace valgus;
  Scene scene = is_model_file(options.scene) ? load_model_scene(options.scene) : load_scene(options.scene);
  if (options.width) scene.width = options.width;
  if (options.height) scene.height = options.height;

  bench::GlContext context;
  std::fprintf(stderr, "gl_reference: GL_RENDERER = %s\n", context.renderer().c_str());
  const bench::GlScene gl_scene(scene, options.shadow_map_size, options.texels);
  gl_scene.render_shadow_maps();  // once, outside the timed frames, as valgus does for a still camera
  check_gl("while rendering the shadow maps");
  const bench::RenderTarget srgb_target(GL_SRGB8_ALPHA8, scene.width, scene.height, options.msaa);

  for (int i = 0; i < options.warmup; ++i) {
    gl_scene.draw(srgb_target);
    srgb_target.resolve();
    glFinish();
  }
  check_gl("while drawing");
  std::vector<double> frame_ms;
  frame_ms.reserve(static_cast<size_t>(options.repeat));
  for (int i = 0; i < options.repeat; ++i) {
    const auto start = std::chrono::steady_clock::now();
    gl_scene.draw(srgb_target);
    srgb_target.resolve();
    glFinish();
    frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  check_gl("while timing");

  if (!options.output.empty()) {
    const bench::RenderTarget linear_target(GL_RGBA32F, scene.width, scene.height, options.msaa);
    gl_scene.draw(linear_target);
    const Image image = linear_target.read_linear();
    check_gl("while reading the float image back");
    write_image(options.output, image);
  }

  const double median_ms = median(frame_ms);
  const double min_ms = *std::min_element(frame_ms.begin(), frame_ms.end());
  if (options.stats_json) {
    std::printf("{\"frames\":%d,\"median_ms\":%.3f,\"min_ms\":%.3f,\"triangles\":%llu,\"width\":%d,"
                "\"height\":%d,\"renderer\":\"%s\",\"peak_rss_mb\":%.1f,\"mesh_mb\":%.1f,\"texture_mb\":%.1f}\n",
                options.repeat, median_ms, min_ms, static_cast<unsigned long long>(gl_scene.triangles()),
                scene.width, scene.height, json_escape(context.renderer()).c_str(), peak_rss_mb(), mesh_mb(scene),
                texture_mb(scene));
  } else {
    std::printf("%s: %llu triangles at %dx%d on %s: median %.3f ms, min %.3f ms over %d frames\n",
                options.scene.c_str(), static_cast<unsigned long long>(gl_scene.triangles()), scene.width,
                scene.height, context.renderer().c_str(), median_ms, min_ms, options.repeat);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"gl_reference: render a valgus scene with OpenGL on Mesa's llvmpipe and time it"};
  app.add_option("scene", options.scene, "scene file (.json) or mesh file")->required();
  app.add_option("-o,--output", options.output, "image of the float-target render (PNG, exact sRGB)");
  app.add_option("--width", options.width, "override the scene's width")->check(CLI::Range(1, 16384));
  app.add_option("--height", options.height, "override the scene's height")->check(CLI::Range(1, 16384));
  app.add_option("--repeat", options.repeat, "timed frames")->check(CLI::Range(1, 100000));
  app.add_option("--warmup", options.warmup, "untimed frames before timing")->check(CLI::Range(0, 1000));
  app.add_flag("--stats-json", options.stats_json, "print the timing as one JSON line");
  app.add_option("--msaa", options.msaa, "multisampled targets with N samples, resolved by a blit (default 1)")
      ->check(CLI::IsMember({1, 2, 4, 8, 16}));
  app.add_option("--shadow-map-size", options.shadow_map_size,
                 "shadow maps of N x N for the lights with \"shadows\": true, as valgus --shadow-method map "
                 "(default: no shadows)")
      ->check(CLI::Range(16, 8192));
  const std::map<std::string, valgus::bench::TexelFormat> texel_formats{{"half", valgus::bench::TexelFormat::half},
                                                                        {"unorm8", valgus::bench::TexelFormat::unorm8}};
  app.add_option("--texture-format", options.texels,
                 "texels of valgus's mip levels as half floats (default) or 8-bit codes (sRGB for colour maps)")
      ->transform(CLI::CheckedTransformer(texel_formats, CLI::ignore_case));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gl_reference: %s\n", e.what());
    return 1;
  }
  return 0;
}
