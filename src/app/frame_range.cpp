// Numbered frames of an animated camera (docs/scene-format.md, "animation").
#include "app/frame_range.h"

#include <valgus/camera_path.h>
#include <valgus/image.h>

#include <CLI/CLI.hpp>

#include <cctype>
#include <charconv>
#include <cstdio>
#include <limits>

namespace valgus::app {
namespace {

bool parse_frame(const std::string& text, int& out) {
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0]))) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

// Position and length of the one integer conversion in `pattern`, or
// length 0 when there is none; throws for anything else after a '%'.
std::pair<size_t, size_t> find_conversion(const std::string& pattern) {
  std::pair<size_t, size_t> found{0, 0};
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    size_t j = i + 1;
    if (j < pattern.size() && pattern[j] == '0') ++j;
    if (j < pattern.size() && pattern[j] >= '1' && pattern[j] <= '9') ++j;
    if (j >= pattern.size() || pattern[j] != 'd') {
      throw CLI::ValidationError("--output", "'" + pattern + "': only %d, %0Nd (N from 1 to 9) and %% may follow a %");
    }
    if (found.second) throw CLI::ValidationError("--output", "'" + pattern + "': more than one frame number (%d)");
    found = {i, j + 1 - i};
    i = j;
  }
  return found;
}

}  // namespace

FrameRange parse_frame_range(const std::string& text) {
  const size_t colon = text.find(':');
  FrameRange r;
  if (colon == std::string::npos || !parse_frame(text.substr(0, colon), r.first) ||
      !parse_frame(text.substr(colon + 1), r.last)) {
    throw CLI::ValidationError("--frames", "expected A:B, two frame numbers >= 0 (e.g. 0:35), got '" + text + "'");
  }
  if (r.last < r.first) {
    throw CLI::ValidationError("--frames", "the last frame " + std::to_string(r.last) + " is before the first " +
                                               std::to_string(r.first));
  }
  return r;
}

void check_frame_pattern(const std::string& pattern) {
  if (find_conversion(pattern).second == 0) {
    throw CLI::ValidationError("--output", "'" + pattern + "' needs a frame number such as %04d for --frames");
  }
  image_format(pattern);  // the extension, checked before any rendering
}

std::string frame_path(const std::string& pattern, int frame) {
  const auto [at, length] = find_conversion(pattern);
  std::string out;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (length && i == at) {
      char number[32];
      std::snprintf(number, sizeof number, pattern.substr(at, length).c_str(), frame);
      out += number;
      i += length - 1;
    } else {
      out += pattern[i];
      if (pattern[i] == '%') ++i;  // %% is one percent sign
    }
  }
  return out;
}

void for_each_frame(Scene& scene, const FrameRange& range, const std::string& pattern,
                    const std::function<void(const Scene&, const std::string&)>& render) {
  const Camera camera = scene.camera;
  try {
    for (int frame = range.first; frame <= range.last; ++frame) {
      scene.camera = camera_at_frame(camera, scene.camera_animation, frame);
      render(scene, frame_path(pattern, frame));
    }
  } catch (...) {
    scene.camera = camera;
    throw;
  }
  scene.camera = camera;
}

}  // namespace valgus::app
