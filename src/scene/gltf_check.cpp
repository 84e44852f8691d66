#include "scene/gltf_check.h"

#include "scene/file_access.h"
#include "scene/json_node.h"

#include <valgus/error.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdint>
#include <initializer_list>
#include <deque>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace valgus {
namespace {

namespace fs = std::filesystem;

// Limits of the node graph (docs/robustness.md).
constexpr std::size_t kMaxNodeDepth = 256;
constexpr long double kMaxNodeCopies = 1'000'000;
// Our meshes index vertices with 32 bits.
constexpr long double kMaxVertices = 4'294'967'295.0L;

std::string format_count(long double n) {
  if (n < 1e15L) return std::to_string(static_cast<unsigned long long>(n));
  char text[32];
  std::snprintf(text, sizeof text, "%.3Le", n);
  return text;
}

std::uint32_t read_u32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);  // little endian
  return v;
}

struct Container {
  std::string json;
  std::optional<std::string> bin;  // GLB only
};

// GLB: 12-byte header (magic "glTF", version 2, total length), a JSON chunk,
// then an optional BIN chunk; each chunk is length, type, data.
Container open_container(const std::string& path, const std::string& bytes) {
  if (bytes.compare(0, 4, "glTF") != 0) {
    if (fs::path(path).extension() == ".glb") throw Error(path + ": not a binary glTF file (no \"glTF\" magic)");
    return {bytes, std::nullopt};
  }
  const auto fail = [&](const std::string& what) { throw Error(path + ": corrupt GLB: " + what); };
  if (bytes.size() < 20) fail("shorter than its header");
  if (read_u32(bytes, 4) != 2) fail("version " + std::to_string(read_u32(bytes, 4)) + ", expected 2");
  if (read_u32(bytes, 8) != bytes.size()) {
    fail("the header says " + std::to_string(read_u32(bytes, 8)) + " bytes, the file has " +
         std::to_string(bytes.size()) + " (truncated?)");
  }
  Container c;
  std::size_t at = 12;
  for (int chunk = 0; at < bytes.size(); ++chunk) {
    if (bytes.size() - at < 8) fail("chunk " + std::to_string(chunk) + " header is cut off");
    const std::uint32_t length = read_u32(bytes, at), type = read_u32(bytes, at + 4);
    if (length > bytes.size() - at - 8) fail("chunk " + std::to_string(chunk) + " runs past the end of the file");
    const std::string data = bytes.substr(at + 8, length);
    if (chunk == 0) {
      if (type != 0x4E4F534Au) fail("the first chunk is not JSON");
      c.json = data;
    } else if (chunk == 1 && type == 0x004E4942u) {
      c.bin = data;
    }
    at += 8 + length;
  }
  if (c.json.empty()) fail("no JSON chunk");
  return c;
}

}  // namespace

static int base64_value(char ch) {
  if (ch >= 'A' && ch <= 'Z') return ch - 'A';
  if (ch >= 'a' && ch <= 'z') return ch - 'a' + 26;
  if (ch >= '0' && ch <= '9') return ch - '0' + 52;
  if (ch == '+') return 62;
  if (ch == '/') return 63;
  return -1;
}

std::string data_uri_bytes(const json::Node& uri) {
  const std::string u = uri.string();
  const std::size_t comma = u.find(',');
  if (comma == std::string::npos || u.rfind(";base64", comma) == std::string::npos) {
    uri.fail("only base64 data URIs are supported");
  }
  auto decoded = decode_base64(u.substr(comma + 1));
  if (!decoded) uri.fail("invalid base64 data");
  return std::move(*decoded);
}

// Strict: padding only at the end, and only as much as the length needs.
std::optional<std::string> decode_base64(const std::string& text) {
  const std::size_t data = text.find_last_not_of('=') + 1;
  if (text.size() - data > 2 || (text.size() % 4 != 0 && text.size() != data)) return std::nullopt;
  std::string out;
  out.reserve(data / 4 * 3 + 3);
  unsigned bits = 0, count = 0;
  for (char ch : std::string_view(text).substr(0, data)) {
    const int v = base64_value(ch);
    if (v < 0) return std::nullopt;
    bits = bits << 6 | static_cast<unsigned>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<char>((bits >> count) & 0xff));
    }
  }
  if (data % 4 == 1) return std::nullopt;  // 6 bits cannot end a byte
  return out;
}

