// decode_image (PNG through libpng, JPEG through libjpeg-turbo, chosen by
// signature) on arbitrary bytes, then make_texture with its mip chain, as
// both colour and data, for what the size checks let through.
#include <valgus/error.h>
#include <valgus/texture.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const valgus::DecodedImage image = valgus::decode_image(data, size, "input");
    valgus::make_texture(image, valgus::TextureEncoding::srgb, valgus::Sampler{}, "input");
    valgus::Sampler nearest;
    nearest.min = valgus::MinFilter::nearest;
    valgus::make_texture(image, valgus::TextureEncoding::linear, nearest, "input");
  } catch (const valgus::Error&) {
  }
  return 0;
}
