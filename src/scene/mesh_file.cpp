// read_mesh_file: picks the reader by extension, checks what the file names
// and what loading it would cost before any importer runs, then checks what
// every reader must deliver (triangles, finite positions, usable normals).
#include "scene/mesh_file.h"

#include "geometry/height_field.h"
#include "image/height_png.h"
#include "scene/assimp_import.h"
#include "scene/file_access.h"
#include "scene/gltf_check.h"
#include "scene/gltf_textures.h"
#include "scene/limits.h"
#include "scene/obj_smoothing.h"
#include "scene/assimp_check.h"
#include "scene/ply_reader.h"

#include <valgus/error.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace valgus {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check_mesh(MeshFile& file, const std::string& path) {
  Mesh& mesh = file.mesh;
  if (mesh.triangles.empty()) throw Error(path + ": contains no triangles");
  if (file.lights.size() > limits::kMaxLights || file.materials.size() > limits::kMaxMaterials) {
    throw Error(path + ": " + std::to_string(file.lights.size()) + " lights and " +
                std::to_string(file.materials.size()) + " materials, more than the limits of " +
                std::to_string(limits::kMaxLights) + " and " + std::to_string(limits::kMaxMaterials));
  }
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!finite(mesh.positions[i])) throw Error(path + ": vertex " + std::to_string(i) + " has a non-finite position");
  }
  // The renderer reads normal i for position i: a reader that delivered
  // another count would make it read past the array.
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size()) {
    throw Error(path + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                std::to_string(mesh.positions.size()) + " vertices (one per vertex)");
  }
  // One unusable normal (zero, NaN) makes the file's normals untrustworthy
  // as a whole; they are then computed like for a file without normals.
  for (glm::vec3& n : mesh.normals) {
    const float len = glm::length(n);
    if (!(len > 0) || !finite(n / len)) {
      mesh.normals.clear();
      break;
    }
    n /= len;
  }
}

}  // namespace

MeshFile read_mesh_file(const std::string& path, const LoadOptions& options) {
  check_readable_file(path);
  const std::string ext = lower_extension(path);
  MeshFile file;
  if (ext == ".ply") {
    file = read_ply(path, read_file(path, options), options.memory_limit());
  } else if (ext == ".png") {
    const HeightMap map = read_height_png(path);
    // The grid mesh: a position and a normal per sample, two triangles per cell.
    const double estimate = double(map.samples.size()) * (12 + 12 + 2 * 12);
    if (estimate > double(options.memory_limit()))
      throw Error(path + ": a " + std::to_string(map.width) + " x " + std::to_string(map.height) +
                  " height map needs more than the memory limit");
    file.mesh = height_field_mesh(map.width, map.height, map.samples);
  } else if (ext == ".gltf" || ext == ".glb") {
    const GltfData data = check_gltf(path, options);
    GltfTextures textures = read_gltf_textures(path, data);
    AssimpOptions assimp;
    assimp.gltf = true;
    assimp.gltf_extras = &data.extras;
    assimp.gltf_textures = &textures;
    file = import_with_assimp(path, assimp);
  } else {
    const std::string text = check_assimp_input(path, ext, options);
    AssimpOptions assimp;
    assimp.keep_normals = ext != ".stl";
    file = import_with_assimp(path, assimp);
    // File normals win; only computed ones follow the smoothing groups.
    if (ext == ".obj" && file.mesh.normals.empty()) {
      ObjSmoothing smoothing = obj_smoothing_groups(text, file.mesh);
      if (smoothing.unmatched) {
        std::fprintf(stderr, "valgus: %s: ignoring the smoothing groups (the importer reordered the faces); the crease angle decides\n",
                     path.c_str());
      }
      file.smoothing_groups = std::move(smoothing.groups);
    }
  }
  check_mesh(file, path);
  return file;
}

}  // namespace valgus
