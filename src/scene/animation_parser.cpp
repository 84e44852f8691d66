// The scene file's "animation" object: a turntable or a list of camera keys
// (docs/scene-format.md, "animation").
#include "scene/scene_parts.h"
#include "scene/scene_values.h"

#include <limits>
#include <string>

namespace valgus::scene_parts {
namespace {

CameraAnimation parse_turntable(const json::Node& node, const Camera& camera) {
  const json::Object obj(node, {"axis", "degrees_per_frame", "center"});
  CameraAnimation a;
  a.kind = CameraAnimation::Kind::turntable;
  a.center = camera.target;
  if (auto n = obj.get("axis")) a.axis = scene_values::direction(*n);
  if (auto n = obj.get("center")) a.center = n->vec3();
  a.degrees_per_frame = obj.required("degrees_per_frame").number();
  return a;
}

CameraAnimation parse_keys(const json::Node& node, const Camera& camera) {
  CameraAnimation a;
  a.kind = CameraAnimation::Kind::keys;
  for (const json::Node& key : node.elements()) {
    const json::Object obj(key, {"frame", "eye", "target", "up", "fov_y"});
    const json::Node frame = obj.required("frame");
    const std::int64_t f = frame.integer();
    if (f < 0 || f > std::numeric_limits<int>::max()) frame.fail("must be an integer >= 0, got " + std::to_string(f));
    if (!a.keys.empty() && f <= a.keys.back().frame) {
      frame.fail("frames must increase from key to key: " + std::to_string(f) + " after " +
                 std::to_string(a.keys.back().frame));
    }
    a.keys.push_back({static_cast<int>(f), parse_camera(key, camera, true)});
  }
  if (a.keys.empty()) node.fail("needs at least one camera key");
  return a;
}

}  // namespace

CameraAnimation parse_animation(const json::Node& node, const Camera& camera) {
  const json::Object obj(node, {"turntable", "camera_keys"});
  const std::optional<json::Node> turntable = obj.get("turntable"), keys = obj.get("camera_keys");
  if (turntable && keys) node.fail("give either \"turntable\" or \"camera_keys\", not both");
  if (turntable) return parse_turntable(*turntable, camera);
  if (keys) return parse_keys(*keys, camera);
  node.fail("expected \"turntable\" or \"camera_keys\"");
}

}  // namespace valgus::scene_parts
