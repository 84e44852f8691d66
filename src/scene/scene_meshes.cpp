#include "scene/scene_meshes.h"

#include <utility>

namespace valgus {

Mesh scene_mesh(MeshFile file, const NormalRecipe& normals, const MaterialPlacement* placement, bool mirrored) {
  Mesh mesh;
  mesh.positions = std::move(file.mesh.positions);
  mesh.triangles = std::move(file.mesh.triangles);
  if (file.mesh.normals.empty()) {
    compute_crease_normals(mesh, normals.weighting, normals.crease_deg);
  } else {
    mesh.normals = std::move(file.mesh.normals);
  }
  if (mirrored) {
    for (glm::uvec3& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  if (placement) {
    mesh.triangle_material.reserve(file.mesh.triangle_material.size());
    for (std::uint32_t m : file.mesh.triangle_material) {
      mesh.triangle_material.push_back(m == kNoFileMaterial ? placement->fallback : placement->first + m);
    }
  }
  return mesh;
}

std::uint32_t add_default_material(Scene& scene) {
  Material m;
  m.name = "default";
  scene.materials.push_back(m);
  return static_cast<std::uint32_t>(scene.materials.size() - 1);
}

}  // namespace valgus
