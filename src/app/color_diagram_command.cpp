// `valgus color diagram -o FILE [--gamut a,b] [--points FILE.csv]
//  [--observer 1931|1964] [--size N]`: the CIE xy chromaticity diagram.
// Conventions (fill colours, layout, CSV format): docs/color.md, "The diagram".
#include "app/color_subcommands.h"
#include "image/chromaticity_plot.h"

#include <valgus/color/number.h>
#include <valgus/error.h>

#include <valgus/image.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace valgus::app {
namespace {

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  size_t start = 0;
  for (size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
    fields.push_back(trimmed(line.substr(start, comma - start)));
  fields.push_back(trimmed(line.substr(start)));
  return fields;
}

// x,y[,label] per line; '#' lines and blank lines skipped; a first line of
// 2 or 3 fields whose x is not a number is a header ("x,y,label").
std::vector<DiagramPoint> load_points(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::vector<DiagramPoint> points;
  std::string line;
  bool first = true;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    const std::string text = trimmed(line);
    if (text.empty() || text[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    const std::vector<std::string> f = split_commas(text);
    double x, y;
    const bool x_ok = parse_number(f[0], x);
    const bool fields_ok = f.size() == 2 || f.size() == 3;
    if (std::exchange(first, false) && !x_ok && fields_ok) continue;  // header
    if (!fields_ok)
      throw Error(where + "expected 2 or 3 comma-separated fields (x, y[, label]), found " + std::to_string(f.size()));
    if (!x_ok || !std::isfinite(x)) throw Error(where + "x '" + f[0] + "' is not a finite number");
    if (!parse_number(f[1], y) || !std::isfinite(y)) throw Error(where + "y '" + f[1] + "' is not a finite number");
    if (x < DiagramLayout::kXMin || x > DiagramLayout::kXMax || y < DiagramLayout::kYMin || y > DiagramLayout::kYMax)
      throw Error(where + "point (" + f[0] + ", " + f[1] + ") is outside the diagram (x -0.05..0.8, y -0.05..0.9)");
    points.push_back({{x, y}, f.size() == 3 ? f[2] : ""});
  }
  if (points.empty()) throw Error(path + ": no points (expected lines of x,y[,label])");
  return points;
}

struct DiagramArgs {
  std::string output;
  std::vector<std::string> gamuts{"srgb"};
  std::string points;
  std::string observer = "1931";
  int size = DiagramLayout::kDefaultWidth;
};

void run_diagram(const DiagramArgs& args) {
  DiagramSpec spec;
  spec.observer = &observer_by_name(args.observer);
  spec.width = args.size;
  for (const std::string& name : args.gamuts) {
    if (name == "none") {
      if (args.gamuts.size() > 1) throw Error("--gamut: 'none' cannot be combined with gamuts");
      break;
    }
    const DiagramGamut& g = diagram_gamut_by_name(name);
    for (const DiagramGamut* earlier : spec.gamuts)
      if (earlier == &g) throw Error("--gamut: '" + name + "' is given twice");
    spec.gamuts.push_back(&g);
  }
  if (!args.points.empty()) {
    spec.points = load_points(args.points);
    spec.points_legend = std::filesystem::path(args.points).filename().string() + " (" +
                         std::to_string(spec.points.size()) + (spec.points.size() == 1 ? " point)" : " points)");
  }
  write_image(args.output, draw_chromaticity_diagram(spec));
}

}  // namespace

void add_diagram_command(CLI::App& color) {
  auto args = std::make_shared<DiagramArgs>();
  std::string names;
  for (const DiagramGamut& g : diagram_gamuts()) names += (names.empty() ? "" : ", ") + g.name;
  CLI::App* cmd = color.add_subcommand("diagram", "draw the CIE xy chromaticity diagram");
  cmd->add_option("-o,--output", args->output, "image to write (.png, .ppm or .exr)")->required();
  cmd->add_option("--gamut", args->gamuts, "comma-separated gamuts to outline (" + names + "; default srgb; none)")
      ->delimiter(',');
  cmd->add_option("--points", args->points, "CSV of points to plot: x,y[,label] per line (default: none)");
  cmd->add_option("--observer", args->observer, "1931 (2°, default) or 1964 (10°)");
  cmd->add_option("--size", args->size, "image width in pixels (height = width·10/9; default 900)")
      ->check(CLI::Range(300, 4000));
  cmd->callback([args] { run_diagram(*args); });
}

}  // namespace valgus::app