std::string percent_decode(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out.push_back(static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16)));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

namespace {

std::size_t component_size(std::int64_t component_type) {
  switch (component_type) {
    case 5120: case 5121: return 1;  // (unsigned) byte
    case 5122: case 5123: return 2;  // (unsigned) short
    case 5125: case 5126: return 4;  // unsigned int, float
    default: return 0;
  }
}

std::size_t component_count(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

class Checker {
 public:
  Checker(const std::string& path, const Container& container, const json::Node& root, const LoadOptions& options)
      : path_(path), container_(container), root_(root), options_(options) {}

  void run() {
    check_extensions();
    load_buffers();
    check_images();
    check_views();
    check_accessors();
    check_primitives();
    check_nodes();
  }

 private:
  using View = GltfBufferView;
  struct MeshCost {
    std::size_t vertices = 0, triangles = 0;
  };
  struct Accessor {
    std::optional<std::size_t> view;
    std::size_t offset, count, element, component;
    bool is_unsigned_index;
  };

  // The glTF extensions valgus reads (assimp maps some, gltf_textures.cpp
  // and this file read the others).
  static bool supported(const std::string& name) {
    return name == "KHR_lights_punctual" || name == "KHR_materials_emissive_strength" || name == "KHR_texture_transform";
  }

  // glTF 2.0 §3.12: a loader must refuse a file whose required extension it
  // does not support; an extension merely used may be ignored, and is, with
  // one line on stderr for each.
  void check_extensions() const {
    for (const json::Node& e : array("extensionsRequired"))
      if (!supported(e.string()))
        e.fail(e.string() + " is required by the file but not supported (valgus supports KHR_lights_punctual, KHR_materials_emissive_strength, KHR_texture_transform)");
    for (const json::Node& e : array("extensionsUsed"))
      if (!supported(e.string())) std::fprintf(stderr, "valgus: %s: ignoring %s\n", path_.c_str(), e.string().c_str());
  }

  std::vector<json::Node> array(const char* key) const {
    auto n = root_.member(key);
    return n ? n->elements() : std::vector<json::Node>{};
  }

  static std::size_t non_negative(const json::Node& n) {
    const std::int64_t v = n.integer();
    if (v < 0) n.fail("must be >= 0");
    return static_cast<std::size_t>(v);
  }

  static std::size_t optional_size(const json::Node& parent, const char* key, std::size_t fallback) {
    auto n = parent.member(key);
    return n ? non_negative(*n) : fallback;
  }

  static std::size_t index_into(const json::Node& n, std::size_t size, const char* what) {
    const std::size_t i = non_negative(n);
    if (i >= size) n.fail("no " + std::string(what) + "[" + std::to_string(i) + "] (there are " + std::to_string(size) + ")");
    return i;
  }

  void load_buffers() {
    const std::vector<json::Node> buffers = array("buffers");
    for (std::size_t i = 0; i < buffers.size(); ++i) {
      const json::Node& b = buffers[i];
      const std::size_t length = non_negative(*required(b, "byteLength"));
      // assimp holds every buffer whole, each on its own even when several
      // name the same file: that is what loading will cost.
      charge(length, b, "byteLength");
      const std::string* data = nullptr;
      std::string source;
      if (auto uri = b.member("uri")) {
        const std::string u = uri->string();
        if (u.rfind("data:", 0) == 0) {
          data = &decoded_.emplace_back(data_uri_bytes(*uri));
          source = "its data URI";
        } else {
          const std::string file = referenced_file(*uri);
          // Each file is read once (and only as far as needed), however
          // many buffers name it.
          auto it = files_.find(file);
          if (it == files_.end()) {
            try {
              it = files_.emplace(file, read_file(file, options_)).first;
            } catch (const Error& e) {
              uri->fail(e.what());
            }
          }
          data = &it->second;
          source = file;
        }
      } else {
        if (i != 0 || !container_.bin) b.fail("has no uri and there is no GLB binary chunk");
        data = &*container_.bin;
        source = "the GLB binary chunk";
      }
      if (data->size() < length) {
        b.fail("byteLength is " + std::to_string(length) + " but " + source + " has only " +
               std::to_string(data->size()) + " bytes");
      }
      buffers_.push_back(std::string_view(*data).substr(0, length));
    }
  }

  // A uri other than data: names a file that must stay in the model's folder
  // (file_access.h). Percent-encoding is undone first, as assimp does.
  std::string referenced_file(const json::Node& uri) const {
    const std::string u = uri.string();
    if (const std::size_t colon = u.find(':'); colon != std::string::npos && u.find('/') > colon) {
      uri.fail("\"" + u.substr(0, colon) + ":\" URIs are not supported (only relative paths and data:)");
    }
    return resolve_reference(path_, percent_decode(u), path_ + ": " + uri.path(), options_, u);
  }

  void check_images() {
    for (const json::Node& image : array("images")) {
      if (auto uri = image.member("uri"); uri && uri->string().rfind("data:", 0) != 0) referenced_file(*uri);
    }
  }

  // Adds `bytes` to the estimate of what loading will hold and stops at the
  // memory limit, blaming `node` (its `key` when given).
  void charge(long double bytes, const json::Node& node, const char* key = nullptr) {
    estimate_ += bytes;
    if (estimate_ > static_cast<long double>(options_.memory_limit())) {
      const std::string at = key ? node.path() + "." + key : node.path();
      throw Error(path_ + ": " + (at.empty() ? std::string("top level") : at) + ": loading would need about " +
                  format_bytes(static_cast<std::uint64_t>(std::min<long double>(estimate_, 1e19L))) +
                  ", more than the memory limit of " + format_bytes(options_.memory_limit()) +
                  " (--max-memory)");
    }
  }

  void check_views() {
    for (const json::Node& v : array("bufferViews")) {
      View view;
      view.buffer = index_into(*required(v, "buffer"), buffers_.size(), "buffers");
      view.offset = optional_size(v, "byteOffset", 0);
      view.length = non_negative(*required(v, "byteLength"));
      view.stride = optional_size(v, "byteStride", 0);
      const std::size_t size = buffers_[view.buffer].size();
      if (view.offset > size || view.length > size - view.offset) {
        v.fail("bytes " + std::to_string(view.offset) + " to " + std::to_string(view.offset + view.length) +
               " reach past the end of buffers[" + std::to_string(view.buffer) + "] (" + std::to_string(size) +
               " bytes)");
      }
      if (view.stride != 0 && (view.stride < 4 || view.stride > 252)) v.fail("byteStride must be in [4, 252]");
      views_.push_back(view);
    }
  }

  static std::optional<json::Node> required(const json::Node& parent, const char* key) {
    auto n = parent.member(key);
    if (!n) parent.fail("missing " + std::string(key));
    return n;
  }

  void check_accessors() {
    for (const json::Node& a : array("accessors")) {
      Accessor acc;
      const json::Node ct = *required(a, "componentType");
      acc.component = component_size(ct.integer());
      if (acc.component == 0) ct.fail("unknown componentType " + ct.json().dump());
      const json::Node type = *required(a, "type");
      const std::size_t components = component_count(type.string());
      if (components == 0) type.fail("unknown accessor type \"" + type.string() + "\"");
      acc.element = acc.component * components;
      acc.count = non_negative(*required(a, "count"));
      if (acc.count == 0) a.fail("count must be >= 1");
      acc.offset = optional_size(a, "byteOffset", 0);
      const std::int64_t c = ct.integer();
      acc.is_unsigned_index = components == 1 && (c == 5121 || c == 5123 || c == 5125);
      if (auto v = a.member("bufferView")) {
        acc.view = index_into(*v, views_.size(), "bufferViews");
        const View& view = views_[*acc.view];
        const std::size_t stride = view.stride ? view.stride : acc.element;
        // The last element starts (count - 1) strides in; sizes stay far
        // below overflow because count and strides come from real buffers.
        const long double needed = static_cast<long double>(acc.offset) +
                                   static_cast<long double>(stride) * static_cast<long double>(acc.count - 1) +
                                   static_cast<long double>(acc.element);
        if (needed > static_cast<long double>(view.length)) {
          a.fail("needs " + std::to_string(static_cast<unsigned long long>(needed)) + " bytes of bufferViews[" +
                 std::to_string(*acc.view) + "] (offset " + std::to_string(acc.offset) + ", " +
                 std::to_string(acc.count) + " elements of " + std::to_string(acc.element) + " bytes, stride " +
                 std::to_string(stride) + ") but the view has " + std::to_string(view.length));
        }
      }
      if (auto sparse = a.member("sparse")) check_sparse(*sparse, acc);
      // assimp decodes every accessor into arrays of its own; one without
      // a bufferView is all zeros, as big as its count says.
      charge(static_cast<long double>(acc.count) * acc.element, a, "count");
      accessors_.push_back(acc);
    }
  }

  void check_sparse(const json::Node& sparse, const Accessor& acc) {
    const std::size_t count = non_negative(*required(sparse, "count"));
    const json::Node indices = *required(sparse, "indices");
    const json::Node values = *required(sparse, "values");
    const json::Node ict = *required(indices, "componentType");
    const std::size_t isize = component_size(ict.integer());
    if (isize == 0) ict.fail("unknown componentType " + ict.json().dump());
    const auto fits = [&](const json::Node& part, std::size_t element) {
      const json::Node v = *required(part, "bufferView");
      const View& view = views_[index_into(v, views_.size(), "bufferViews")];
      const std::size_t offset = optional_size(part, "byteOffset", 0);
      if (static_cast<long double>(offset) + static_cast<long double>(count) * element > view.length) {
        part.fail("reaches past the end of its buffer view");
      }
    };
    fits(indices, isize);
    fits(values, acc.element);
  }

  void check_primitives() {
    for (const json::Node& mesh : array("meshes")) {
      MeshCost cost;
      for (const json::Node& p : required(mesh, "primitives")->elements()) {
        const json::Node attributes = *required(p, "attributes");
        const json::Node position = *required(attributes, "POSITION");
        const std::size_t vertices = accessors_[index_into(position, accessors_.size(), "accessors")].count;
        for (const auto& [name, a] : attributes.members()) {
          const Accessor& acc = accessors_[index_into(a, accessors_.size(), "accessors")];
          if (acc.count != vertices) {
            a.fail("has " + std::to_string(acc.count) + " elements but POSITION has " + std::to_string(vertices));
          }
        }
        std::size_t corners = vertices;
        if (auto i = p.member("indices")) {
          check_indices(*i, vertices);
          corners = accessors_[index_into(*i, accessors_.size(), "accessors")].count;
        }
        cost.vertices += vertices;
        cost.triangles += corners;  // at most one triangle per corner (strips, fans)
      }
      meshes_.push_back(cost);
    }
  }

  // The node graph as assimp and our flattening see it: every path from a
  // scene root to a node is one copy of its meshes. A node listing the same
  // child twice doubles everything below it, so 30 such levels in 1 KB would
  // make 2^30 copies: copies are counted (without building any) and limited
  // before assimp runs. Cycles would never end; a deep chain would overflow
  // assimp's recursion.
  void check_nodes() {
    const std::vector<json::Node> nodes = array("nodes");
    if (nodes.empty()) return;
    std::vector<std::vector<std::size_t>> children(nodes.size());
    std::vector<std::optional<std::size_t>> mesh(nodes.size());
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (auto c = nodes[n].member("children")) {
        for (const json::Node& child : c->elements()) children[n].push_back(index_into(child, nodes.size(), "nodes"));
      }
      if (auto m = nodes[n].member("mesh")) mesh[n] = index_into(*m, meshes_.size(), "meshes");
    }
    // Post-order walk with an explicit stack; per node: copies of the
    // subtree (nodes, vertices, triangles) and its height.
    struct Subtree {
      long double nodes = 0, vertices = 0, triangles = 0;
      std::size_t height = 0;
    };
    enum class State : unsigned char { unvisited, open, done };
    std::vector<State> state(nodes.size(), State::unvisited);
    std::vector<Subtree> subtree(nodes.size());
    const auto visit = [&](std::size_t root) {
      std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}};  // node, next child
      state[root] = State::open;
      while (!stack.empty()) {
        auto& [n, next] = stack.back();
        if (next < children[n].size()) {
          const std::size_t c = children[n][next++];
          if (state[c] == State::open) nodes[n].member("children")->fail("node " + std::to_string(c) + " is its own ancestor (a cycle)");
          if (state[c] == State::unvisited) {
            state[c] = State::open;
            stack.emplace_back(c, 0);
          }
          continue;
        }
        Subtree t;
        t.nodes = 1;
        if (mesh[n]) {
          t.vertices = static_cast<long double>(meshes_[*mesh[n]].vertices);
          t.triangles = static_cast<long double>(meshes_[*mesh[n]].triangles);
        }
        for (std::size_t c : children[n]) {
          t.nodes += subtree[c].nodes;
          t.vertices += subtree[c].vertices;
          t.triangles += subtree[c].triangles;
          t.height = std::max(t.height, subtree[c].height + 1);
        }
        if (t.height > kMaxNodeDepth) nodes[n].fail("nodes nest deeper than " + std::to_string(kMaxNodeDepth) + " levels");
        subtree[n] = t;
        state[n] = State::done;
        stack.pop_back();
      }
    };
    Subtree total;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (state[n] == State::unvisited) visit(n);
    }
    // Roots: the nodes no other node lists, as assimp 5.2 takes them.
    std::vector<bool> is_child(nodes.size(), false);
    for (const auto& list : children) {
      for (std::size_t c : list) is_child[c] = true;
    }
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (is_child[n]) continue;
      total.nodes += subtree[n].nodes;
      total.vertices += subtree[n].vertices;
      total.triangles += subtree[n].triangles;
    }
    const json::Node where = *root_.member("nodes");
    if (total.nodes > kMaxNodeCopies) {
      where.fail("the node graph makes " + format_count(total.nodes) + " node copies (children listed more than once), more than the limit of " + std::to_string(kMaxNodeCopies));
    }
    if (total.vertices > kMaxVertices) where.fail("the node graph makes " + format_count(total.vertices) + " vertices, more than the limit of " + std::to_string(kMaxVertices));
    // Each copy: assimp's aiNode (its name alone is 1 KiB); ours: position
    // and normal per vertex, three indices and a material per triangle.
    charge(total.nodes * 1100 + total.vertices * 24 + total.triangles * 16, where);
  }

  void check_indices(const json::Node& node, std::size_t vertices) {
    const Accessor& acc = accessors_[index_into(node, accessors_.size(), "accessors")];
    if (!acc.is_unsigned_index) node.fail("indices must be unsigned byte, short or int scalars");
    if (!acc.view) return;  // all zero (or sparse): in range
    const View& view = views_[*acc.view];
    const std::string_view data = buffers_[view.buffer];
    const std::size_t stride = view.stride ? view.stride : acc.element;
    for (std::size_t k = 0; k < acc.count; ++k) {
      const std::size_t at = view.offset + acc.offset + k * stride;
      std::uint32_t index = 0;
      for (std::size_t b = acc.component; b-- > 0;) index = index << 8 | static_cast<unsigned char>(data[at + b]);
      if (index >= vertices) {
        node.fail("index " + std::to_string(index) + " (element " + std::to_string(k) + ") out of range: " +
                  std::to_string(vertices) + " vertices");
      }
    }
  }

  const std::string& path_;
  const Container& container_;
  const json::Node& root_;
  const LoadOptions& options_;
  std::map<std::string, std::string> files_;  // external buffer files by path
  std::deque<std::string> decoded_;           // data: URIs (a deque keeps them in place)
  std::vector<MeshCost> meshes_;
  long double estimate_ = 0;

 public:
  long double estimate() const { return estimate_; }
  std::vector<std::string_view> buffers_;
  std::vector<View> views_;
  std::vector<Accessor> accessors_;
};

