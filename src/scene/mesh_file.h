#pragma once
// Reading one mesh file (glTF/glb, OBJ+MTL, STL through assimp; PLY with our
// own reader) into the file's world space, before it joins a scene.
#include <valgus/mesh.h>
#include <valgus/scene.h>
#include <valgus/scene_io.h>

#include <cstdint>
#include <string>
#include <vector>

namespace valgus {

// Marks a triangle the file gives no material of its own.
inline constexpr std::uint32_t kNoFileMaterial = 0xffffffffu;

struct MeshFile {
  // Node transforms applied. `normals` is empty when the file has none (they
  // are computed later with the object's weighting). `triangle_material`
  // indexes `materials` (or is kNoFileMaterial); it is empty when no triangle
  // has a material from the file.
  Mesh mesh;
  std::vector<Material> materials;
  // Parallel to `materials`: each material's texture references, whose
  // indices point into `textures` (offset them when the file joins a scene,
  // as for materials). Empty when the file references no textures.
  std::vector<MaterialTextures> material_textures;
  std::vector<Texture> textures;
  std::vector<Light> lights;  // glTF KHR_lights_punctual, in world space
  // glTF cameras in world space (perspective ones; near/far as the file
  // gives them), in file order.
  std::vector<Camera> cameras;
  // OBJ without `vn`: the smoothing group of each triangle (0 = off), which
  // then decides the computed normals instead of the crease angle. Empty
  // for other files and OBJ files without `s` statements.
  std::vector<std::uint32_t> smoothing_groups;
};

// Throws valgus::Error "path: what" for a missing, unreadable or malformed
// file, out-of-range indices, a file without triangles, a reference leaving
// the file's folder, or a file too big for options.memory_limit().
MeshFile read_mesh_file(const std::string& path, const LoadOptions& options = {});

}  // namespace valgus
