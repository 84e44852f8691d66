#pragma once
// What a decoder reads from an image's header before it allocates any
// sample, for the readers that refuse an image by what it would cost (the
// textures' memory budget, a height map's or NPR ramp's own size limit):
// decode_image with a check, and the bytes a decoded image and its texture
// will hold.
#include <valgus/texture.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace valgus {

// The size, and the channels and bit depth the decoder will deliver (after
// palette, tRNS and low-bit-depth expansion; JPEG: 1 or 3 channels of 8 bits).
struct ImageHeader {
  int width = 0;
  int height = 0;
  int channels = 0;
  int bit_depth = 8;
};

// Called once the header is read and its size checked against
// kMaxTextureSide and kMaxTextureTexels, before the samples are allocated;
// throws valgus::Error to refuse the image.
using ImageHeaderCheck = std::function<void(const ImageHeader&)>;

// decode_image (valgus/texture.h), with `check` run on the header.
DecodedImage decode_image(const std::uint8_t* bytes, std::size_t size, const std::string& name,
                          const ImageHeaderCheck& check);

// Bytes the decoded codes of an image with this header hold.
std::uint64_t decoded_image_bytes(const ImageHeader& header);

// Bytes of texels make_texture will hold for an image with this header: its
// level 0 (rgba8, 4 bytes a texel, for 8-bit images; `channels` floats for
// 16-bit ones) and, when the sampler's minification filter uses mipmaps,
// every level of the chain (summed level by level, not bounded by 4/3: a
// 16384 x 1 image's chain is twice its level 0), plus, for an 8-bit image
// with a chain, the float level 0 the chain is built from, held meanwhile.
std::uint64_t texture_bytes(const ImageHeader& header, const Sampler& sampler);

}  // namespace valgus
