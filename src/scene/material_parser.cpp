// One entry of the scene file's "materials" object.
#include "scene/scene_parts.h"
#include "scene/scene_values.h"

namespace valgus::scene_parts {

using scene_values::color;

Material parse_material(const json::Node& node, const std::string& name, const std::filesystem::path& base_dir) {
  const json::Object obj(node, {"model", "ambient", "diffuse", "specular", "shininess", "emission",
                                "double_sided", "mirror", "transmission", "ior", "toon", "gooch", "map", "art"});
  Material m;
  m.name = name;
  if (auto n = obj.get("model"); n && !parse_npr_model(*n, m.npr)) {
    const std::string s = n->string();
    if (s != "phong" && s != "blinn-phong")
      n->fail("unknown reflection model \"" + s + "\" (expected one of: phong, blinn-phong, toon, gooch, map)");
    m.model = scene_values::reflection_model(*n);
  }
  parse_npr_keys(obj, base_dir, m.npr);
  if (auto n = obj.get("ambient")) m.ambient = color(*n);
  if (auto n = obj.get("diffuse")) m.diffuse = color(*n);
  if (auto n = obj.get("specular")) m.specular = color(*n);
  if (auto n = obj.get("shininess")) m.shininess = scene_values::non_negative(*n);
  if (auto n = obj.get("emission")) m.emission = color(*n);
  if (auto n = obj.get("double_sided")) m.double_sided = n->boolean();
  if (auto n = obj.get("mirror")) m.mirror = color(*n);
  if (auto n = obj.get("transmission")) m.transmission = scene_values::in_range(*n, 0, 1, false);
  if (auto n = obj.get("ior")) {
    m.ior = n->number();
    if (!(m.ior > 0)) n->fail("index of refraction must be > 0, got " + scene_values::format(m.ior));
  }
  return m;
}

}  // namespace valgus::scene_parts
