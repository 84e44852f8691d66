// read_gltf_textures: glTF 2.0 section 5.19-5.29 (material, textureInfo,
// texture, sampler, image) and KHR_texture_transform. Each texture is
// decoded once per encoding it is used with: base colour and emissive are
// sRGB, the others linear data.
#include "scene/gltf_textures.h"

#include "scene/file_access.h"
#include "scene/texture_files.h"

#include <valgus/error.h>

namespace valgus {
namespace {

TextureWrap wrap_of(const json::Node& n) {
  switch (n.integer()) {
    case 10497: return TextureWrap::repeat;
    case 33071: return TextureWrap::clamp_to_edge;
    case 33648: return TextureWrap::mirrored_repeat;
    default: n.fail("unknown wrap mode " + n.json().dump() + " (10497, 33071 or 33648)");
  }
}

class Reader {
 public:
  Reader(const std::string& path, const GltfData& data, const LoadOptions& options)
      : path_(path), data_(data), root_(data.doc, "", path), budget_(options, data.geometry_bytes) {}

  GltfTextures run() {
    GltfTextures out;
    for (const json::Node& m : array(root_, "materials")) out.materials.push_back(material(m));
    out.textures = table_.take();
    return out;
  }

 private:
  static std::vector<json::Node> array(const json::Node& parent, const char* key) {
    auto n = parent.member(key);
    return n ? n->elements() : std::vector<json::Node>{};
  }

  MaterialTextures material(const json::Node& m) {
    MaterialTextures out;
    std::string name;
    if (auto n = m.member("name")) name = n->string();
    const auto ref = [&](const json::Node& parent, const char* key, TextureSlot slot, TextureEncoding encoding,
                         const char* scale_key) {
      if (auto info = parent.member(key)) out[slot] = texture_info(*info, encoding, scale_key, name);
    };
    if (auto pbr = m.member("pbrMetallicRoughness")) {
      ref(*pbr, "baseColorTexture", TextureSlot::base_color, TextureEncoding::srgb, nullptr);
      ref(*pbr, "metallicRoughnessTexture", TextureSlot::metallic_roughness, TextureEncoding::linear, nullptr);
    }
    ref(m, "normalTexture", TextureSlot::normal, TextureEncoding::linear, "scale");
    ref(m, "occlusionTexture", TextureSlot::occlusion, TextureEncoding::linear, "strength");
    ref(m, "emissiveTexture", TextureSlot::emissive, TextureEncoding::srgb, nullptr);
    return out;
  }

  static std::uint32_t texcoord_of(const json::Node& n) {
    const std::int64_t set = n.integer();
    if (set != 0 && set != 1) n.fail("TEXCOORD_" + std::to_string(set) + " is not supported (only sets 0 and 1)");
    return static_cast<std::uint32_t>(set);
  }

  TextureRef texture_info(const json::Node& info, TextureEncoding encoding, const char* scale_key,
                          const std::string& material_name) {
    TextureRef ref;
    const auto index = info.member("index");
    if (!index) info.fail("missing index");
    if (auto t = info.member("texCoord")) ref.texcoord = texcoord_of(*t);
    if (scale_key) {
      if (auto s = info.member(scale_key)) ref.scale = s->number();
    }
    if (auto ext = info.member("extensions")) {
      if (auto tt = ext->member("KHR_texture_transform")) {
        if (auto o = tt->member("offset")) ref.transform.offset = vec2(*o);
        if (auto r = tt->member("rotation")) ref.transform.rotation = r->number();
        if (auto s = tt->member("scale")) ref.transform.scale = vec2(*s);
        if (auto t = tt->member("texCoord")) ref.texcoord = texcoord_of(*t);  // overrides textureInfo's
      }
    }
    const std::vector<json::Node> textures = array(root_, "textures");
    const std::int64_t i = index->integer();
    if (i < 0 || static_cast<std::size_t>(i) >= textures.size()) {
      index->fail("no textures[" + std::to_string(i) + "] (there are " + std::to_string(textures.size()) + ")");
    }
    const std::string where = path_ + ": material \"" + material_name + "\": " + info.path() + ": ";
    ref.index = table_.index(static_cast<std::size_t>(i), encoding,
                             [&] { return texture(textures[static_cast<std::size_t>(i)], encoding, where); });
    return ref;
  }

