// `valgus view INPUT`: the scene or mesh file in a live window (docs/view.md).
#include "app/commands.h"
#include "app/view_window.h"

#include <memory>

namespace valgus::app {

void add_view_command(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand("view", "show a scene or mesh file in a live window (SDL2)");
  cmd->add_option("input", args->input, "scene or mesh file")->required();
  cmd->add_option("--screenshot", args->screenshot, "file the P key writes (default <input stem>-view.png)");
  cmd->add_option("--threads", args->threads, "worker threads (default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--renderer", args->renderer, "raster (default) or ray (Whitted ray tracing, refined while the camera is still)")
      ->check(CLI::IsMember({"raster", "ray"}));
  cmd->add_option("--spp", args->spp,
                  "ray: progressive passes of 1, 4, 16, ... stratified samples per pixel, ending at this many (default 16)")
      ->check(CLI::Range(1, 4096));
  cmd->callback([args] { run_viewer(*args); });
}

}  // namespace valgus::app
