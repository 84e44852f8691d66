// read_mesh_file: picks the reader by extension, then checks what every
// reader must deliver (triangles, finite positions, usable normals).
#include "scene/mesh_file.h"

#include "scene/assimp_import.h"
#include "scene/file_access.h"
#include "scene/gltf_check.h"
#include "geometry/height_field.h"
#include "image/height_png.h"
#include "scene/ply_reader.h"

#include <valgus/error.h>

#include <algorithm>
#include <cctype>
#include <cmath>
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
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!finite(mesh.positions[i])) throw Error(path + ": vertex " + std::to_string(i) + " has a non-finite position");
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

MeshFile read_mesh_file(const std::string& path) {
  check_readable_file(path);
  const std::string ext = lower_extension(path);
  MeshFile file;
  if (ext == ".ply") {
    file = read_ply(path, read_file(path));
  } else if (ext == ".png") {
    const HeightMap map = read_height_png(path);
    file.mesh = height_field_mesh(map.width, map.height, map.samples);
  } else if (ext == ".gltf" || ext == ".glb") {
    check_gltf(path);
    AssimpOptions options;
    options.gltf = true;
    file = import_with_assimp(path, options);
  } else {
    AssimpOptions options;
    options.keep_normals = ext != ".stl";
    file = import_with_assimp(path, options);
  }
  check_mesh(file, path);
  return file;
}

}  // namespace valgus
