#pragma once
// The pieces of parse_scene, one file each.
#include "scene/json_node.h"
#include "scene/texture_files.h"

#include <valgus/scene.h>
#include <valgus/scene_io.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <vector>
#include <string>

namespace valgus::scene_parts {

// The "camera" object, or one of the animation's camera keys (which also
// take "frame"); keys absent from the file keep their value in `base`.
Camera parse_camera(const json::Node& node, const Camera& base, bool animation_key = false);
// The "animation" object; `camera` is the scene's (the keys' defaults).
CameraAnimation parse_animation(const json::Node& node, const Camera& camera);

Light parse_light(const json::Node& node);

// Material values that name a texture file (material_texture_parser.cpp).
class MaterialTextureReader {
 public:
  // origin: the scene file (textures are found from its folder); textures:
  // the scene's, which read() appends to.
  MaterialTextureReader(const std::string& origin, const LoadOptions& options, std::vector<Texture>& textures);
  // `value` is a constant (returned as it is) or {"texture": file, "factor":
  // constant, "texcoord", "wrap", "filter"}: the texture then fills `slot`
  // of m.textures and the "factor" member, if given, is returned.
  std::optional<json::Node> read(const json::Node& value, TextureSlot slot, Material& m);

 private:
  const std::string& origin_;
  const LoadOptions& options_;
  std::vector<Texture>& textures_;
  std::map<std::pair<std::string, TextureEncoding>, std::int32_t> cache_;
  TextureBudget budget_;  // the scene file's textures together, within --max-memory
};

Material parse_material(const json::Node& node, const std::string& name, const std::filesystem::path& base_dir,
                        MaterialTextureReader& textures);

// npr_parser.cpp: "model" values toon, gooch, map (false for any other);
// the material keys "toon", "gooch", "map", "art"; an object's "outline".
bool parse_npr_model(const json::Node& node, NprStyle& style);
void parse_npr_keys(const json::Node& material, const std::filesystem::path& base_dir, NprStyle& style);
OutlineStyle parse_outline(const json::Node& node);

struct ObjectDefaults {
  ShadingMode shading = ShadingMode::gouraud;
  NormalWeighting normals = NormalWeighting::unit;
  double crease_deg = LoadOptions::kDefaultCreaseDeg;  // --crease
};

// Appends the "objects" array to `scene` (meshes, and materials that come
// from mesh files); `materials` maps the scene file's material names to
// indices in scene.materials; mesh paths are relative to `base_dir`.
void parse_objects(const json::Node& objects, const ObjectDefaults& defaults,
                   const std::map<std::string, std::uint32_t>& materials,
                   const std::filesystem::path& base_dir, const LoadOptions& options, Scene& scene);

}  // namespace valgus::scene_parts
