// `valgus color`: colour-science tools on top of the colour module.
//   convert --from SPACE --to SPACE [A B C]   one triple, or one per stdin line
//   spectrum FILE.csv [--emissive] [--illuminant I] [--observer 1931|1964]
// Conventions (the XYZ they meet in, whites, gamut mapping): docs/color.md.
#include "app/color_subcommands.h"
#include "app/color_input.h"
#include "app/commands.h"
#include "io/input_file.h"

#include <valgus/color/color_text.h>
#include <valgus/color/illuminant.h>
#include <valgus/color/number.h>
#include <valgus/color/spaces.h>
#include <valgus/color/spectral_csv.h>
#include <valgus/color/spectrum_color.h>
#include <valgus/error.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace valgus::app {
namespace {

// ---- convert --------------------------------------------------------------

struct ConvertArgs {
  ColorInputOptions input;      // input.from empty: the input must be colour text (sRGB)
  std::vector<std::string> to;  // one or more spaces, or "hex"
  std::string gamut = "none";
  std::string white = "D65";
  std::vector<std::string> values;
  bool json = false;
};

// "#" and 3 or 6 hex digits: on stdin, a colour; any other '#' line is a comment.
bool is_hex_code(const std::string& text) {
  if (text.size() != 4 && text.size() != 7) return false;
  return std::all_of(text.begin() + 1, text.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

void run_convert(const ConvertArgs& args) {
  const std::string& from = args.input.from;
  if (!from.empty()) require_color_space(from);
  for (const std::string& t : args.to)
    if (lower(t) != "hex") require_color_space(t);
  if (args.input.eight_bit && (from.empty() || !is_rgb_space(from)))
    throw CLI::ValidationError("--8bit", "0-255 codes need an RGB --from space (srgb, rec2020, ...)");
  const ConvertOptions options{gamut_mapping_by_name(args.gamut), white_by_name(args.white)};

  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  auto emit = [&](const ColorInput& in) {
    nlohmann::ordered_json outputs = nlohmann::ordered_json::object();
    for (const std::string& t : args.to) {
      // hex is sRGB rounded to 8 bits, so it is always brought into gamut.
      const bool hex = lower(t) == "hex";
      ConvertOptions o = options;
      if (hex && o.mapping == GamutMapping::none) o.mapping = GamutMapping::clip;
      const glm::dvec3 out = convert_color(in.value, in.space, hex ? "srgb" : t, o);
      const std::string label = args.to.size() > 1 ? lower(t) + " " : "";
      if (args.json)
        outputs[lower(t)] = hex ? nlohmann::ordered_json(srgb_hex(out)) : triple_json(out);
      else
        std::printf("%s%s\n", label.c_str(), hex ? srgb_hex(out).c_str() : triple_text(out).c_str());
    }
    if (args.json) {
      nlohmann::ordered_json entry = {{"input", triple_json(in.value)}, {"from", in.space}};
      if (args.to.size() == 1) entry["output"] = outputs.begin().value();
      else entry["outputs"] = outputs;
      results.push_back(entry);
    }
  };

  if (!args.values.empty()) {
    std::string joined;  // rgb(255, 128, 64) typed unquoted arrives as 3 words
    for (const std::string& v : args.values) joined += (joined.empty() ? "" : " ") + v;
    emit(read_input(joined, "input", args.input));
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
      const std::string content = trim(*line);
      if (content.empty() || (content[0] == '#' && !is_hex_code(content))) continue;  // comments
      emit(read_input(content, where, args.input));
    }
  }
  if (args.json) {
    nlohmann::ordered_json to = args.to.size() == 1 ? nlohmann::ordered_json(args.to[0]) : nlohmann::ordered_json(args.to);
    const nlohmann::ordered_json doc = {{"from", from.empty() ? "srgb" : from},
                                        {"to", to},
                                        {"gamut", args.gamut},
                                        {"white", args.white},
                                        {"results", results}};
    std::printf("%s\n", doc.dump(2).c_str());
  }
}

void add_convert(CLI::App& color) {
  auto args = std::make_shared<ConvertArgs>();
  std::string names;
  for (const std::string& n : color_space_names()) names += (names.empty() ? "" : ", ") + n;
  CLI::App* cmd = color.add_subcommand(
      "convert", "convert colours between spaces (" + names +
                     "; names ignore case); xyz is D65-relative with white Y = 100");
  cmd->add_option("--from", args->input.from,
                  "space of numeric input (no default: required for numbers; colour text such as #ff8040, "
                  "rebeccapurple or rgb(255, 128, 64) is sRGB)");
  cmd->add_option("--to", args->to, "space(s) of the output, comma-separated or repeated; 'hex' gives #rrggbb")
      ->required()
      ->allow_extra_args(false)
      ->delimiter(',');
  cmd->add_option("--gamut", args->gamut, "for RGB outputs (and cmy, yiq, hsv, hls): none, clip or desaturate")
      ->capture_default_str();
  cmd->add_option("--white", args->white,
                  "reference white of lab, luv, lch, lchuv: an illuminant (" + std::string(kIlluminantForms) +
                      "), Bradford-adapted from D65")
      ->capture_default_str();
  cmd->add_flag("--8bit", args->input.eight_bit, "the numbers are 0-255 codes of an RGB --from space (default: 0..1)");
  cmd->add_flag("--strict", args->input.strict, "an input outside its space's range is an error, not a warning");
  cmd->add_flag("--json", args->json, "print JSON instead of one line per colour");
  cmd->add_option("values", args->values,
                  "A B C, or one colour text (omit to read one colour per stdin line; '#' lines that are "
                  "not hex colours are comments)");
  cmd->callback([args] {
    args->input.from_given = !args->input.from.empty();
    run_convert(*args);
  });
}

// ---- spectrum -------------------------------------------------------------

struct SpectrumArgs {
  std::string file;
  bool emissive = false;
  std::string illuminant = "D65";
  std::string observer = "1931";
  double k = kLuminousEfficacy;
  std::string gamut = "desaturate";
  std::string column;  // empty: the file holds one spectrum
  double scale = 0;    // 0: 1, or 0.01 for reflectances that look like percent
  bool json = false;
};

// The observer's range, where a spectrum must have samples to be seen.
constexpr double kVisibleLo = 360, kVisibleHi = 830;

// Reads the spectrum and checks that it means what the mode says: samples
// within 360-830 nm (else nothing is seen: an error), percent data scaled
// (a warning), a reflectance above 1.05 (a warning suggesting --emissive).
Spectrum read_sample(const SpectrumArgs& args) {
  Spectrum sample = load_spectrum_csv(args.file, args.column);
  const auto& nm = sample.wavelengths();
  if (nm.back() < kVisibleLo || nm.front() > kVisibleHi)
    throw Error(args.file + ": no samples within 360-830 nm (the observer's range; it has " + number(nm.front()) +
                "-" + number(nm.back()) + "); are the wavelengths in nm?");
  auto peak = [&] {
    std::size_t at = 0;
    for (std::size_t i = 0; i < nm.size(); ++i)
      if (nm[i] >= kVisibleLo && nm[i] <= kVisibleHi && sample.values()[i] > sample.values()[at]) at = i;
    return at;
  };
  double scale = args.scale;
  if (scale == 0) {
    scale = 1;
    const double max = sample.values()[peak()];
    // Reflectance is 0..1; 0..100 data are percent (a max of 1.5-100).
    if (!args.emissive && max > 1.5 && max <= 100) {
      scale = 0.01;
      std::fprintf(stderr,
                   "valgus: warning: %s: values up to %s look like percent; reading them x 0.01 "
                   "(give --scale 1 to keep them)\n",
                   args.file.c_str(), number(max).c_str());
    }
  }
  if (scale != 1) sample = sample.scaled(scale);
  const std::size_t at = peak();
  if (!args.emissive && sample.values()[at] > 1.05)
    std::fprintf(stderr,
                 "valgus: warning: %s: reflectance %s at %s nm is above 1; if this is a light source, "
                 "give --emissive\n",
                 args.file.c_str(), number(sample.values()[at]).c_str(), number(nm[at]).c_str());
  return sample;
}

SpectrumColor measure(const SpectrumArgs& args) {
  const Observer& observer = observer_by_name(args.observer);
  const GamutMapping mapping = gamut_mapping_by_name(args.gamut);
  const Spectrum sample = read_sample(args);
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
  cmd->add_option("--k", args->k, "luminous efficacy for --emissive (default 683 lm/W; the lecture uses 680)")
      ->needs(emissive)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--gamut", args->gamut, "how sRGB gets into gamut: desaturate, clip or none")
      ->capture_default_str();
  cmd->add_option("--column", args->column,
                  "which spectrum of a multi-column CSV: a header name, or the CSV column number "
                  "(2 = first after the wavelength; default: the file's only one)");
  cmd->add_option("--scale", args->scale,
                  "multiply the values (0.01 for percent; default: 1, or 0.01 with a warning for a "
                  "reflectance whose values reach 1.5-100)")
      ->check(CLI::PositiveNumber);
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
  add_cct_command(*color);
  add_delta_e_command(*color);
}

}  // namespace valgus::app
