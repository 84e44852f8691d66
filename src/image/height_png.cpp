// The height map is read by the texture decoder (one libpng reader for the
// whole program); only the header's colour type and size are its own.
#include "image/height_png.h"

#include "io/input_file.h"
#include "texture/image_header.h"

#include <valgus/error.h>
#include <valgus/texture.h>

#include <cstring>

namespace valgus {

HeightMap read_height_png(const std::string& path, std::uint64_t max_bytes) {
  const std::string bytes = read_regular_file(path, max_bytes);
  if (bytes.rfind("\x89PNG\r\n\x1a\n", 0) != 0) throw Error(path + ": not a PNG image");
  // Grey (the decoder delivers 1 channel) or grey+alpha (2; the alpha is
  // ignored); palette and colour images arrive with 3 or 4.
  const DecodedImage image = decode_image(
      reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), path, [&](const ImageHeader& header) {
        if (header.channels > 2) throw Error(path + ": a height map must be a grayscale PNG");
        if (header.width < 2 || header.height < 2 || header.width > kMaxHeightMapSide ||
            header.height > kMaxHeightMapSide) {
          throw Error(path + ": a height map must be 2 to " + std::to_string(kMaxHeightMapSide) +
                      " pixels on each side, got " + std::to_string(header.width) + " x " +
                      std::to_string(header.height));
        }
      });
  HeightMap map;
  map.width = image.width, map.height = image.height;
  map.samples.resize(std::size_t(image.width) * image.height);
  for (std::size_t i = 0; i < map.samples.size(); ++i) {
    const std::size_t sample = i * image.channels;  // the grey of each pixel
    if (image.bit_depth == 16) {
      std::uint16_t code;
      std::memcpy(&code, image.samples.data() + 2 * sample, 2);
      map.samples[i] = float(code) / 65535.0f;
    } else {
      map.samples[i] = float(image.samples[sample]) / 255.0f;
    }
  }
  return map;
}

}  // namespace valgus
