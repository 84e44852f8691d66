// The viewer's error band (view_overlay.h).
#include "app/view_overlay.h"

#include "image/canvas.h"
#include "image/font.h"

#include <valgus/error.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <vector>

namespace valgus::app {
namespace {

// Greedy word wrap: as many words per line as fit in `width` pixels.
std::vector<std::string> wrap(Font& font, const std::string& text, double size, double width) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string word, line;
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && font.width(longer, size) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

SrgbImage with_error_banner(const SrgbImage& frame, const std::string& message, float scale) {
  SrgbImage out = frame;
  if (frame.width <= 0 || frame.height <= 0) return out;
  const double size = 13 * scale, margin = 6 * scale, line_height = 1.4 * size;
  Font* font = nullptr;
  try {
    font = &default_font();
  } catch (const Error&) {
  }
  const std::vector<std::string> lines =
      font ? wrap(*font, message, size, frame.width - 2 * margin) : std::vector<std::string>{};
  const int band = std::min(frame.height, static_cast<int>(2 * margin + line_height * std::max<size_t>(lines.size(), 1)));
  Image banner(frame.width, band, srgb8(110, 12, 12));
  Canvas canvas(banner);
  for (size_t i = 0; i < lines.size(); ++i) {
    const glm::dvec2 anchor{margin, margin + i * line_height};
    canvas.paint(font->render(lines[i], anchor, size, HAlign::left, VAlign::top), glm::vec3(1));
  }
  const SrgbImage codes = to_srgb(banner);
  std::memcpy(out.rgb.data(), codes.rgb.data(), codes.rgb.size());
  return out;
}

}  // namespace valgus::app
