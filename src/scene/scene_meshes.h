#pragma once
// From mesh-file data to what the renderer draws: computed normals where the
// file has none, and the file's per-triangle materials as scene indices.
#include "scene/mesh_file.h"

#include <cstdint>

namespace valgus {

// Where a mesh file's materials sit in the scene: file material i is scene
// material first + i; triangles without a file material get `fallback`.
struct MaterialPlacement {
  std::uint32_t first = 0;
  std::uint32_t fallback = 0;
};

// How normals are computed when the file has none (the file's win).
struct NormalRecipe {
  NormalWeighting weighting = NormalWeighting::unit;
  double crease_deg = LoadOptions::kDefaultCreaseDeg;
  auto operator<=>(const NormalRecipe&) const = default;
};

// `placement` null: the object's material covers the whole mesh (no
// triangle_material). `normals` applies only when the file has no normals.
// `mirrored`: the object's matrix has det < 0, which would turn its
// counter-clockwise faces clockwise; the triangles are wound the other way
// to compensate (normals, computed before, still point out of the surface).
// Takes the file by value: pass it moved when no other object needs it.
Mesh scene_mesh(MeshFile file, const NormalRecipe& normals, const MaterialPlacement* placement,
                bool mirrored);

// Appends the file's textures to scene.textures and returns its materials'
// texture references re-indexed to the scene (parallel to file.materials;
// empty references when the file has none): what a Material takes where the
// file's materials join the scene.
std::vector<MaterialTextures> join_file_textures(Scene& scene, MeshFile& file);

// Appends the default material (scene.h's Material defaults, named
// "default") and returns its index.
std::uint32_t add_default_material(Scene& scene);

}  // namespace valgus
