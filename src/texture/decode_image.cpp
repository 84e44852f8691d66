// decode_image: recognises the format by its signature (not by the name, which
// for glTF buffer views and data: URIs may carry none) and checks the size.
#include "texture/decoders.h"

#include <valgus/error.h>

#include <cstring>

namespace valgus {
namespace {

bool starts_with(const std::uint8_t* bytes, std::size_t size, const char* signature, std::size_t length) {
  return size >= length && std::memcmp(bytes, signature, length) == 0;
}

}  // namespace

void check_image_size(std::int64_t width, std::int64_t height, const std::string& name) {
  if (width <= 0 || height <= 0) throw Error(name + ": image has no pixels (" + std::to_string(width) + " x " +
                                             std::to_string(height) + ")");
  if (width > kMaxTextureSide || height > kMaxTextureSide || width * height > kMaxTextureTexels) {
    throw Error(name + ": image is " + std::to_string(width) + " x " + std::to_string(height) +
                ", larger than the limit of " + std::to_string(kMaxTextureSide) + " per side and " +
                std::to_string(kMaxTextureTexels) + " texels");
  }
}

std::uint64_t decoded_image_bytes(const ImageHeader& header) {
  return std::uint64_t(header.width) * std::uint64_t(header.height) * std::uint64_t(header.channels) *
         (header.bit_depth == 16 ? 2 : 1);
}

DecodedImage decode_image(const std::uint8_t* bytes, std::size_t size, const std::string& name) {
  return decode_image(bytes, size, name, {});
}

DecodedImage decode_image(const std::uint8_t* bytes, std::size_t size, const std::string& name,
                          const ImageHeaderCheck& check) {
  if (starts_with(bytes, size, "\x89PNG\r\n\x1a\n", 8)) return decode_png(bytes, size, name, check);
  if (starts_with(bytes, size, "\xff\xd8\xff", 3)) return decode_jpeg(bytes, size, name, check);
  if (starts_with(bytes, size, "\xabKTX 20\xbb", 8)) {
    throw Error(name + ": KTX2 images (KHR_texture_basisu) are not supported; use PNG or JPEG");
  }
  if (size == 0) throw Error(name + ": image file is empty");
  throw Error(name + ": not a PNG or JPEG image");
}

}  // namespace valgus
