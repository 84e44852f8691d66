// parse_scene / load_scene: the top level of the JSON scene file
// (docs/scene-format.md), image and camera; the rest is in scene_parts.h.
#include "scene/file_access.h"
#include "scene/limits.h"
#include "scene/scene_parts.h"
#include "scene/scene_values.h"

#include <valgus/scene_io.h>

#include <algorithm>

namespace valgus {
namespace {

constexpr std::int64_t kMaxImageSide = 16384;

void check_count(const json::Node& node, std::size_t limit, const char* what) {
  if (node.json().size() > limit) {
    node.fail(std::to_string(node.json().size()) + " " + what + ", more than the limit of " + std::to_string(limit));
  }
}

int integer_from(const json::Node& node, int lo, int hi) {
  const std::int64_t v = node.integer();
  if (v < lo || v > hi) {
    node.fail("must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
              std::to_string(v));
  }
  return static_cast<int>(v);
}

int image_side(const json::Node& node) { return integer_from(node, 1, kMaxImageSide); }
int shadow_map_size(const json::Node& node) { return integer_from(node, kMinShadowMapSize, kMaxShadowMapSize); }

void parse_image(const json::Node& node, Scene& scene) {
  const json::Object obj(node, {"width", "height", "background", "msaa", "ssaa", "centroid"});
  if (auto n = obj.get("width")) scene.width = image_side(*n);
  if (auto n = obj.get("height")) scene.height = image_side(*n);
  if (auto n = obj.get("background")) scene.background = scene_values::color(*n);
  if (auto n = obj.get("msaa")) {
    const std::int64_t samples = n->integer();
    if (samples < 1 || samples > 16 || !is_msaa_count(static_cast<int>(samples)))
      n->fail("must be 1, 2, 4, 8 or 16 samples, got " + std::to_string(samples));
    scene.msaa = static_cast<int>(samples);
  }
  if (auto n = obj.get("ssaa")) scene.ssaa = integer_from(*n, 1, kMaxSupersampling);
  if (auto n = obj.get("centroid")) scene.centroid = n->boolean();
}

}  // namespace

Scene parse_scene(const std::string& json_text, const std::string& origin, const LoadOptions& options) {
  const json::Json doc = json::parse(json_text, origin);
  const json::Node root(doc, "", origin);
  const json::Object top(root, {"image", "camera", "ambient", "shading", "normals", "lights", "materials",
                                "objects", "animation", "shadow_method", "shadow_map_size"});
  Scene scene;
  if (auto n = top.get("image")) parse_image(*n, scene);
  if (auto n = top.get("camera")) scene.camera = scene_parts::parse_camera(*n, scene.camera);
  if (auto n = top.get("animation")) scene.camera_animation = scene_parts::parse_animation(*n, scene.camera);
  if (auto n = top.get("ambient")) scene.ambient = scene_values::color(*n);
  if (auto n = top.get("shadow_method")) scene.shadow_method = scene_values::shadow_method(*n);
  if (auto n = top.get("shadow_map_size")) scene.shadow_map_size = shadow_map_size(*n);

  scene_parts::ObjectDefaults defaults;
  defaults.crease_deg = options.crease_deg;
  if (auto n = top.get("shading")) defaults.shading = scene_values::shading_mode(*n);
  if (auto n = top.get("normals")) defaults.normals = scene_values::normal_weighting(*n);

  if (auto n = top.get("lights")) {
    check_count(*n, limits::kMaxLights, "lights");
    for (const json::Node& light : n->elements()) scene.lights.push_back(scene_parts::parse_light(light));
  }
  std::map<std::string, std::uint32_t> names;
  if (auto n = top.get("materials")) {
    check_count(*n, limits::kMaxMaterials, "materials");
    scene_parts::MaterialTextureReader textures(origin, options, scene.textures);
    for (const auto& [name, node] : n->members()) {
      names.emplace(name, static_cast<std::uint32_t>(scene.materials.size()));
      scene.materials.push_back(
          scene_parts::parse_material(node, name, std::filesystem::path(origin).parent_path(), textures));
    }
  }
  if (auto n = top.get("objects")) {
    scene_parts::parse_objects(*n, defaults, names, std::filesystem::path(origin).parent_path(), options,
                              scene);
  }
  // Outlines need each outlined mesh's edge adjacency: built once here.
  for (const Object& object : scene.objects) {
    Mesh& mesh = scene.meshes[object.mesh];
    if (object.outline.enabled && object.outline.method == OutlineMethod::mesh && mesh.edges.empty())
      compute_edge_adjacency(mesh);
  }
  return scene;
}

Scene load_scene(const std::string& path, const LoadOptions& options) {
  return parse_scene(read_file(path, options), path, options);
}

}  // namespace valgus
