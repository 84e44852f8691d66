#pragma once
// The error line of a broken scene, drawn over the last good frame of
// `valgus view` in our own text (image/font.h), so it shows even where the
// window title does not.
#include <valgus/image.h>

#include <string>

namespace valgus::app {

// A copy of `frame` with `message` word-wrapped in white on a dark red band
// across its top. `scale` is the display's pixels per point (HiDPI). If the
// font is missing the band is drawn without text (the title still says it).
SrgbImage with_error_banner(const SrgbImage& frame, const std::string& message, float scale);

}  // namespace valgus::app
