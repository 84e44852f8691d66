// One entry of the scene file's "lights" array.
#include "scene/scene_parts.h"
#include "scene/scene_values.h"

namespace valgus::scene_parts {

using scene_values::color;
using scene_values::direction;

namespace {

void parse_shadow(const json::Object& obj, Light& light) {
  if (auto n = obj.get("shadows")) light.shadows = n->boolean();
}

}  // namespace

Light parse_light(const json::Node& node) {
  const std::optional<json::Node> type = node.member("type");
  if (!type) node.fail("missing required key \"type\"");
  Light light;
  const std::string name = type->string();
  // Each type accepts only the keys it uses: a cutoff on a point light is a
  // mistake worth reporting, not a value to ignore.
  if (name == "directional") {
    light.type = LightType::directional;
    const json::Object obj(node, {"type", "direction", "color", "shadows", "angle"}, "for a directional light");
    light.direction = direction(obj.required("direction"));
    if (auto n = obj.get("color")) light.color = color(*n);
    parse_shadow(obj, light);
    if (auto n = obj.get("angle")) light.angle_deg = scene_values::in_range(*n, 0, 90, false);
    return light;
  }
  if (name != "point" && name != "spot") {
    type->fail("unknown light type \"" + name + "\" (expected one of: directional, point, spot)");
  }
  const bool spot = name == "spot";
  light.type = spot ? LightType::spot : LightType::point;
  // "falloff": "gltf" swaps the lecture's attenuation and exponent for
  // KHR_lights_punctual's range and inner cone (docs/shading.md, "Lights").
  bool gltf = false;
  if (auto f = node.is_object() ? node.member("falloff") : std::nullopt) {
    const std::string v = f->string();
    if (v != "lecture" && v != "gltf") f->fail("unknown falloff \"" + v + "\" (expected one of: lecture, gltf)");
    gltf = v == "gltf";
  }
  light.falloff = gltf ? LightFalloff::gltf : LightFalloff::lecture;
  const json::Object obj =
      gltf ? (spot ? json::Object(node, {"type", "falloff", "position", "direction", "color", "range", "inner_cone",
                                         "cutoff", "shadows", "radius"}, "for a spot light with gltf falloff")
                   : json::Object(node, {"type", "falloff", "position", "color", "range", "shadows", "radius"},
                                  "for a point light with gltf falloff"))
           : (spot ? json::Object(node, {"type", "falloff", "position", "direction", "color", "attenuation",
                                         "exponent", "cutoff", "shadows", "radius"}, "for a spot light")
                   : json::Object(node, {"type", "falloff", "position", "color", "attenuation", "shadows", "radius"},
                                  "for a point light"));
  light.position = obj.required("position").vec3();
  if (auto n = obj.get("color")) light.color = color(*n);
  if (auto n = obj.get("range")) light.range = scene_values::non_negative(*n);
  if (auto n = obj.get("attenuation")) {
    const glm::vec3 c = n->vec3("[c0, c1, c2]");
    const std::vector<json::Node> e = n->elements();
    for (int i = 0; i < 3; ++i) scene_values::non_negative(e[i]);
    // All zero would divide by zero in 1 / (c0 + c1 d + c2 d^2).
    if (c == glm::vec3(0)) n->fail("at least one attenuation coefficient must be > 0");
    light.attenuation = c;
  }
  parse_shadow(obj, light);
  if (auto n = obj.get("radius")) light.radius = scene_values::non_negative(*n);
  if (spot) {
    light.direction = direction(obj.required("direction"));
    if (auto n = obj.get("exponent")) light.exponent = scene_values::non_negative(*n);
    if (auto n = obj.get("cutoff")) light.cutoff_deg = scene_values::in_range(*n, 0, 90, false);
    if (auto n = obj.get("inner_cone")) {
      light.inner_cone_deg = scene_values::in_range(*n, 0, 90, false);
      if (light.inner_cone_deg >= light.cutoff_deg) {
        n->fail("inner_cone must be less than cutoff (the outer cone), got " + scene_values::format(light.inner_cone_deg) +
                " >= " + scene_values::format(light.cutoff_deg));
      }
    }
  }
  return light;
}

}  // namespace valgus::scene_parts
