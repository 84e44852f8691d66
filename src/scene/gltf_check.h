#pragma once
// Checks a glTF 2.0 file (.gltf or .glb) before assimp reads it, for what
// assimp 5.2 does not check: it reads past buffer views when accessors
// overrun them, silently drops triangles whose indices are out of range, and
// can hang on a GLB whose chunk lengths exceed the file.
#include "scene/json_node.h"

#include <valgus/scene_io.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace valgus {

// What assimp 5.2 does not read from a glTF file, read while checking it.
struct GltfExtras {
  // Per glTF materials[i]: KHR_materials_emissive_strength (1 when absent).
  std::vector<float> emissive_strength;
  // Per glTF materials[i]: alphaMode and alphaCutoff (OPAQUE, 0.5 when absent).
  std::vector<AlphaMode> alpha_mode;
  std::vector<float> alpha_cutoff;
  // assimp's material i is the file's materials[assimp_material[i]]
  // (gltf_material_order.cpp); beyond its size, the same index.
  std::vector<std::uint32_t> assimp_material;
  // Per KHR_lights_punctual light, in the extension's order: range (0 = infinite).
  std::vector<float> light_range;
};

// The glTF material index of each material assimp imports, in assimp's order.
std::vector<std::uint32_t> assimp_material_order(const json::Node& root);

struct GltfBufferView {
  std::size_t buffer, offset, length, stride;
};

// What check_gltf read and checked, for the readers of what assimp does not
// give us (images and material texture references, gltf_textures.h).
struct GltfData {
  json::Json doc;
  std::vector<std::string> buffers;
  std::vector<GltfBufferView> views;
  GltfExtras extras;
  // What loading the buffers, accessors and node copies was estimated to
  // need: the textures get what the memory limit leaves.
  std::uint64_t geometry_bytes = 0;
};

// Throws valgus::Error "path: what" (with the JSON key, or line:column for
// malformed JSON) when the GLB container is broken, a buffer is shorter than
// its byteLength, a buffer view or accessor reaches past its buffer, a
// primitive's attributes disagree in count, or an index is out of range.
// Also: a uri leaving the model's folder (file_access.h), a node graph with a
// cycle, deeper than 256 levels or copying more than 10^6 nodes, and files
// whose loading would need more than options.memory_limit().
// Also throws for a negative emissiveStrength or a light range that is not > 0;
// KHR_texture_basisu and KHR_draco_mesh_compression in extensionsRequired
// are named as unsupported.
GltfData check_gltf(const std::string& path, const LoadOptions& options);

// The bytes of a `uri` node holding a data: URI ("data:<type>;base64,<data>");
// throws valgus::Error "<key>: only base64 data URIs are supported" or
// "<key>: invalid base64 data".
std::string data_uri_bytes(const json::Node& uri);
// The payload of a base64 data: URI (the text after the comma); nullopt
// for a character outside the base64 alphabet.
std::optional<std::string> decode_base64(const std::string& text);
// A relative URI's %XX escapes decoded, as glTF URIs are written.
std::string percent_decode(const std::string& uri);

}  // namespace valgus
