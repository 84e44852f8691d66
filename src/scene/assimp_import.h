#pragma once
// Mesh files read through assimp (glTF/glb, OBJ+MTL, STL and whatever else
// assimp 5.2 knows), flattened into one MeshFile in the file's world space.
#include "scene/gltf_check.h"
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
};

MeshFile import_with_assimp(const std::string& path, const AssimpOptions& options);

}  // namespace valgus
