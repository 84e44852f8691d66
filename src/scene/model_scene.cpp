// load_model_scene: `valgus render model.obj` without a scene file. The
// defaults chosen here are documented in docs/scene-format.md.
#include "scene/mesh_file.h"
#include "scene/scene_meshes.h"

#include <valgus/scene_io.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <numbers>
#include <utility>

namespace valgus {
namespace {

constexpr float kFovY = 45;       // degrees
constexpr float kMargin = 1.1f;   // bounding sphere radius kept free around the model
constexpr float kAmbient = 0.1f;

// Looks along -Z at the centre of the bounding box, from just far enough
// for the bounding sphere (with a margin) to fit the vertical field of view.
Camera frame_bounds(const std::vector<glm::vec3>& positions) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::vec3 centre = 0.5f * (lo + hi);
  float radius = 0.5f * glm::length(hi - lo);
  if (!(radius > 0)) radius = 1;  // a single point: any scale will do
  const float distance = kMargin * radius / std::sin(glm::radians(kFovY) / 2);
  Camera c;
  c.eye = centre + glm::vec3(0, 0, distance);
  c.target = centre;
  c.up = glm::vec3(0, 1, 0);
  c.fov_y_deg = kFovY;
  // The model lies between distance - radius and distance + radius.
  c.near = (distance - radius) / 2;
  c.far = (distance + radius) * 2;
  return c;
}

}  // namespace

bool is_model_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".gltf" || ext == ".glb" || ext == ".obj" || ext == ".ply" || ext == ".stl";
}

Scene load_model_scene(const std::string& path, const LoadOptions& options) {
  MeshFile file = read_mesh_file(path, options);
  Scene scene;
  scene.width = 800;
  scene.height = 600;
  scene.camera = frame_bounds(file.mesh.positions);
  scene.materials = file.materials;
  scene.lights = file.lights;
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool gltf = ext == ".gltf" || ext == ".glb" || ext == ".GLTF" || ext == ".GLB";
  if (!scene.lights.empty()) {
    // Lit by its own lights alone, as glTF viewers do: no ambient, no head light.
    scene.ambient = glm::vec3(0);
  } else {
    scene.ambient = glm::vec3(kAmbient);
    // A head light: parallel light travelling from the eye along the view.
    Light head;
    head.type = LightType::directional;
    head.direction = glm::vec3(0, 0, -1);
    if (gltf) {
      // pi lux: a white Lambertian surface facing it shows its base colour
      // (f = base / pi), as a Phong k_d does under L = 1.
      head.color = glm::vec3(std::numbers::pi_v<float>);
      static std::once_flag said;
      std::call_once(said, [&] {
        std::fprintf(stderr, "valgus: %s has no lights: lit by the default head light (pi lux along the view) and "
                             "ambient 0.1 (docs/scene-format.md)\n", path.c_str());
      });
    }
    scene.lights.push_back(head);
  }
  Object object;
  object.shading = ShadingMode::phong;
  MaterialPlacement placement;
  const auto& tm = file.mesh.triangle_material;
  const bool file_materials = !tm.empty();
  if (!file_materials || std::find(tm.begin(), tm.end(), kNoFileMaterial) != tm.end()) {
    placement.fallback = add_default_material(scene);
    if (gltf) {
      // glTF's default material: metallic-roughness, white, metallic and
      // roughness 1 (the specification's defaults).
      Material& m = scene.materials[placement.fallback];
      m.model = ReflectionModel::gltf_pbr;
      m.metallic = m.roughness = 1;
      m.diffuse = m.base_color = m.ambient = glm::vec3(1);
    }
  }
  object.material = file_materials ? tm[0] : placement.fallback;
  scene.meshes.push_back(scene_mesh(std::move(file), NormalWeighting::unit, file_materials ? &placement : nullptr, false));
  scene.objects.push_back(object);
  return scene;
}

}  // namespace valgus
