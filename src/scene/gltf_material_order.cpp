// assimp 5.2's glTF 2.0 importer numbers materials in the order it first
// meets them, not in the file's order: it reads the default scene's nodes
// in the order the scene lists them, each node's children before its own
// mesh, each mesh once, its primitives in order, and appends a material
// when a primitive first names it. Checked against assimp's own numbering
// for every Khronos sample in ../shared/data/meshes/gltf (docs/shading.md).
#include "scene/gltf_check.h"

#include <set>

namespace valgus {
namespace {

class MaterialOrder {
 public:
  explicit MaterialOrder(const json::Node& root) : root_(root) {}

  std::vector<std::uint32_t> run() {
    const auto scenes = array(root_, "scenes");
    std::int64_t scene = 0;
    if (auto s = root_.member("scene")) scene = s->integer();
    if (scene >= 0 && std::size_t(scene) < scenes.size() && scenes[std::size_t(scene)].is_object())
      for (const json::Node& n : array(scenes[std::size_t(scene)], "nodes")) node(n.integer());
    return order_;
  }

 private:
  static std::vector<json::Node> array(const json::Node& parent, const char* key) {
    if (!parent.is_object()) return {};
    auto n = parent.member(key);
    return n && n->json().is_array() ? n->elements() : std::vector<json::Node>{};
  }

  void node(std::int64_t i) {
    const auto nodes = array(root_, "nodes");
    if (i < 0 || std::size_t(i) >= nodes.size() || !nodes_.insert(i).second) return;
    const json::Node& n = nodes[std::size_t(i)];
    for (const json::Node& c : array(n, "children")) node(c.integer());
    if (auto m = n.is_object() ? n.member("mesh") : std::nullopt) mesh(m->integer());
  }

  void mesh(std::int64_t i) {
    const auto meshes = array(root_, "meshes");
    if (i < 0 || std::size_t(i) >= meshes.size() || !meshes_.insert(i).second) return;
    for (const json::Node& p : array(meshes[std::size_t(i)], "primitives")) {
      auto m = p.is_object() ? p.member("material") : std::nullopt;
      if (!m) continue;
      const auto k = static_cast<std::uint32_t>(m->integer());
      if (seen_.insert(k).second) order_.push_back(k);
    }
  }

  const json::Node& root_;
  std::set<std::int64_t> nodes_, meshes_;
  std::set<std::uint32_t> seen_;
  std::vector<std::uint32_t> order_;
};

}  // namespace

std::vector<std::uint32_t> assimp_material_order(const json::Node& root) { return MaterialOrder(root).run(); }

}  // namespace valgus
