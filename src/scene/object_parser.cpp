// The scene file's "objects": placement, shading, material, and the mesh,
// either a file (loaded once however many objects use it) or inline.
#include "geometry/transform.h"
#include "scene/limits.h"
#include "scene/scene_meshes.h"
#include "scene/scene_parts.h"
#include "scene/scene_values.h"

#include <valgus/error.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <utility>

namespace valgus::scene_parts {
namespace {

namespace fs = std::filesystem;

glm::vec3 parse_scale(const json::Node& node) {
  glm::vec3 s;
  if (node.json().is_number()) {
    s = glm::vec3(node.number());
  } else {
    s = node.vec3("[sx, sy, sz]");
  }
  // A zero factor flattens the object and leaves its normals undefined.
  // (Negative factors mirror it: see scene_mesh.)
  for (int i = 0; i < 3; ++i) {
    if (s[i] == 0) node.fail("scale factors must not be 0");
  }
  return s;
}

glm::uvec3 parse_triangle(const json::Node& node, std::size_t vertex_count) {
  const std::vector<json::Node> e = node.elements();
  if (e.size() != 3) node.fail("expected 3 vertex indices [i, j, k], got " + std::to_string(e.size()) + " values");
  glm::uvec3 t;
  for (int k = 0; k < 3; ++k) {
    const std::int64_t i = e[k].integer();
    if (i < 0 || static_cast<std::uint64_t>(i) >= vertex_count) {
      e[k].fail("vertex index " + std::to_string(i) + " out of range (" + std::to_string(vertex_count) +
                " positions)");
    }
    t[k] = static_cast<std::uint32_t>(i);
  }
  return t;
}

// {"positions": [[x,y,z],...], "triangles": [[i,j,k],...], "normals": [...]}
MeshFile parse_inline_mesh(const json::Node& node) {
  const json::Object obj(node, {"positions", "triangles", "normals"});
  MeshFile file;
  Mesh& mesh = file.mesh;
  for (const json::Node& p : obj.required("positions").elements()) mesh.positions.push_back(p.vec3());
  const json::Node triangles = obj.required("triangles");
  for (const json::Node& t : triangles.elements()) mesh.triangles.push_back(parse_triangle(t, mesh.positions.size()));
  if (mesh.triangles.empty()) triangles.fail("a mesh needs at least one triangle");
  if (auto n = obj.get("normals")) {
    const std::vector<json::Node> normals = n->elements();
    if (normals.size() != mesh.positions.size()) {
      n->fail(std::to_string(normals.size()) + " normals for " + std::to_string(mesh.positions.size()) +
              " positions (one per position)");
    }
    for (const json::Node& v : normals) mesh.normals.push_back(scene_values::direction(v));
  }
  return file;
}

class ObjectParser {
 public:
  ObjectParser(const ObjectDefaults& defaults, const std::map<std::string, std::uint32_t>& materials,
               const fs::path& base_dir, const LoadOptions& options, Scene& scene)
      : defaults_(defaults), materials_(materials), base_dir_(base_dir), options_(options), scene_(scene) {}

  void parse(const json::Node& node) {
    const json::Object obj(node, {"mesh", "material", "shading", "normals", "crease", "translate", "rotate", "scale",
                                  "outline", "file_lights"});
    Object object;
    object.shading = defaults_.shading;
    NormalRecipe weighting{defaults_.normals, defaults_.crease_deg};
    if (auto n = obj.get("shading")) object.shading = scene_values::shading_mode(*n);
    if (auto n = obj.get("normals")) weighting.weighting = scene_values::normal_weighting(*n);
    if (auto n = obj.get("crease")) {
      weighting.crease_deg = n->number();
      if (!(weighting.crease_deg >= 0 && weighting.crease_deg <= 180))
        n->fail("must be an angle from 0 to 180 degrees, got " + std::to_string(weighting.crease_deg));
    }
    glm::vec3 translate(0), rotate(0), scale(1);
    if (auto n = obj.get("translate")) translate = n->vec3();
    if (auto n = obj.get("rotate")) rotate = n->vec3("[rx, ry, rz] in degrees");
    if (auto n = obj.get("scale")) scale = parse_scale(*n);
    if (auto n = obj.get("outline")) object.outline = parse_outline(*n);
    object.model = object_matrix(translate, rotate, scale);
    const bool mirrored = scale.x * scale.y * scale.z < 0;  // det(M): rotations keep it

    std::optional<std::uint32_t> material;
    if (auto n = obj.get("material")) material = find_material(*n);

    const json::Node mesh = obj.required("mesh");
    if (mesh.is_string()) {
      object.mesh = file_mesh(mesh, weighting, material.has_value(), mirrored);
      bool lights = true;
      if (auto n = obj.get("file_lights")) lights = n->boolean();
      if (lights) add_file_lights(mesh, object.model);
      const Mesh& m = scene_.meshes[object.mesh];
      // With per-triangle materials the object's own index is unused; keep
      // it valid without adding a default material nobody needs.
      object.material = material ? *material : m.triangle_material.empty() ? default_material()
                                                                           : m.triangle_material[0];
    } else if (mesh.is_object()) {
      scene_.meshes.push_back(scene_mesh(parse_inline_mesh(mesh), weighting, nullptr, mirrored));
      object.mesh = static_cast<std::uint32_t>(scene_.meshes.size() - 1);
      object.material = material ? *material : default_material();
    } else {
      mesh.fail("expected a mesh file name or an inline mesh object, got " + json::describe_type(mesh.json()));
    }
    scene_.objects.push_back(object);
  }

