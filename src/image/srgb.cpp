// IEC 61966-2-1 sRGB transfer function, exactly as the standard states it:
// a linear segment below 0.0031308 (encoded 0.04045) and a 2.4 power above.
#include "image/srgb_code.h"

#include <valgus/image.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace valgus {

float srgb_encode(float linear) {
  const float v = std::clamp(linear, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float encoded) {
  return static_cast<float>(srgb_decode_exact(std::clamp(double(encoded), 0.0, 1.0)));
}

double srgb_decode_exact(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

SrgbCodeTable::SrgbCodeTable() {
  threshold_[0] = 0.0f;
  for (int k = 1; k <= 255; ++k) {
    // Linear value whose encoding is exactly (k - 1/2) / 255, in double
    // (the segments meet between codes 10 and 11, far from any step).
    const double t = srgb_decode_exact((k - 0.5) / 255.0);
    float f = static_cast<float>(t);
    if (double(f) < t) f = std::nextafter(f, 2.0f);
    threshold_[k] = f;
  }
  threshold_[256] = std::numeric_limits<float>::infinity();
  int code = 0;
  for (std::uint32_t i = 0; i < std::size(ranges_); ++i) {
    const float first = std::bit_cast<float>(i << kShift);
    while (first >= threshold_[code + 1]) ++code;
    const std::uint32_t step = std::bit_cast<std::uint32_t>(threshold_[code + 1]);  // +inf after 255
    const std::uint32_t step_low = step >> kShift == i ? step & kLowMask : kLowMask + 1;
    ranges_[i] = static_cast<std::uint32_t>(code) << kCodeShift | step_low;
  }
}

const SrgbCodeTable& srgb_code_table() {
  static const SrgbCodeTable table;
  return table;
}

std::uint8_t srgb_encode_8bit(float linear) { return srgb_code_table()(linear); }

SrgbImage to_srgb(const Image& image) {
  SrgbImage out(image.width, image.height);
  const SrgbCodeTable& code = srgb_code_table();
  for (size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) out.rgb[3 * i + c] = code(image.pixels[i][c]);
  return out;
}

}  // namespace valgus
