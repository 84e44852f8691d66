#pragma once
// Checks a glTF 2.0 file (.gltf or .glb) before assimp reads it, for what
// assimp 5.2 does not check: it reads past buffer views when accessors
// overrun them, silently drops triangles whose indices are out of range, and
// can hang on a GLB whose chunk lengths exceed the file.
#include <valgus/scene_io.h>

#include <string>
#include <vector>

namespace valgus {

// What assimp 5.2 does not read from a glTF file, read while checking it.
struct GltfExtras {
  // Per glTF materials[i]: KHR_materials_emissive_strength (1 when absent).
  std::vector<float> emissive_strength;
  // Per KHR_lights_punctual light, in the extension's order: range (0 = infinite).
  std::vector<float> light_range;
};

// Throws valgus::Error "path: what" (with the JSON key, or line:column for
// malformed JSON) when the GLB container is broken, a buffer is shorter than
// its byteLength, a buffer view or accessor reaches past its buffer, a
// primitive's attributes disagree in count, or an index is out of range.
// Also: a uri leaving the model's folder (file_access.h), a node graph with a
// cycle, deeper than 256 levels or copying more than 10^6 nodes, and files
// whose loading would need more than options.memory_limit().
// Also throws for a negative emissiveStrength or a light range that is not > 0.
GltfExtras check_gltf(const std::string& path, const LoadOptions& options);

}  // namespace valgus
