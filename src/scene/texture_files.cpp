#include "scene/texture_files.h"

#include "scene/file_access.h"

#include <valgus/error.h>

namespace valgus {

Texture load_texture(const std::string& file, const std::string* bytes, TextureEncoding encoding,
                     const Sampler& sampler, const std::string& where) {
  try {
    const std::string data = bytes ? *bytes : read_file(file);
    const DecodedImage image =
        decode_image(reinterpret_cast<const std::uint8_t*>(data.data()), data.size(), file);
    return make_texture(image, encoding, sampler, file);
  } catch (const Error& e) {
    throw Error(where + e.what());
  }
}

}  // namespace valgus
