#pragma once
// `valgus view`: an SDL2 window showing valgus's own software frame, live
// (docs/view.md for the keys, mouse and choices).
#include <string>

namespace valgus::app {

struct ViewArgs {
  std::string input;       // scene file or mesh file
  std::string screenshot;  // where the screenshot key writes (default <stem>-view.png)
  int threads = 0;
  std::string renderer = "raster";  // or "ray": the Whitted ray tracer
  int spp = 16;  // ray: progressive passes of 1, 4, 16, ... samples per pixel up to this
};

// Returns when the window is closed. Throws valgus::Error if no window can be
// opened (no display); a broken scene is shown, not thrown.
void run_viewer(const ViewArgs& args);

}  // namespace valgus::app
