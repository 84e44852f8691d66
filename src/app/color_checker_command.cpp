// `valgus color checker -o FILE [--illuminant I] [--observer 1931|1964]
//  [--chart FILE.csv] [--json]`: the 24 ColorChecker patches computed from
// BabelColor's reflectances under an illuminant, beside BabelColor's
// published sRGB, and the CIEDE2000 difference between the two; or the
// patches of a user's chart (one reflectance column each), computed only.
// Conventions: docs/color.md, "The ColorChecker chart".
#include "app/color_subcommands.h"
#include "image/patch_chart.h"

#include <valgus/color/cielab.h>
#include <valgus/color/colorchecker.h>
#include <valgus/color/delta_e.h>
#include <valgus/color/illuminant.h>
#include <valgus/color/spaces.h>
#include <valgus/color/spectral_csv.h>
#include <valgus/color/spectrum_color.h>
#include <valgus/error.h>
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
  std::string chart;  // empty: the built-in ColorChecker
  std::string illuminant = "D65";
  std::string observer = "1931";
  bool json = false;
};

// A user's chart: every value column of a spectral CSV is one patch,
// named by its header, read with CIE 167's interpolation for its grid.
// It has no published values: its patches show the computed colour whole.
std::vector<ColorCheckerPatch> load_chart(const std::string& path) {
  const SpectralTable t = load_spectral_csv(path);
  constexpr std::size_t kMostPatches = 96;  // 16 rows of the chart layout
  if (t.columns.size() > kMostPatches)
    throw Error(path + ": " + std::to_string(t.columns.size()) + " patches; a chart holds at most " +
                std::to_string(kMostPatches));
  std::vector<ColorCheckerPatch> patches;
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    patches.push_back({static_cast<int>(i + 1), t.columns[i],
                       t.spectrum(i, recommended_interpolation(t.wavelengths)), {}, {}, {}});
  return patches;
}

std::vector<PatchResult> measure(const CheckerArgs& args, const std::vector<ColorCheckerPatch>& patches) {
  const Spectrum illuminant = illuminant_by_name(args.illuminant);
  const Observer& observer = observer_by_name(args.observer);
  const bool published = args.chart.empty();
  std::vector<PatchResult> results;
  for (const ColorCheckerPatch& p : patches) {
    const SpectrumColor c = reflectance_color(p.reflectance, illuminant, observer, kMapping);
    if (!published) {
      results.push_back({&p, c, c.srgb_8bit(), 0});
      continue;
    }
    const glm::ivec3 published(std::lround(p.srgb_8bit.x), std::lround(p.srgb_8bit.y), std::lround(p.srgb_8bit.z));
    results.push_back({&p, c, published, delta_e_2000(shown_lab(c.srgb), shown_lab(p.srgb_8bit / 255.0))});
  }
  return results;
}

nlohmann::ordered_json triple(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
nlohmann::ordered_json triple(const glm::ivec3& v) { return {v.x, v.y, v.z}; }

void run_checker(const CheckerArgs& args) {
  const std::vector<ColorCheckerPatch> user_patches = args.chart.empty() ? std::vector<ColorCheckerPatch>{}
                                                                         : load_chart(args.chart);
  const bool published = args.chart.empty();
  const std::vector<PatchResult> results = measure(args, published ? colorchecker_patches() : user_patches);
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
    if (published)
      std::snprintf(note, sizeof note, "ΔE00 %.2f%s", r.delta_e, r.computed.in_gamut ? "" : ", clipped");
    else
      std::snprintf(note, sizeof note, "L* %.1f%s", r.computed.lab.x, r.computed.in_gamut ? "" : ", clipped");
    chart.push_back({linear_of_8bit(r.computed.srgb_8bit()), linear_of_8bit(r.published_8bit),
                     std::to_string(r.patch->number) + " " + r.patch->name, note});
  }
  const std::string title = published ? "ColorChecker under " + args.illuminant + ", " + observer +
                                            ":  left computed,  right BabelColor sRGB (D65)"
                                      : args.chart + " under " + args.illuminant + ", " + observer;
  write_image(args.output, draw_patch_chart(chart, title));

  if (args.json) {
    nlohmann::ordered_json patches = nlohmann::ordered_json::array();
    for (const PatchResult& r : results) {
      nlohmann::ordered_json patch = {{"number", r.patch->number},
                                      {"name", r.patch->name},
                                      {"lab", triple(r.computed.lab)},
                                      {"srgb_computed", triple(r.computed.srgb)},
                                      {"srgb_8bit_computed", triple(r.computed.srgb_8bit())},
                                      {"in_gamut", r.computed.in_gamut}};
      if (published) {
        patch["srgb_8bit_published"] = triple(r.patch->srgb_8bit);
        patch["delta_e_2000"] = r.delta_e;
      }
      patches.push_back(patch);
    }
    nlohmann::ordered_json doc = {{"illuminant", args.illuminant},
                                  {"observer", observer},
                                  {"chart", published ? "BabelColor Avg. ColorChecker" : args.chart},
                                  {"gamut_mapping", "clip"},
                                  {"image", args.output},
                                  {"patches", patches}};
    if (published) {
      doc["delta_e_2000_mean"] = mean;
      doc["delta_e_2000_max"] = worst->delta_e;
    }
    std::printf("%s\n", doc.dump(2).c_str());
    return;
  }
  if (!published) {
    std::printf("%s under %s, %s observer; sRGB clipped\n", args.chart.c_str(), args.illuminant.c_str(),
                observer.c_str());
    std::printf("%2s  %-20s  %-11s  %-8s  %s\n", "#", "patch", "sRGB 8-bit", "in gamut", "L*a*b*");
    for (const PatchResult& r : results) {
      const glm::ivec3 c = r.computed.srgb_8bit();
      std::printf("%2d  %-20s  %3d %3d %3d  %-8s  %.2f %.2f %.2f\n", r.patch->number, r.patch->name.c_str(), c.x,
                  c.y, c.z, r.computed.in_gamut ? "yes" : "no", r.computed.lab.x, r.computed.lab.y, r.computed.lab.z);
    }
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
  cmd->add_option("--chart", args->chart,
                  "a chart of your own: a spectral CSV, one reflectance column (0..1) per patch, named by the "
                  "header (default: the built-in BabelColor ColorChecker)");
  cmd->add_flag("--json", args->json, "print JSON instead of the table");
  cmd->callback([args] { run_checker(*args); });
}

}  // namespace valgus::app
