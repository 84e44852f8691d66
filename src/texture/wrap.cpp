// wrap_texel: OpenGL 4.6 table 8.20, applied to integer texel coordinates
// (after the floor), so that every filter wraps each of its taps alike.
#include <valgus/texture.h>

#include <algorithm>

namespace valgus {
namespace {

std::int64_t positive_mod(std::int64_t a, std::int64_t m) {
  const std::int64_t r = a % m;
  return r < 0 ? r + m : r;
}

}  // namespace

int wrap_texel(std::int64_t i, int size, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::clamp_to_edge:
      return static_cast<int>(std::clamp<std::int64_t>(i, 0, size - 1));
    case TextureWrap::mirrored_repeat: {
      const std::int64_t a = positive_mod(i, 2 * std::int64_t{size}) - size;
      const std::int64_t mirror = a >= 0 ? a : -(1 + a);
      return static_cast<int>(size - 1 - mirror);
    }
    case TextureWrap::repeat:
      break;
  }
  return static_cast<int>(positive_mod(i, size));
}

}  // namespace valgus
