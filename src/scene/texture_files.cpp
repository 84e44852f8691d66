#include "scene/texture_files.h"

#include "scene/file_access.h"

#include <valgus/error.h>

namespace valgus {

void TextureBudget::charge(const ImageHeader& header, const Sampler& sampler, const std::string& name) {
  // The codes are freed once the texels are made, but both exist at once.
  const std::uint64_t bytes = decoded_image_bytes(header) + texture_bytes(header, sampler);
  const std::uint64_t limit = options_.memory_limit();
  if (bytes > limit || used_ > limit - bytes) {
    throw Error(name + ": a " + std::to_string(header.width) + " x " + std::to_string(header.height) +
                " image with " + std::to_string(header.channels) + " channels: loading would need about " +
                format_bytes(used_ + bytes) + " with its texels and mip chain, more than the memory limit of " +
                format_bytes(limit) + " (--max-memory)");
  }
  used_ += bytes;
}

Texture load_texture(const std::string& file, const std::string* bytes, TextureEncoding encoding,
                     const Sampler& sampler, const std::string& where, TextureBudget& budget) {
  try {
    const std::string data = bytes ? *bytes : read_file(file, budget.options());
    const DecodedImage image =
        decode_image(reinterpret_cast<const std::uint8_t*>(data.data()), data.size(), file,
                     [&](const ImageHeader& header) { budget.charge(header, sampler, file); });
    return make_texture(image, encoding, sampler, file);
  } catch (const Error& e) {
    throw Error(where + e.what());
  }
}

}  // namespace valgus
