#include "scene/scene_meshes.h"

#include "geometry/weld.h"
#include "memory/huge_pages.h"

#include <utility>

namespace valgus {

Mesh scene_mesh(MeshFile file, const NormalRecipe& normals, const MaterialPlacement* placement, bool mirrored) {
  Mesh mesh;
  mesh.positions = std::move(file.mesh.positions);
  mesh.triangles = std::move(file.mesh.triangles);
  mesh.uv0 = std::move(file.mesh.uv0);
  mesh.uv1 = std::move(file.mesh.uv1);
  mesh.colors = std::move(file.mesh.colors);
  mesh.tangents = std::move(file.mesh.tangents);
  if (file.mesh.normals.empty()) {
    // Faces are gathered by position, so UV or colour seams do not crease.
    // OBJ smoothing groups, where the file has them, replace the angle.
    compute_crease_normals(mesh, normals.weighting, normals.crease_deg, file.smoothing_groups);
  } else {
    mesh.normals = std::move(file.mesh.normals);
  }
  // Tangents are generated only for what needs them: a normal map, through
  // the UV set it reads (the first such material decides; glTF files that
  // mix sets for normal maps within one mesh are not known to exist).
  if (mesh.tangents.empty()) {
    for (const MaterialTextures& m : file.material_textures) {
      if (m[TextureSlot::normal].present()) {
        compute_vertex_tangents(mesh, m[TextureSlot::normal].texcoord);
        break;
      }
    }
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
  // The rasterizer reads triangles and vertices in tile order, out of mesh order.
  memory::use_huge_pages(mesh.triangles);
  memory::use_huge_pages(mesh.positions);
  memory::use_huge_pages(mesh.normals);
  return mesh;
}

std::vector<MaterialTextures> join_file_textures(Scene& scene, MeshFile& file) {
  const auto first = static_cast<std::int32_t>(scene.textures.size());
  for (Texture& t : file.textures) scene.textures.push_back(std::move(t));
  file.textures.clear();
  std::vector<MaterialTextures> refs(file.materials.size());
  for (std::size_t m = 0; m < refs.size() && m < file.material_textures.size(); ++m) {
    refs[m] = file.material_textures[m];
    for (TextureRef& r : refs[m].slots) {
      if (r.present()) r.index += first;
    }
  }
  return refs;
}

std::uint32_t add_default_material(Scene& scene) {
  Material m;
  m.name = "default";
  scene.materials.push_back(m);
  return static_cast<std::uint32_t>(scene.materials.size() - 1);
}

}  // namespace valgus
