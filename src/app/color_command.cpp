// `valgus color`: colour-science tools on top of the colour module.
//   convert --from SPACE --to SPACE [A B C]   one triple, or one per stdin line
//   spectrum FILE.csv [--emissive] [--illuminant I] [--observer 1931|1964]
// Conventions (the XYZ they meet in, whites, gamut mapping): docs/color.md.
#include "app/color_subcommands.h"
#include "app/commands.h"
#include "io/input_file.h"

#include <valgus/color/illuminant.h>
#include <valgus/color/number.h>
#include <valgus/color/spaces.h>
#include <valgus/color/spectral_csv.h>
#include <valgus/color/spectrum_color.h>
#include <valgus/error.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace valgus::app {
namespace {

// 10 significant digits (the issue asks for at least 7); -0 printed as 0.
std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v == 0 ? 0.0 : v);
  return buf;
}

std::string triple_text(const glm::dvec3& v) {
  return number(v.x) + " " + number(v.y) + " " + number(v.z);
}

nlohmann::ordered_json triple_json(const glm::dvec3& v) {
  return nlohmann::ordered_json::array({v.x, v.y, v.z});
}

// Three finite numbers, or an Error starting with `where`.
glm::dvec3 parse_triple(const std::vector<std::string>& fields, const std::string& where) {
  if (fields.size() != 3)
    throw Error(where + ": expected 3 numbers, found " + std::to_string(fields.size()));
  glm::dvec3 v;
  for (int i = 0; i < 3; ++i)
    if (!parse_number(fields[i], v[i]) || !std::isfinite(v[i]))
      throw Error(where + ": '" + fields[i] + "' is not a finite number");
  return v;
}

// Fields of a stdin line: separated by spaces, tabs or commas.
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string current;
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == ',' || c == '\r') {
      if (!current.empty()) fields.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) fields.push_back(current);
  return fields;
}

// ---- convert --------------------------------------------------------------

struct ConvertArgs {
  std::string from, to, gamut = "none";
  std::vector<double> values;  // CLI11 checks there are 3 numbers
  bool json = false;
};

void run_convert(const ConvertArgs& args) {
  require_color_space(args.from);
  require_color_space(args.to);
  const GamutMapping mapping = gamut_mapping_by_name(args.gamut);

  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  auto emit = [&](const glm::dvec3& in) {
    const glm::dvec3 out = convert_color(in, args.from, args.to, mapping);
    if (args.json)
      results.push_back({{"input", triple_json(in)}, {"output", triple_json(out)}});
    else
      std::printf("%s\n", triple_text(out).c_str());
  };

  if (!args.values.empty()) {
    const glm::dvec3 v(args.values[0], args.values[1], args.values[2]);
    if (!std::isfinite(v.x + v.y + v.z)) throw Error("A B C must be finite numbers");
    emit(v);
  } else {
    // Lines are bounded (stdin may be /dev/zero, with no line ends), and so
    // is the number of results --json holds before printing.
    constexpr std::size_t kMaxLine = 4096, kMaxJsonResults = 1'000'000;
    for (int line_no = 1;; ++line_no) {
      const std::string where = "stdin line " + std::to_string(line_no);
      const std::optional<std::string> line = read_line(std::cin, kMaxLine, where);
      if (!line) break;
      if (args.json && results.size() == kMaxJsonResults)
        throw Error(where + ": --json holds at most " + std::to_string(kMaxJsonResults) + " results");
      const std::vector<std::string> fields = split_fields(*line);
      if (fields.empty() || fields[0][0] == '#') continue;  // blank lines and comments
      emit(parse_triple(fields, where));
    }
  }
  if (args.json) {
    const nlohmann::ordered_json doc = {
        {"from", args.from}, {"to", args.to}, {"gamut", args.gamut}, {"results", results}};
    std::printf("%s\n", doc.dump(2).c_str());
  }
}

void add_convert(CLI::App& color) {
  auto args = std::make_shared<ConvertArgs>();
  std::string names;
  for (const std::string& n : color_space_names()) names += (names.empty() ? "" : ", ") + n;
  CLI::App* cmd = color.add_subcommand(
      "convert", "convert colour triples between spaces (" + names +
                     "); xyz is D65-relative with white Y = 100");
  cmd->add_option("--from", args->from, "space of the input")->required();
  cmd->add_option("--to", args->to, "space of the output")->required();
  cmd->add_option("--gamut", args->gamut,
                  "for RGB outputs (and cmy, yiq, hsv, hls): none (default), clip or desaturate");
  cmd->add_flag("--json", args->json, "print JSON instead of one line per triple");
  cmd->add_option("values", args->values, "A B C (omit to read triples from stdin, one per line)")
      ->expected(3);
  cmd->callback([args] { run_convert(*args); });
}

