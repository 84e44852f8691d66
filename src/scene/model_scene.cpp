// load_model_scene: `valgus render model.obj` without a scene file. The
// defaults chosen here are documented in docs/scene-format.md, "Model files".
#include "scene/mesh_file.h"
#include "scene/scene_meshes.h"

#include <valgus/error.h>
#include <valgus/scene_io.h>

#include <glm/gtc/matrix_transform.hpp>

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
constexpr float kMargin = 1.05f;  // the bounding sphere, 5 % larger, fits the narrower field of view
constexpr float kAmbient = 0.1f;

struct Sphere {
  glm::vec3 centre;
  float radius;
};

// Centred on the bounding box, just large enough for every vertex.
Sphere bounding_sphere(const std::vector<glm::vec3>& positions) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::vec3 centre = 0.5f * (lo + hi);
  float radius = 0;
  for (const glm::vec3& p : positions) radius = std::max(radius, glm::length(p - centre));
  if (!(radius > 0)) radius = 1;  // a single point: any scale will do
  return {centre, radius};
}

// Near and far planes around the sphere as seen from the eye (an eye inside
// it keeps a near plane of 1/1000 of the radius).
void fit_clip_planes(Camera& c, const Sphere& s) {
  const float d = glm::length(c.eye - s.centre);
  c.near = std::max(d - s.radius, 1e-3f * s.radius) * 0.9f;
  c.far = (d + s.radius) * 1.1f;
}

// Looks at the sphere's centre from azimuth/elevation, from just far enough
// for the sphere (with the margin) to fit the narrower of the vertical and
// horizontal fields of view of a width x height image.
Camera default_view(const Sphere& s, glm::vec2 orbit_deg, int width, int height, float fov_y_deg) {
  const float az = glm::radians(orbit_deg.x), el = glm::radians(orbit_deg.y);
  const float half_v = glm::radians(fov_y_deg) / 2;
  const float half_h = std::atan(std::tan(half_v) * static_cast<float>(width) / static_cast<float>(height));
  const float distance = kMargin * s.radius / std::sin(std::min(half_v, half_h));
  Camera c;
  c.target = s.centre;
  c.eye = s.centre + distance * glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  // Straight up or down, +Y cannot be up: use the direction of azimuth 0 then.
  const bool vertical = std::abs(std::cos(el)) < 1e-4f;
  c.up = vertical ? glm::vec3(-std::sin(az), 0, -std::cos(az)) * (el > 0 ? 1.0f : -1.0f) : glm::vec3(0, 1, 0);
  c.fov_y_deg = fov_y_deg;
  fit_clip_planes(c, s);
  return c;
}

// Key, fill and rim lights fixed to the camera (x right, y up, z towards the
// viewer), as directions *towards* the light and intensities. A white
// material (k_a = k_d = 1, no specular) peaks at 0.1 + 0.80 = 0.90 where the
// key light meets the surface head-on (a test checks every subset of lights
// at once), so nothing clips.
struct RigLight {
  glm::vec3 towards;
  float intensity;
};
constexpr RigLight kRig[] = {
    {{-1.0f, 1.0f, 1.0f}, 0.80f},   // key: upper left, in front
    {{1.0f, -0.2f, 0.8f}, 0.25f},   // fill: right, a little below
    {{0.3f, 1.0f, -1.2f}, 0.30f},   // rim: above and behind, lights the silhouette
};

// `unit`: pi for glTF's metallic-roughness materials (see below), else 1.
std::vector<Light> camera_rig(const Camera& c, float unit) {
  const glm::vec3 back = glm::normalize(c.eye - c.target);
  const glm::vec3 right = glm::normalize(glm::cross(c.up, back));
  const glm::vec3 up = glm::cross(back, right);
  std::vector<Light> lights;
  for (const RigLight& r : kRig) {
    Light l;
    l.type = LightType::directional;
    const glm::vec3 t = glm::normalize(r.towards);
    l.direction = -glm::normalize(t.x * right + t.y * up + t.z * back);  // the way the light travels
    l.color = glm::vec3(r.intensity * unit);
    lights.push_back(l);
  }
  return lights;
}

}  // namespace

bool is_model_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".gltf" || ext == ".glb" || ext == ".obj" || ext == ".ply" || ext == ".stl";
}

void apply_camera_overrides(Camera& camera, const ModelView& view) {
  if (view.eye) camera.eye = *view.eye;
  if (view.target) camera.target = *view.target;
  if (view.up) camera.up = *view.up;
  if (view.fov_y_deg) camera.fov_y_deg = *view.fov_y_deg;
  const glm::vec3 look = camera.target - camera.eye;
  if (!(glm::length(look) > 0)) throw Error("the camera's eye and target are the same point (--eye, --target)");
  if (!(glm::length(glm::cross(glm::normalize(look), glm::normalize(camera.up))) > 1e-6f))
    throw Error("the camera's up is parallel to its view direction (--eye, --target, --up): choose another --up");
}

Scene load_model_scene(const std::string& path, const LoadOptions& options, const ModelView& view) {
  MeshFile file = read_mesh_file(path, options);
  Scene scene;
  scene.width = view.width;
  scene.height = view.height;
  const Sphere sphere = bounding_sphere(file.mesh.positions);
  if (view.camera && *view.camera >= static_cast<int>(file.cameras.size()))
    throw Error(path + ": --camera " + std::to_string(*view.camera) + ": the file has " +
                std::to_string(file.cameras.size()) + " camera" + (file.cameras.size() == 1 ? "" : "s") +
                (file.cameras.empty() ? "" : " (0 to " + std::to_string(file.cameras.size() - 1) + ")"));
  if (!view.orbit && !file.cameras.empty()) {
    scene.camera = file.cameras[view.camera.value_or(0)];
  } else {
    const glm::vec2 orbit = view.orbit.value_or(glm::vec2(kModelAzimuthDeg, kModelElevationDeg));
    scene.camera = default_view(sphere, orbit, view.width, view.height, view.fov_y_deg.value_or(kFovY));
  }
  apply_camera_overrides(scene.camera, view);
  if (view.eye || view.target) fit_clip_planes(scene.camera, sphere);
  scene.materials = file.materials;
  const std::vector<MaterialTextures> refs = join_file_textures(scene, file);
  for (std::size_t m = 0; m < refs.size(); ++m) scene.materials[m].textures = refs[m];
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool gltf = ext == ".gltf" || ext == ".glb" || ext == ".GLTF" || ext == ".GLB";
  if (!file.lights.empty()) {
    // Lit by its own lights alone, as glTF viewers do: no ambient, no default lights.
    scene.lights = file.lights;
    scene.ambient = glm::vec3(0);
  } else {
    scene.ambient = glm::vec3(kAmbient);
    // glTF materials are metallic-roughness (f = base / pi): pi lux shows a
    // white Lambertian surface as a Phong k_d shows under L = 1.
    scene.lights = camera_rig(scene.camera, gltf ? std::numbers::pi_v<float> : 1.0f);
    if (gltf) {
      static std::once_flag said;
      std::call_once(said, [&] {
        std::fprintf(stderr, "valgus: %s has no lights: lit by the default key, fill and rim lights (pi lux x "
                             "0.8, 0.25, 0.3) and ambient 0.1 (docs/scene-format.md)\n", path.c_str());
      });
    }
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
  scene.meshes.push_back(scene_mesh(std::move(file), {NormalWeighting::unit, options.crease_deg},
                                    file_materials ? &placement : nullptr, false));
  scene.objects.push_back(object);
  return scene;
}

}  // namespace valgus
