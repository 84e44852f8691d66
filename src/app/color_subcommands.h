#pragma once
// The picture-making subcommands of `valgus color`, each in its own file,
// registered by add_color_command (color_command.cpp).
#include <CLI/CLI.hpp>

namespace valgus::app {

void add_diagram_command(CLI::App& color);  // color_diagram_command.cpp
void add_checker_command(CLI::App& color);  // color_checker_command.cpp
void add_cct_command(CLI::App& color);      // color_cct_command.cpp
void add_delta_e_command(CLI::App& color);  // color_delta_e_command.cpp

}  // namespace valgus::app
