#pragma once
// `render --frames A:B`: which frames, the numbered file names, and the loop
// that renders them (one Renderer, so the frames after the first allocate
// nothing).
#include <valgus/render.h>
#include <valgus/scene.h>

#include <functional>
#include <string>

namespace valgus::app {

struct FrameRange {
  int first = 0, last = 0;  // inclusive
};

// "A:B" with 0 <= A <= B; throws CLI::ValidationError (command-line misuse,
// exit 2) otherwise.
FrameRange parse_frame_range(const std::string& text);

// The output pattern must hold exactly one printf integer conversion, %d or
// %0Nd (N <= 9), and may hold %% for a percent sign; its extension chooses
// the format as for a still. Throws CLI::ValidationError.
void check_frame_pattern(const std::string& pattern);
// The pattern with the frame number in place of its conversion.
std::string frame_path(const std::string& pattern, int frame);

// Renders every frame of `range` of `scene`'s animated camera to
// frame_path(pattern, frame), each written atomically. The scene's camera is
// moved frame by frame (no copy of the meshes) and put back at the end;
// camera_moved (if set) is told before each frame is rendered (shadow maps
// fitted to the view follow it).
void render_frame_range(Scene& scene, const FrameRange& range, const std::string& pattern,
                        const RenderOptions& options, bool exr_half,
                        const std::function<void(const Scene&)>& camera_moved = {});

}  // namespace valgus::app