// A member path inside nested objects, or nothing when any step is missing
// or not an object.
std::optional<json::Node> nested(const json::Node& node, std::initializer_list<const char*> keys) {
  std::optional<json::Node> n = node;
  for (const char* key : keys) {
    if (!n->is_object()) return std::nullopt;
    n = n->member(key);
    if (!n) return std::nullopt;
  }
  return n;
}

GltfExtras read_extras(const json::Node& root) {
  GltfExtras extras;
  if (auto materials = nested(root, {"materials"})) {
    for (const json::Node& m : materials->elements()) {
      float strength = 1;
      if (auto s = nested(m, {"extensions", "KHR_materials_emissive_strength", "emissiveStrength"})) {
        strength = s->number();
        if (!(strength >= 0)) s->fail("must be >= 0, got " + std::to_string(strength));
      }
      extras.emissive_strength.push_back(strength);
      AlphaMode mode = AlphaMode::opaque;
      if (auto a = nested(m, {"alphaMode"})) {
        const std::string name = a->string();
        if (name == "MASK") mode = AlphaMode::mask;
        else if (name == "BLEND") mode = AlphaMode::blend;
        else if (name != "OPAQUE") a->fail("unknown alphaMode \"" + name + "\" (OPAQUE, MASK or BLEND)");
      }
      float cutoff = 0.5f;
      if (auto c = nested(m, {"alphaCutoff"})) {
        cutoff = c->number();
        if (!(cutoff >= 0)) c->fail("must be >= 0, got " + std::to_string(cutoff));
      }
      extras.alpha_mode.push_back(mode);
      extras.alpha_cutoff.push_back(cutoff);
    }
  }
  if (auto lights = nested(root, {"extensions", "KHR_lights_punctual", "lights"})) {
    for (const json::Node& l : lights->elements()) {
      float range = 0;
      if (auto r = nested(l, {"range"})) {
        range = r->number();
        if (!(range > 0)) r->fail("must be > 0, got " + std::to_string(range));
      }
      extras.light_range.push_back(range);
    }
  }
  return extras;
}

}  // namespace

