// `valgus color checker -o FILE [--illuminant I] [--observer 1931|1964]
//  [--json]`: the 24 ColorChecker patches computed from BabelColor's
// reflectances under an illuminant, beside BabelColor's published sRGB, and
// the CIEDE2000 difference between the two. Conventions: docs/color.md,
// "The ColorChecker chart".
#include "app/color_subcommands.h"
#include "image/patch_chart.h"

#include <valgus/color/cielab.h>
#include <valgus/color/colorchecker.h>
#include <valgus/color/delta_e.h>
#include <valgus/color/illuminant.h>
#include <valgus/color/spaces.h>
#include <valgus/color/spectrum_color.h>
#include <valgus/image.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace valgus::app {
namespace {

// BabelColor clipped its one out-of-gamut patch (cyan) channel by channel;
// the computed half does the same so the halves are comparable.
constexpr GamutMapping kMapping = GamutMapping::clip;

struct PatchResult {
  const ColorCheckerPatch* patch;
  SpectrumColor computed;
  glm::ivec3 published_8bit;  // BabelColor's values rounded
  double delta_e;
};

// The colour a display shows for encoded sRGB `v` (0..1), as CIELAB
// relative to D65 (sRGB's white): both halves are compared as shown.
glm::dvec3 shown_lab(const glm::dvec3& v) { return xyz_to_lab(to_xyz("srgb", v)); }

glm::vec3 linear_of_8bit(const glm::ivec3& code) {
  return {srgb_decode(code.x / 255.0f), srgb_decode(code.y / 255.0f), srgb_decode(code.z / 255.0f)};
}

struct CheckerArgs {
  std::string output;
  std::string illuminant = "D65";
  std::string observer = "1931";
  bool json = false;
};

std::vector<PatchResult> measure(const CheckerArgs& args) {
  const Spectrum illuminant = illuminant_by_name(args.illuminant);
  const Observer& observer = observer_by_name(args.observer);
  std::vector<PatchResult> results;
  for (const ColorCheckerPatch& p : colorchecker_patches()) {
    const SpectrumColor c = reflectance_color(p.reflectance, illuminant, observer, kMapping);
    const glm::ivec3 published(std::lround(p.srgb_8bit.x), std::lround(p.srgb_8bit.y), std::lround(p.srgb_8bit.z));
    results.push_back({&p, c, published, delta_e_2000(shown_lab(c.srgb), shown_lab(p.srgb_8bit / 255.0))});
  }
  return results;
}

nlohmann::ordered_json triple(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
nlohmann::ordered_json triple(const glm::ivec3& v) { return {v.x, v.y, v.z}; }

void run_checker(const CheckerArgs& args) {
  const std::vector<PatchResult> results = measure(args);
  const std::string observer = observer_by_name(args.observer).name;
  double sum = 0;
  const PatchResult* worst = &results.front();
  for (const PatchResult& r : results) {
    sum += r.delta_e;
    if (r.delta_e > worst->delta_e) worst = &r;
  }
  const double mean = sum / results.size();

  std::vector<ChartPatch> chart;
  for (const PatchResult& r : results) {
    char note[64];
    std::snprintf(note, sizeof note, "ΔE00 %.2f%s", r.delta_e, r.computed.in_gamut ? "" : ", clipped");
    chart.push_back({linear_of_8bit(r.computed.srgb_8bit()), linear_of_8bit(r.published_8bit),
                     std::to_string(r.patch->number) + " " + r.patch->name, note});
  }
  write_image(args.output, draw_patch_chart(chart, "ColorChecker under " + args.illuminant + ", " + observer +
                                                       ":  left computed,  right BabelColor sRGB (D65)"));

  if (args.json) {
    nlohmann::ordered_json patches = nlohmann::ordered_json::array();
    for (const PatchResult& r : results)
      patches.push_back({{"number", r.patch->number},
                         {"name", r.patch->name},
                         {"srgb_computed", triple(r.computed.srgb)},
                         {"srgb_8bit_computed", triple(r.computed.srgb_8bit())},
                         {"srgb_8bit_published", triple(r.patch->srgb_8bit)},
                         {"in_gamut", r.computed.in_gamut},
                         {"delta_e_2000", r.delta_e}});
    const nlohmann::ordered_json doc = {{"illuminant", args.illuminant},
                                        {"observer", observer},
                                        {"gamut_mapping", "clip"},
                                        {"image", args.output},
                                        {"patches", patches},
                                        {"delta_e_2000_mean", mean},
                                        {"delta_e_2000_max", worst->delta_e}};
    std::printf("%s\n", doc.dump(2).c_str());
    return;
  }
  std::printf("ColorChecker (BabelColor Avg.) under %s, %s observer; sRGB clipped\n", args.illuminant.c_str(),
              observer.c_str());
  std::printf("%2s  %-20s  %-11s  %-11s  %-8s  %s\n", "#", "patch", "computed", "published", "in gamut", "ΔE2000");
  for (const PatchResult& r : results) {
    const glm::ivec3 c = r.computed.srgb_8bit(), p = r.published_8bit;
    std::printf("%2d  %-20s  %3d %3d %3d  %3d %3d %3d  %-8s  %.4f\n", r.patch->number, r.patch->name.c_str(), c.x,
                c.y, c.z, p.x, p.y, p.z, r.computed.in_gamut ? "yes" : "no", r.delta_e);
  }
  std::printf("mean ΔE2000 %.4f, max %.4f (%d %s)\n", mean, worst->delta_e, worst->patch->number,
              worst->patch->name.c_str());
}

}  // namespace

void add_checker_command(CLI::App& color) {
  auto args = std::make_shared<CheckerArgs>();
  CLI::App* cmd = color.add_subcommand(
      "checker", "the 24 ColorChecker patches from their reflectances beside BabelColor's sRGB, with ΔE2000");
  cmd->add_option("-o,--output", args->output, "image to write (.png, .ppm or .exr)")->required();
  cmd->add_option("--illuminant", args->illuminant, std::string(kIlluminantForms) + " (default D65)");
  cmd->add_option("--observer", args->observer, "1931 (2°, default) or 1964 (10°)");
  cmd->add_flag("--json", args->json, "print JSON instead of the table");
  cmd->callback([args] { run_checker(*args); });
}

}  // namespace valgus::app
