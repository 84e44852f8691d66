#pragma once
// The two decoders behind decode_image, each for bytes already known to
// carry its signature.
#include "texture/image_header.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace valgus {

DecodedImage decode_png(const std::uint8_t* bytes, std::size_t size, const std::string& name,
                        const ImageHeaderCheck& check);
DecodedImage decode_jpeg(const std::uint8_t* bytes, std::size_t size, const std::string& name,
                         const ImageHeaderCheck& check);

// Throws "name: image is W x H, larger than ..." unless the size is within
// kMaxTextureSide and kMaxTextureTexels (and positive). Both decoders call
// it on the header's size, then the caller's ImageHeaderCheck once they know
// the channels they will deliver, before allocating the samples.
void check_image_size(std::int64_t width, std::int64_t height, const std::string& name);

}  // namespace valgus
