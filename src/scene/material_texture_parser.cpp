// Scene-file materials whose colours and factors name a texture file
// (docs/scene-format.md, "Textures"): {"texture": "wood.png", "factor": ...,
// "texcoord": 0 | 1, "wrap": ..., "filter": ...}. The file is found
// relative to the scene file under the file-access policy of model files
// (scene/file_access.h) and decoded once per (file, encoding, sampler).
#include "scene/file_access.h"
#include "scene/scene_parts.h"

namespace valgus::scene_parts {
namespace {

// What the slot's texels mean: colours are sRGB-encoded, data linear.
TextureEncoding encoding_of(TextureSlot slot) {
  return slot == TextureSlot::base_color || slot == TextureSlot::emissive || slot == TextureSlot::specular
             ? TextureEncoding::srgb
             : TextureEncoding::linear;
}

TextureWrap wrap_of(const json::Node& n) {
  const std::string s = n.string();
  if (s == "repeat") return TextureWrap::repeat;
  if (s == "clamp") return TextureWrap::clamp_to_edge;
  if (s == "mirror") return TextureWrap::mirrored_repeat;
  n.fail("unknown wrap \"" + s + "\" (expected one of: repeat, clamp, mirror)");
}

Sampler sampler_of(const json::Object& obj) {
  Sampler s;  // glTF's default: repeat, linear magnification, trilinear minification
  if (auto n = obj.get("wrap")) s.wrap_s = s.wrap_t = wrap_of(*n);
  if (auto n = obj.get("filter")) {
    const std::string f = n->string();
    if (f == "nearest") {
      s.mag = MagFilter::nearest, s.min = MinFilter::nearest;
    } else if (f != "linear") {
      n->fail("unknown filter \"" + f + "\" (expected one of: linear, nearest)");
    }
  }
  return s;
}

}  // namespace

MaterialTextureReader::MaterialTextureReader(const std::string& origin, const LoadOptions& options,
                                             std::vector<Texture>& textures)
    : origin_(origin), options_(options), textures_(textures), budget_(options, 0) {}

std::optional<json::Node> MaterialTextureReader::read(const json::Node& value, TextureSlot slot, Material& m) {
  if (!value.is_object()) return value;
  const json::Object obj(value, {"texture", "factor", "texcoord", "wrap", "filter"});
  const json::Node file = obj.required("texture");
  TextureRef ref;
  if (auto n = obj.get("texcoord")) {
    const std::int64_t set = n->integer();
    if (set != 0 && set != 1) n->fail("must be 0 or 1 (TEXCOORD_0 or _1), got " + std::to_string(set));
    ref.texcoord = static_cast<std::uint32_t>(set);
  }
  const Sampler sampler = sampler_of(obj);
  const std::string name = file.string();
  const std::string where = origin_ + ": " + file.path() + ": ";
  const std::string path = resolve_reference(origin_, name, where.substr(0, where.size() - 2), options_);
  const std::string key = path + "|" + std::to_string(int(sampler.wrap_s)) + "|" + std::to_string(int(sampler.min));
  const auto encoding = encoding_of(slot);
  ref.index = static_cast<std::int32_t>(textures_.size());
  if (auto it = cache_.find({key, encoding}); it != cache_.end()) {
    ref.index = it->second;
  } else {
    textures_.push_back(load_texture(path, nullptr, encoding, sampler, where, budget_));
    cache_.emplace(std::make_pair(key, encoding), ref.index);
  }
  m.textures[slot] = ref;
  return obj.get("factor");
}

}  // namespace valgus::scene_parts
