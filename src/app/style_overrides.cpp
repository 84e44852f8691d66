#include "app/style_overrides.h"

#include "shading/toon.h"

#include <cmath>
#include <sstream>
#include <vector>

namespace valgus::app {
namespace {

// "a,b,c" split at commas.
std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field);
  return out;
}

glm::vec3 colour(const std::string& text) {
  const std::vector<std::string> fields = split(text);
  glm::vec3 c;
  bool ok = fields.size() == 3;
  for (std::size_t k = 0; ok && k < 3; ++k) {
    char* end = nullptr;
    c[int(k)] = std::strtof(fields[k].c_str(), &end);
    ok = !fields[k].empty() && *end == '\0' && c[int(k)] >= 0 && c[int(k)] <= 1;
  }
  if (!ok) throw CLI::ValidationError("--outline-color", "'" + text + "' is not R,G,B with each in [0, 1] (linear)");
  return c;
}

}  // namespace

void StyleOverrides::add_options(CLI::App& cmd) {
  const std::string group = "Styles (docs/npr.md)";
  cmd.add_option("--model", model, "every material's model: toon, gooch or map (default: the scene's)")
      ->check(CLI::IsMember({"toon", "gooch", "map"}))
      ->group(group);
  cmd.add_option("--toon-bands", toon_bands, "with --model toon: N grey bands (default: 2)")
      ->check(CLI::Range(1, 256))
      ->group(group);
  cmd.add_option("--art", art, "every material drawn as hatching (tonal art maps) or halftone (default: the scene's)")
      ->check(CLI::IsMember({"hatching", "halftone"}))
      ->group(group);
  cmd.add_flag("--outline", outline, "outline every object (silhouettes, creases, boundaries); any --outline-* implies it")
      ->group(group);
  cmd.add_option("--outline-width", outline_width, "line width in pixels (default 1.5)")
      ->check(CLI::Range(0.01, 64.0))
      ->group(group);
  cmd.add_option("--outline-color", outline_color, "line colour R,G,B, linear, each 0..1 (default 0,0,0)")->group(group);
  cmd.add_option("--outline-edges", outline_edges,
                 "which edges, comma-separated: silhouette, crease, boundary (default: all three)")
      ->group(group);
  cmd.add_option("--outline-crease-angle", outline_crease_angle,
                 "a crease where the face normals differ by more than this many degrees (default 30)")
      ->check(CLI::Range(0.0, 180.0))
      ->group(group);
  cmd.add_option("--outline-hidden", outline_hidden, "hidden lines: none (default) or dashed")
      ->check(CLI::IsMember({"none", "dashed"}))
      ->group(group);
  cmd.add_option("--outline-method", outline_method,
                 "mesh (default: the mesh's edges, hidden lines possible) or screen (depth, normal and object-id "
                 "discontinuities, faster)")
      ->check(CLI::IsMember({"mesh", "screen"}))
      ->group(group);
}

void StyleOverrides::apply(Scene& scene) const {
  if (toon_bands > 0 && model != "toon") throw CLI::ValidationError("--toon-bands", "needs --model toon");
  for (Material& m : scene.materials) {
    if (!model.empty()) {
      m.npr.model = model == "toon" ? NprModel::toon : model == "gooch" ? NprModel::gooch : NprModel::map;
      // The NPR models read the Phong terms; a glTF material's colour is its base colour.
      if (m.model == ReflectionModel::gltf_pbr) m.diffuse = m.base_color;
    }
    if (toon_bands > 0) m.npr.toon.ramp = shading::toon_bands(toon_bands);
    if (!art.empty()) m.npr.art.style = art == "hatching" ? ArtStyle::hatching : ArtStyle::halftone;
  }
  const bool any_outline = outline || outline_width > 0 || !outline_color.empty() || !outline_edges.empty() ||
                           !outline_hidden.empty() || !outline_method.empty() || outline_crease_angle >= 0;
  if (!any_outline) return;
  OutlineStyle style;
  style.enabled = true;
  if (outline_width > 0) style.width_px = outline_width;
  if (!outline_color.empty()) style.color = colour(outline_color);
  if (!outline_edges.empty()) {
    style.silhouette = style.crease = style.boundary = false;
    for (const std::string& e : split(outline_edges)) {
      if (e == "silhouette") style.silhouette = true;
      else if (e == "crease") style.crease = true;
      else if (e == "boundary") style.boundary = true;
      else
        throw CLI::ValidationError("--outline-edges", "unknown edge kind '" + e +
                                                          "' (allowed: silhouette, crease, boundary, comma-separated)");
    }
  }
  if (outline_crease_angle >= 0) style.crease_angle_deg = outline_crease_angle;
  style.hidden_dashed = outline_hidden == "dashed";
  if (outline_method == "screen") {
    if (style.hidden_dashed) throw CLI::ValidationError("--outline-hidden", "dashed needs --outline-method mesh");
    style.method = OutlineMethod::screen;
  }
  for (Object& o : scene.objects) {
    o.outline = style;
    Mesh& mesh = scene.meshes[o.mesh];
    if (style.method == OutlineMethod::mesh && mesh.edges.empty()) compute_edge_adjacency(mesh);  // once, not per frame
  }
}

}  // namespace valgus::app
