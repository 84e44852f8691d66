// The scene file's "camera" object and the animation's camera keys.
#include "scene/scene_parts.h"
#include "scene/scene_values.h"

#include <algorithm>

namespace valgus::scene_parts {

Camera parse_camera(const json::Node& node, const Camera& base, bool animation_key) {
  // A key moves the camera; its clipping planes stay the scene camera's.
  const json::Object obj = animation_key ? json::Object(node, {"frame", "eye", "target", "up", "fov_y"})
                                         : json::Object(node, {"eye", "target", "up", "fov_y", "near", "far",
                                                               "projection", "height"});
  Camera c = base;
  if (auto n = obj.get("eye")) c.eye = n->vec3();
  if (auto n = obj.get("target")) c.target = n->vec3();
  if (auto n = obj.get("up")) c.up = n->vec3();
  if (auto n = obj.get("fov_y")) c.fov_y_deg = scene_values::in_range(*n, 0, 180, true);
  if (auto n = obj.get("projection")) {
    const std::string p = n->string();
    if (p != "perspective" && p != "orthographic")
      n->fail("expected \"perspective\" or \"orthographic\", got \"" + p + "\"");
    c.orthographic = p == "orthographic";
  }
  if (auto n = obj.get("height")) {
    if (!c.orthographic) n->fail("only for \"projection\": \"orthographic\"");
    c.ortho_height = n->number();
    if (!(c.ortho_height > 0)) n->fail("must be > 0, got " + scene_values::format(c.ortho_height));
  }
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


}  // namespace valgus::scene_parts
