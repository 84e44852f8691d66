#pragma once
// The two decoders behind decode_image, each for bytes already known to
// carry its signature.
#include <valgus/texture.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace valgus {

DecodedImage decode_png(const std::uint8_t* bytes, std::size_t size, const std::string& name);
DecodedImage decode_jpeg(const std::uint8_t* bytes, std::size_t size, const std::string& name);

// Throws "name: image is W x H, larger than ..." unless the size is within
// kMaxTextureSide and kMaxTextureTexels (and positive).
void check_image_size(std::int64_t width, std::int64_t height, const std::string& name);

}  // namespace valgus
