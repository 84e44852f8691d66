// decode_image (PNG through libpng, JPEG through libjpeg-turbo, chosen by
// signature) on arbitrary bytes, with a header check that charges what the
// texture will hold against a memory limit as TextureBudget does, then
// make_texture with its mip chain, as both colour and data, for what the
// checks let through.
#include "fuzz_file.h"
#include "texture/image_header.h"

#include <valgus/error.h>
#include <valgus/texture.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const valgus::Sampler mipmapped;
  valgus::Sampler nearest;
  nearest.min = valgus::MinFilter::nearest;
  try {
    const valgus::DecodedImage image = valgus::decode_image(data, size, "input", [&](const valgus::ImageHeader& h) {
      const std::uint64_t bytes = valgus::decoded_image_bytes(h) + valgus::texture_bytes(h, mipmapped) +
                                  valgus::texture_bytes(h, nearest);
      if (bytes > valgus::fuzz::kFuzzMemory) throw valgus::Error("input: over the memory limit");
    });
    valgus::make_texture(image, valgus::TextureEncoding::srgb, mipmapped, "input");
    valgus::make_texture(image, valgus::TextureEncoding::linear, nearest, "input");
  } catch (const valgus::Error&) {
  }
  return 0;
}
