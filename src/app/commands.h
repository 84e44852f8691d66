#pragma once
// Each subcommand of `valgus` registers itself on the top-level CLI11 app.
// Callbacks throw valgus::Error for bad input (exit 1); CLI11 reports misuse
// of the command line itself (exit 2).
#include <CLI/CLI.hpp>

namespace valgus::app {

void add_render_command(CLI::App& app);
void add_color_command(CLI::App& app);
void add_view_command(CLI::App& app);

}  // namespace valgus::app