  std::uint32_t find_material(const json::Node& node) const {
    const std::string name = node.string();
    const auto it = materials_.find(name);
    if (it != materials_.end()) return it->second;
    std::string defined;
    for (const auto& [n, index] : materials_) defined += (defined.empty() ? "" : ", ") + n;
    node.fail("unknown material \"" + name + "\" (" +
              (defined.empty() ? std::string("the scene defines no materials") : "defined: " + defined) + ")");
  }

  std::uint32_t default_material() {
    if (!default_material_) default_material_ = add_default_material(scene_);
    return *default_material_;
  }

  // The lights of the object's file (glTF KHR_lights_punctual), placed by
  // the object's matrix as its mesh is: positions by M, directions by M's
  // 3 x 3 part (renormalised), a range by the cube root of |det M| (exact
  // for a uniform scale). Each object naming the file brings its own copy.
  void add_file_lights(const json::Node& node, const glm::mat4& model) {
    const auto found = file_lights_.find(file_key(base_dir_ / node.string()));
    if (found == file_lights_.end()) return;
    const glm::mat3 linear(model);
    const float range_scale = std::cbrt(std::abs(glm::determinant(linear)));
    for (Light light : found->second) {
      if (scene_.lights.size() >= limits::kMaxLights)
        node.fail("its lights make more than the limit of " + std::to_string(limits::kMaxLights) + " lights");
      light.position = glm::vec3(model * glm::vec4(light.position, 1.0f));
      const glm::vec3 d = linear * light.direction;
      if (glm::length(d) > 0) light.direction = glm::normalize(d);
      light.range *= range_scale;
      scene_.lights.push_back(light);
    }
  }

  // Counts, before parsing, how many objects name each mesh file, so that
  // the last one to build a mesh from a file can take its arrays instead of
  // copying them: a big mesh is then held once, not twice, while loading.
  void count_file_uses(const std::vector<json::Node>& objects) {
    for (const json::Node& node : objects) {
      if (!node.is_object()) continue;
      const std::optional<json::Node> mesh = node.member("mesh");
      if (mesh && mesh->is_string()) ++uses_left_[file_key(base_dir_ / mesh->string())];
    }
  }

 private:
  struct LoadedFile {
    MeshFile data;
    std::optional<std::uint32_t> first_material;  // once its materials joined the scene
  };

  static std::string file_key(const fs::path& path) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(path, ec);
    if (ec) canonical = path.lexically_normal();
    return canonical.string();
  }

  std::uint32_t file_mesh(const json::Node& node, const NormalRecipe& weighting, bool object_has_material,
                          bool mirrored) {
    const fs::path path = base_dir_ / node.string();
    const std::string key = file_key(path);
    const bool last_use = --uses_left_[key] <= 0;

    auto it = files_.find(key);
    if (it == files_.end()) {
      try {
        it = files_.emplace(key, LoadedFile{read_mesh_file(path.string(), options_), std::nullopt}).first;
      } catch (const Error& e) {
        node.fail(e.what());
      }
      if (!it->second.data.lights.empty()) file_lights_.emplace(key, it->second.data.lights);
    }
    LoadedFile& file = it->second;
    const bool file_materials = !object_has_material && !file.data.mesh.triangle_material.empty();
    // Objects share a mesh when they would build the same one.
    const NormalRecipe normals = file.data.mesh.normals.empty() ? weighting : NormalRecipe{};
    const auto mesh_key = std::make_tuple(key, normals, file_materials, mirrored);
    if (auto found = meshes_.find(mesh_key); found != meshes_.end()) return found->second;

    MaterialPlacement placement;
    if (file_materials) {
      if (!file.first_material) {
        file.first_material = static_cast<std::uint32_t>(scene_.materials.size());
        scene_.materials.insert(scene_.materials.end(), file.data.materials.begin(), file.data.materials.end());
        // The file's textures join the scene; its materials point at them.
        const std::vector<MaterialTextures> refs = join_file_textures(scene_, file.data);
        for (std::size_t m = 0; m < refs.size(); ++m) scene_.materials[*file.first_material + m].textures = refs[m];
      }
      placement.first = *file.first_material;
      const auto& tm = file.data.mesh.triangle_material;
      if (std::find(tm.begin(), tm.end(), kNoFileMaterial) != tm.end()) placement.fallback = default_material();
    }
    const MaterialPlacement* places = file_materials ? &placement : nullptr;
    scene_.meshes.push_back(last_use ? scene_mesh(std::move(file.data), weighting, places, mirrored)
                                     : scene_mesh(file.data, weighting, places, mirrored));
    if (last_use) files_.erase(it);
    const auto index = static_cast<std::uint32_t>(scene_.meshes.size() - 1);
    meshes_.emplace(mesh_key, index);
    return index;
  }

  const ObjectDefaults& defaults_;
  const std::map<std::string, std::uint32_t>& materials_;
  const fs::path& base_dir_;
  const LoadOptions& options_;
  Scene& scene_;
  std::optional<std::uint32_t> default_material_;
  std::map<std::string, LoadedFile> files_;
  std::map<std::string, int> uses_left_;
  std::map<std::string, std::vector<Light>> file_lights_;  // kept after the file's arrays are moved out
  std::map<std::tuple<std::string, NormalRecipe, bool, bool>, std::uint32_t> meshes_;
};

}  // namespace

void parse_objects(const json::Node& objects, const ObjectDefaults& defaults,
                   const std::map<std::string, std::uint32_t>& materials, const fs::path& base_dir,
                   const LoadOptions& options, Scene& scene) {
  ObjectParser parser(defaults, materials, base_dir, options, scene);
  const std::vector<json::Node> elements = objects.elements();
  parser.count_file_uses(elements);
  for (const json::Node& node : elements) parser.parse(node);
}

}  // namespace valgus::scene_parts
