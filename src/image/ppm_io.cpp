// Binary PPM (P6), 8-bit, sRGB-encoded like the PNG output so that both show
// the same picture.
#include "image/formats.h"

#include <valgus/error.h>

#include <cstdio>

namespace valgus {

void write_ppm(const std::string& path, const SrgbImage& image) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw Error(path + ": cannot open for writing");
  const bool ok = std::fprintf(f, "P6\n%d %d\n255\n", image.width, image.height) > 0 &&
                  std::fwrite(image.rgb.data(), 1, image.rgb.size(), f) == image.rgb.size();
  if (std::fclose(f) != 0 || !ok) throw Error(path + ": write failed");
}

}  // namespace valgus
