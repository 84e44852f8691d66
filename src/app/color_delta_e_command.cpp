// `valgus color delta-e A B`: ΔE*ab, ΔE*94 and CIEDE2000 between two colours
// (docs/color.md, "Colour difference").
#include "app/color_input.h"
#include "app/color_subcommands.h"

#include <valgus/color/delta_e.h>
#include <valgus/color/spaces.h>

#include <cstdio>
#include <memory>

namespace valgus::app {
namespace {

struct DeltaEArgs {
  ColorInputOptions input{"lab"};
  std::string a, b;
  std::string white = "D65";
  ParametricFactors k;
  bool textiles = false, json = false;
};

void run_delta_e(const DeltaEArgs& args) {
  require_color_space(args.input.from);
  const ConvertOptions options{GamutMapping::none, white_by_name(args.white)};
  auto lab_of = [&](const std::string& text, const char* where) {
    const ColorInput in = read_input(text, where, args.input);
    return convert_color(in.value, in.space, "lab", options);
  };
  const glm::dvec3 lab1 = lab_of(args.a, "A"), lab2 = lab_of(args.b, "B");
  // CIE 116-1995: graphic arts kL = 1, K1 = 0.045, K2 = 0.015; textiles kL = 2, K1 = 0.048, K2 = 0.014.
  ParametricFactors k94 = args.k;
  if (args.textiles) k94.k_l = 2;
  const Cie94Constants c94 = args.textiles ? Cie94Constants{0.048, 0.014} : Cie94Constants{};
  const double e76 = delta_e_76(lab1, lab2), e94 = delta_e_94(lab1, lab2, k94, c94);
  const double e00 = delta_e_2000(lab1, lab2, args.k);
  if (args.json) {
    const nlohmann::ordered_json doc = {{"lab_a", triple_json(lab1)}, {"lab_b", triple_json(lab2)},
                                        {"white", args.white},        {"delta_e_76", e76},
                                        {"delta_e_94", e94},          {"delta_e_2000", e00}};
    std::printf("%s\n", doc.dump(2).c_str());
    return;
  }
  std::printf("Lab A    %s\nLab B    %s\n", triple_text(lab1).c_str(), triple_text(lab2).c_str());
  std::printf("dE76     %s\ndE94     %s  (%s, A is the reference)\ndE2000   %s\n", number(e76).c_str(),
              number(e94).c_str(), args.textiles ? "textiles" : "graphic arts", number(e00).c_str());
}

}  // namespace

void add_delta_e_command(CLI::App& color) {
  auto args = std::make_shared<DeltaEArgs>();
  CLI::App* cmd = color.add_subcommand("delta-e", "colour difference of A and B: ΔE*ab (1976), ΔE*94, CIEDE2000");
  cmd->add_option("A", args->a, "first colour (the reference of ΔE94): \"L,a,b\" in --from, or colour text")
      ->required();
  cmd->add_option("B", args->b, "second colour, the same way")->required();
  CLI::Option* from = cmd->add_option("--from", args->input.from, "space of numeric A and B")->capture_default_str();
  cmd->add_option("--white", args->white, "reference white of CIELAB (an illuminant, Bradford-adapted)")
      ->capture_default_str();
  cmd->add_option("--kl", args->k.k_l, "parametric factor kL of ΔE94 and ΔE2000")->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--kc", args->k.k_c, "parametric factor kC")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--kh", args->k.k_h, "parametric factor kH")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_flag("--textiles", args->textiles, "ΔE94 with the textile constants (kL = 2, K1 = 0.048, K2 = 0.014)");
  cmd->add_flag("--8bit", args->input.eight_bit, "numbers are 0-255 codes of an RGB --from space");
  cmd->add_flag("--strict", args->input.strict, "a colour outside its space's range is an error");
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->callback([args, from] {
    args->input.from_given = from->count() > 0;
    run_delta_e(*args);
  });
}

}  // namespace valgus::app