  static glm::vec2 vec2(const json::Node& n) {
    const std::vector<json::Node> e = n.elements();
    if (e.size() != 2) n.fail("expected 2 numbers");
    return {e[0].number(), e[1].number()};
  }

  Sampler sampler(const json::Node& texture) const {
    Sampler s;
    const auto index = texture.member("sampler");
    if (!index) return s;
    const std::vector<json::Node> samplers = array(root_, "samplers");
    const std::int64_t i = index->integer();
    if (i < 0 || static_cast<std::size_t>(i) >= samplers.size()) index->fail("no samplers[" + std::to_string(i) + "]");
    const json::Node& n = samplers[static_cast<std::size_t>(i)];
    if (auto mag = n.member("magFilter")) {
      const std::int64_t v = mag->integer();
      if (v != 9728 && v != 9729) mag->fail("unknown magFilter " + mag->json().dump() + " (9728 or 9729)");
      s.mag = static_cast<MagFilter>(v);
    }
    if (auto min = n.member("minFilter")) {
      const std::int64_t v = min->integer();
      if (v != 9728 && v != 9729 && (v < 9984 || v > 9987)) {
        min->fail("unknown minFilter " + min->json().dump() + " (9728, 9729 or 9984 to 9987)");
      }
      s.min = static_cast<MinFilter>(v);
    }
    if (auto w = n.member("wrapS")) s.wrap_s = wrap_of(*w);
    if (auto w = n.member("wrapT")) s.wrap_t = wrap_of(*w);
    return s;
  }

  Texture texture(const json::Node& t, TextureEncoding encoding, const std::string& where) {
    const auto source = t.member("source");
    if (!source) {
      const auto ext = t.member("extensions");
      if (ext && ext->member("KHR_texture_basisu")) {
        t.fail("KHR_texture_basisu (KTX2/Basis textures) is not supported and there is no PNG/JPEG source");
      }
      t.fail("has no source image");
    }
    const std::vector<json::Node> images = array(root_, "images");
    const std::int64_t i = source->integer();
    if (i < 0 || static_cast<std::size_t>(i) >= images.size()) source->fail("no images[" + std::to_string(i) + "]");
    const json::Node& image = images[static_cast<std::size_t>(i)];
    const Sampler s = sampler(t);
    if (auto uri = image.member("uri")) {
      const std::string u = uri->string();
      if (u.rfind("data:", 0) == 0) {
        const std::string bytes = data_uri_bytes(*uri);
        return load_texture(image.path() + " (data URI)", &bytes, encoding, s, where, budget_);
      }
      // check_gltf refused the same already; the file read is the one the
      // policy resolved, not a second join of the uri.
      const std::string file = resolve_reference(path_, percent_decode(u), path_ + ": " + uri->path(),
                                                 budget_.options(), u);
      return load_texture(file, nullptr, encoding, s, where, budget_);
    }
    const auto view_index = image.member("bufferView");
    if (!view_index) image.fail("has neither uri nor bufferView");
    const std::int64_t v = view_index->integer();
    if (v < 0 || static_cast<std::size_t>(v) >= data_.views.size()) view_index->fail("no bufferViews[" + std::to_string(v) + "]");
    const GltfBufferView& view = data_.views[static_cast<std::size_t>(v)];
    const std::string bytes = data_.buffers[view.buffer].substr(view.offset, view.length);
    return load_texture(image.path() + " (bufferViews[" + std::to_string(v) + "])", &bytes, encoding, s, where,
                        budget_);
  }

  const std::string& path_;
  const GltfData& data_;
  const json::Node root_;
  TextureTable table_;
  TextureBudget budget_;
};

}  // namespace

GltfTextures read_gltf_textures(const std::string& path, const GltfData& data, const LoadOptions& options) {
  return Reader(path, data, options).run();
}

}  // namespace valgus