// ---- spectrum -------------------------------------------------------------

struct SpectrumArgs {
  std::string file;
  bool emissive = false;
  std::string illuminant = "D65";
  std::string observer = "1931";
  double k = kLuminousEfficacy;
  std::string gamut = "desaturate";
  bool json = false;
};

SpectrumColor measure(const SpectrumArgs& args) {
  const Observer& observer = observer_by_name(args.observer);
  const GamutMapping mapping = gamut_mapping_by_name(args.gamut);
  const Spectrum sample = load_spectrum_csv(args.file);
  const Spectrum illuminant = args.emissive ? Spectrum() : illuminant_by_name(args.illuminant);
  try {
    if (args.emissive) return emitter_color(sample, observer, mapping, args.k);
    return reflectance_color(sample, illuminant, observer, mapping);
  } catch (const Error& e) {
    throw Error(args.file + ": " + e.what());  // the colour maths does not know the file
  }
}

void run_spectrum(const SpectrumArgs& args) {
  const SpectrumColor c = measure(args);
  const glm::dvec3 xyy = xyz_to_xyy(c.xyz, chromaticity(c.white));
  const glm::ivec3 srgb_8bit = c.srgb_8bit();
  const std::string observer = observer_by_name(args.observer).name;
  if (args.json) {
    nlohmann::ordered_json doc = {{"file", args.file},
                          {"mode", args.emissive ? "emissive" : "reflective"},
                          {"observer", observer},
                          {"xyz", triple_json(c.xyz)},
                          {"xyy", triple_json(xyy)},
                          {"lab", triple_json(c.lab)},
                          {"lab_white", triple_json(c.white)},
                          {"srgb_linear", triple_json(c.srgb_linear)},
                          {"in_gamut", c.in_gamut},
                          {"gamut_mapping", args.gamut},
                          {"srgb", triple_json(c.srgb)},
                          {"srgb_8bit", {srgb_8bit[0], srgb_8bit[1], srgb_8bit[2]}}};
    if (args.emissive) doc["k"] = args.k;
    else doc["illuminant"] = args.illuminant;
    std::printf("%s\n", doc.dump(2).c_str());
    return;
  }
  const std::string what = args.emissive ? "emitter, k = " + number(args.k) + " lm/W"
                                         : "reflectance under " + args.illuminant;
  std::printf("spectrum     %s (%s, %s observer)\n", args.file.c_str(), what.c_str(), observer.c_str());
  std::printf("XYZ          %s\n", triple_text(c.xyz).c_str());
  std::printf("xyY          %s\n", triple_text(xyy).c_str());
  std::printf("Lab          %s  (white %s)\n", triple_text(c.lab).c_str(), triple_text(c.white).c_str());
  std::printf("sRGB linear  %s  (%s)\n", triple_text(c.srgb_linear).c_str(),
              c.in_gamut ? "in gamut" : "out of gamut");
  std::printf("sRGB         %s  (encoded, gamut mapping: %s)\n", triple_text(c.srgb).c_str(), args.gamut.c_str());
  std::printf("sRGB 8-bit   %d %d %d\n", srgb_8bit[0], srgb_8bit[1], srgb_8bit[2]);
  std::printf("in gamut     %s\n", c.in_gamut ? "yes" : "no");
}

void add_spectrum(CLI::App& color) {
  auto args = std::make_shared<SpectrumArgs>();
  CLI::App* cmd = color.add_subcommand("spectrum", "CIE XYZ, xyY, CIELAB and sRGB of a spectrum in a CSV file");
  cmd->add_option("file", args->file, "CSV: wavelength in nm, value (reflectance 0..1, or spectral power)")->required();
  CLI::Option* emissive = cmd->add_flag("--emissive", args->emissive, "the spectrum is a light source, not a reflectance");
  cmd->add_option("--illuminant", args->illuminant, std::string(kIlluminantForms) + " (default D65)")
      ->excludes(emissive);
  cmd->add_option("--observer", args->observer, "1931 (2°, default) or 1964 (10°)");
  cmd->add_option("--k", args->k, "luminous efficacy for --emissive (683 lm/W; the lecture uses 680)")
      ->needs(emissive)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--gamut", args->gamut, "how sRGB gets into gamut: desaturate (default), clip or none");
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->callback([args] { run_spectrum(*args); });
}

}  // namespace

void add_color_command(CLI::App& app) {
  CLI::App* color = app.add_subcommand("color", "colour-science tools (docs/color.md)");
  color->require_subcommand(1);
  add_convert(*color);
  add_spectrum(*color);
  add_diagram_command(*color);
  add_checker_command(*color);
}

}  // namespace valgus::app
