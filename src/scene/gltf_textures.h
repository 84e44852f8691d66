#pragma once
// glTF material texture references, textures, samplers and images, read from
// the file's JSON (assimp 5.2 loses KHR_texture_transform and some sampler
// detail): what the importer returns per material next to Material.
#include "scene/gltf_check.h"

#include <valgus/texture.h>

#include <string>
#include <vector>

namespace valgus {

struct GltfTextures {
  std::vector<Texture> textures;
  std::vector<MaterialTextures> materials;  // indexed like the file's materials
};

// Throws valgus::Error "path: materials[i].normalTexture...: what" for bad
// references, texCoord sets other than 0 and 1, unknown sampler codes, and
// images that are missing, corrupt, too large or not PNG/JPEG, image uris
// that leave the model's folder (file_access.h), and textures beyond what
// options.memory_limit() leaves after data.geometry_bytes.
GltfTextures read_gltf_textures(const std::string& path, const GltfData& data, const LoadOptions& options);

}  // namespace valgus
