#pragma once
// Command-line styles (docs/npr.md, "From the command line"): `--model`,
// `--toon-bands`, `--art` and the `--outline*` options set every material's
// non-photorealistic model and every object's outline, so that a mesh file
// renders as toon, Gooch or with outlines without a scene file. Shared by
// `valgus render` and `valgus view`.
#include <CLI/CLI.hpp>

#include <valgus/scene.h>

#include <string>

namespace valgus::app {

struct StyleOverrides {
  std::string model;     // toon, gooch, map; empty: the scene's
  int toon_bands = 0;    // 0: the scene's ramp
  std::string art;       // hatching, halftone; empty: the scene's
  bool outline = false;  // also set by any --outline-* option
  float outline_width = 0;
  std::string outline_color, outline_edges, outline_hidden, outline_method;
  float outline_crease_angle = -1;

  void add_options(CLI::App& cmd);
  // Misuse (a colour that is not 3 numbers, an unknown edge kind, bands
  // without the toon model) throws CLI::ValidationError (exit 2).
  void apply(Scene& scene) const;
};

}  // namespace valgus::app
