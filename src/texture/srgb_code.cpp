// The sRGB decoding of stored codes, exactly as IEC 61966-2-1 states it, in
// double: the curve's two segments meet at 0.04045, far from any 8-bit code
// (10/255 = 0.0392 and 11/255 = 0.0431), so the only rounding is the last one
// to float.
#include <valgus/image.h>
#include <valgus/texture.h>

namespace valgus {

float srgb_code_to_linear(unsigned code, unsigned max_code) {
  return static_cast<float>(srgb_decode_exact(static_cast<double>(code) / max_code));
}

}  // namespace valgus
