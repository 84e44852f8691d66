#pragma once
// Textures of mesh files: decoding each image once per encoding, with errors
// that name the material, the texture slot and the image.
#include "texture/image_header.h"

#include <valgus/scene_io.h>
#include <valgus/texture.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace valgus {

// What the textures of one model file may hold together: the memory limit
// (--max-memory) less what loading its geometry was estimated to need. Each
// texture is charged, from its image header, before its samples are
// allocated: its decoded codes, its texels (texture_bytes) and mip chain
// (docs/robustness.md).
class TextureBudget {
 public:
  TextureBudget(const LoadOptions& options, std::uint64_t geometry_bytes)
      : options_(options), used_(geometry_bytes) {}
  // Throws valgus::Error "name: a W x H image with C channels: loading would
  // need about ..., more than the memory limit of ... (--max-memory)".
  void charge(const ImageHeader& header, const Sampler& sampler, const std::string& name);
  const LoadOptions& options() const { return options_; }

 private:
  LoadOptions options_;
  std::uint64_t used_;
};

// Decodes `bytes` (or the file at `file` when bytes is null; `file` already
// passed the file-access policy, resolve_reference) into a texture, charged
// to `budget`; `where` starts every error line ("model.gltf: material
// \"Brass\": baseColorTexture: ") and is followed by the image's own error
// ("tex.png: no such file", "tex.png: corrupt PNG: ...").
Texture load_texture(const std::string& file, const std::string* bytes, TextureEncoding encoding,
                     const Sampler& sampler, const std::string& where, TextureBudget& budget);

// Textures of one file, each decoded once per (key, encoding): the key is
// the glTF texture index or the MTL file name.
class TextureTable {
 public:
  template <typename Key, typename Load>
  std::int32_t index(const Key& key, TextureEncoding encoding, Load&& load) {
    const auto k = std::make_pair(to_key(key), encoding);
    if (auto it = index_.find(k); it != index_.end()) return it->second;
    textures_.push_back(load());
    const auto i = static_cast<std::int32_t>(textures_.size() - 1);
    index_.emplace(k, i);
    return i;
  }
  std::vector<Texture> take() { return std::move(textures_); }

 private:
  static std::string to_key(const std::string& s) { return s; }
  static std::string to_key(std::size_t i) { return "#" + std::to_string(i); }
  std::vector<Texture> textures_;
  std::map<std::pair<std::string, TextureEncoding>, std::int32_t> index_;
};

}  // namespace valgus