// Extensions whose data we cannot decode: a file that requires them cannot be
// drawn as its author meant.
void check_required_extensions(const json::Node& root) {
  const auto required = root.member("extensionsRequired");
  if (!required) return;
  for (const json::Node& e : required->elements()) {
    const std::string name = e.string();
    if (name == "KHR_texture_basisu") e.fail("KHR_texture_basisu (KTX2/Basis textures) is not supported");
    if (name == "KHR_draco_mesh_compression") e.fail("KHR_draco_mesh_compression (Draco meshes) is not supported");
  }
}

GltfData check_gltf(const std::string& path, const LoadOptions& options) {
  const Container container = open_container(path, read_file(path, options));
  GltfData data;
  data.doc = json::parse(container.json, path);
  const json::Node root(data.doc, "", path);
  check_required_extensions(root);
  Checker checker(path, container, root, options);
  checker.run();
  // The checker's views point into its files and the container, which end
  // here: the texture reader gets its own copies.
  data.buffers.assign(checker.buffers_.begin(), checker.buffers_.end());
  data.views = std::move(checker.views_);
  data.extras = read_extras(root);
  data.extras.assimp_material = assimp_material_order(root);
  data.geometry_bytes = static_cast<std::uint64_t>(checker.estimate());
  return data;
}

}  // namespace valgus
