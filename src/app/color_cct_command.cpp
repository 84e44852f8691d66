// `valgus color cct x y` (or X Y Z, or a colour in any space): correlated
// colour temperature and Duv (docs/color.md, "CCT and Duv").
#include "app/color_input.h"
#include "app/color_subcommands.h"

#include <valgus/color/cct.h>
#include <valgus/color/spaces.h>
#include <valgus/color/tristimulus.h>
#include <valgus/error.h>

#include <cmath>
#include <cstdio>
#include <memory>

namespace valgus::app {
namespace {

struct CctArgs {
  ColorInputOptions input{"xyz"};
  std::vector<std::string> values;
  bool json = false;
};

// CIE 015:2018 §9.5: the CCT means little farther than this from the locus.
constexpr double kMeaningfulDuv = 0.05;

void run_cct(const CctArgs& args) {
  std::string joined;
  for (const std::string& v : args.values) joined += (joined.empty() ? "" : " ") + v;
  glm::dvec2 xy;
  const std::vector<std::string> fields = split_fields(joined);
  if (fields.size() == 2 && !args.input.from_given) {
    const glm::dvec3 v = parse_triple({fields[0], fields[1], "0"}, "input");
    xy = {v.x, v.y};
  } else {
    require_color_space(args.input.from);
    const ColorInput in = read_input(joined, "input", args.input);
    const glm::dvec3 xyz = to_xyz(in.space, in.value);
    if (!(xyz.x + xyz.y + xyz.z > 0)) throw Error("input: black has no chromaticity and no CCT");
    xy = chromaticity(xyz);
  }
  const Cct c = correlated_color_temperature(xy);
  if (std::abs(c.duv) > kMeaningfulDuv)
    std::fprintf(stderr, "valgus: warning: |Duv| = %s is above 0.05: this far from the Planckian locus the "
                 "CCT means little (CIE 015:2018 §9.5)\n", number(std::abs(c.duv)).c_str());
  if (args.json) {
    const nlohmann::ordered_json doc = {{"x", xy.x}, {"y", xy.y}, {"cct_kelvin", c.kelvin}, {"duv", c.duv}};
    std::printf("%s\n", doc.dump(2).c_str());
    return;
  }
  std::printf("CCT %s K  Duv %s  (x %s, y %s)\n", number(c.kelvin).c_str(), number(c.duv).c_str(),
              number(xy.x).c_str(), number(xy.y).c_str());
}

}  // namespace

void add_cct_command(CLI::App& color) {
  auto args = std::make_shared<CctArgs>();
  CLI::App* cmd = color.add_subcommand(
      "cct", "correlated colour temperature and Duv of a chromaticity (Ohno 2013, CIE 1931 2°)");
  cmd->add_option("values", args->values,
                  "x y (a chromaticity), or three numbers in --from, or colour text (#fff, white, rgb(...))")
      ->required();
  CLI::Option* from = cmd->add_option("--from", args->input.from, "space of three numbers")->capture_default_str();
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->callback([args, from] {
    args->input.from_given = from->count() > 0;
    run_cct(*args);
  });
}

}  // namespace valgus::app
