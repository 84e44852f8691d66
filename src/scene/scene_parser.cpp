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

int image_side(const json::Node& node) {
  const std::int64_t v = node.integer();
  if (v < 1 || v > kMaxImageSide) {
    node.fail("must be an integer from 1 to " + std::to_string(kMaxImageSide) + ", got " + std::to_string(v));
  }
  return static_cast<int>(v);
}

void parse_image(const json::Node& node, Scene& scene) {
  const json::Object obj(node, {"width", "height", "background"});
  if (auto n = obj.get("width")) scene.width = image_side(*n);
  if (auto n = obj.get("height")) scene.height = image_side(*n);
  if (auto n = obj.get("background")) scene.background = scene_values::color(*n);
}

Camera parse_camera(const json::Node& node) {
  const json::Object obj(node, {"eye", "target", "up", "fov_y", "near", "far"});
  Camera c;
  if (auto n = obj.get("eye")) c.eye = n->vec3();
  if (auto n = obj.get("target")) c.target = n->vec3();
  if (auto n = obj.get("up")) c.up = n->vec3();
  if (auto n = obj.get("fov_y")) c.fov_y_deg = scene_values::in_range(*n, 0, 180, true);
  const std::optional<json::Node> near = obj.get("near"), far = obj.get("far");
  if (near) {
    c.near = near->number();
    if (!(c.near > 0)) near->fail("must be > 0, got " + near->json().dump());
  }
  if (far) c.far = far->number();
  if (!(c.far > c.near)) {
    // Blame the key the user wrote; with both defaults this cannot happen.
    (far ? *far : *near).fail("near (" + scene_values::format(c.near) + ") must be less than far (" +
                              scene_values::format(c.far) + ")");
  }
  // Degenerate views have no camera frame. Compare in double so that huge
  // and tiny coordinates behave alike, relative to the scene's scale.
  const glm::dvec3 view = glm::dvec3(c.target) - glm::dvec3(c.eye);
  const double scale = std::max({1.0, glm::length(glm::dvec3(c.eye)), glm::length(glm::dvec3(c.target))});
  if (glm::length(view) <= 1e-6 * scale) {
    obj.node().fail("eye and target are the same point: no view direction");
  }
  const glm::dvec3 up(c.up);
  if (glm::length(up) == 0) (obj.get("up") ? *obj.get("up") : obj.node()).fail("zero-length up vector");
  if (glm::length(glm::cross(glm::normalize(view), glm::normalize(up))) < 1e-6) {
    (obj.get("up") ? *obj.get("up") : obj.node()).fail("up is parallel to the view direction (target - eye)");
  }
  return c;
}

}  // namespace

Scene parse_scene(const std::string& json_text, const std::string& origin, const LoadOptions& options) {
  const json::Json doc = json::parse(json_text, origin);
  const json::Node root(doc, "", origin);
  const json::Object top(root, {"image", "camera", "ambient", "shading", "normals", "lights", "materials",
                                "objects"});
  Scene scene;
  if (auto n = top.get("image")) parse_image(*n, scene);
  if (auto n = top.get("camera")) scene.camera = parse_camera(*n);
  if (auto n = top.get("ambient")) scene.ambient = scene_values::color(*n);

  scene_parts::ObjectDefaults defaults;
  if (auto n = top.get("shading")) defaults.shading = scene_values::shading_mode(*n);
  if (auto n = top.get("normals")) defaults.normals = scene_values::normal_weighting(*n);

  if (auto n = top.get("lights")) {
    check_count(*n, limits::kMaxLights, "lights");
    for (const json::Node& light : n->elements()) scene.lights.push_back(scene_parts::parse_light(light));
  }
  std::map<std::string, std::uint32_t> names;
  if (auto n = top.get("materials")) {
    check_count(*n, limits::kMaxMaterials, "materials");
    for (const auto& [name, node] : n->members()) {
      names.emplace(name, static_cast<std::uint32_t>(scene.materials.size()));
      scene.materials.push_back(scene_parts::parse_material(node, name));
    }
  }
  if (auto n = top.get("objects")) {
    scene_parts::parse_objects(*n, defaults, names, std::filesystem::path(origin).parent_path(), options,
                              scene);
  }
  return scene;
}

Scene load_scene(const std::string& path, const LoadOptions& options) {
  return parse_scene(read_file(path, options), path, options);
}

}  // namespace valgus
