#pragma once
// Mesh files read through assimp (glTF/glb, OBJ+MTL, STL and whatever else
// assimp 5.2 knows), flattened into one MeshFile in the file's world space.
#include "scene/gltf_check.h"
#include "scene/gltf_textures.h"
#include "scene/mesh_file.h"

#include <string>

namespace valgus {

struct AssimpOptions {
  // False for STL, whose per-facet normals are not vertex normals: they are
  // dropped before vertices are joined, so that we can compute smooth ones.
  bool keep_normals = true;
  // glTF: assimp appends its default material (for primitives without one)
  // after the materials the file uses, so it is the last one. For other
  // formats assimp's default is recognised by its name.
  bool gltf = false;
  const GltfExtras* gltf_extras = nullptr;  // glTF: what assimp does not read
  // glTF: the materials' texture references read from the file's JSON,
  // indexed like assimp's materials (the file's order). Null for other
  // formats, whose texture maps (MTL map_Kd, ...) come from assimp.
  GltfTextures* gltf_textures = nullptr;  // its textures are moved out
  // Other formats' texture maps: the file-access policy and memory limit
  // they are read under, and what the geometry was estimated to need
  // (check_assimp_input), which the textures' budget starts from.
  LoadOptions load;
  std::uint64_t geometry_bytes = 0;
};

MeshFile import_with_assimp(const std::string& path, const AssimpOptions& options);

}  // namespace valgus
