#pragma once
// `render --frames A:B`: which frames, the numbered file names, and the loop
// over them (the rendering itself is render_command's, as for a still).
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

// Calls render(scene with frame f's camera, frame_path(pattern, f)) for every
// frame f of `range` of the scene's animated camera. The camera is moved
// frame by frame in place (no copy of the meshes) and put back at the end.
void for_each_frame(Scene& scene, const FrameRange& range, const std::string& pattern,
                    const std::function<void(const Scene&, const std::string&)>& render);

}  // namespace valgus::app
