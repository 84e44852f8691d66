#include "scene/gltf_check.h"

#include "scene/file_access.h"
#include "scene/json_node.h"

#include <valgus/error.h>

#include <cctype>
#include <cstdint>
#include <string>
#include <filesystem>
#include <optional>
#include <vector>

namespace valgus {
namespace {

namespace fs = std::filesystem;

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

std::optional<std::string> decode_base64(const std::string& text) {
  std::string out;
  unsigned bits = 0, count = 0;
  for (char ch : text) {
    if (ch == '=') break;
    const int v = base64_value(ch);
    if (v < 0) return std::nullopt;
    bits = bits << 6 | static_cast<unsigned>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<char>((bits >> count) & 0xff));
    }
  }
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
  Checker(const std::string& path, const Container& container, const json::Node& root)
      : path_(path), container_(container), root_(root) {}

  void run() {
    load_buffers();
    check_views();
    check_accessors();
    check_primitives();
  }

 private:
  using View = GltfBufferView;
  struct Accessor {
    std::optional<std::size_t> view;
    std::size_t offset, count, element, component;
    bool is_unsigned_index;
  };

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
      std::string data;
      std::string source;
      if (auto uri = b.member("uri")) {
        const std::string u = uri->string();
        if (u.rfind("data:", 0) == 0) {
          const std::size_t comma = u.find(',');
          if (comma == std::string::npos || u.rfind(";base64", comma) == std::string::npos) {
            uri->fail("only base64 data URIs are supported");
          }
          auto decoded = decode_base64(u.substr(comma + 1));
          if (!decoded) uri->fail("invalid base64 data");
          data = std::move(*decoded);
          source = "its data URI";
        } else {
          const fs::path file = fs::path(path_).parent_path() / percent_decode(u);
          try {
            data = read_file(file.string());
          } catch (const Error& e) {
            uri->fail(e.what());
          }
          source = file.string();
        }
      } else {
        if (i != 0 || !container_.bin) b.fail("has no uri and there is no GLB binary chunk");
        data = *container_.bin;
        source = "the GLB binary chunk";
      }
      if (data.size() < length) {
        b.fail("byteLength is " + std::to_string(length) + " but " + source + " has only " +
               std::to_string(data.size()) + " bytes");
      }
      data.resize(length);
      buffers_.push_back(std::move(data));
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
        if (auto i = p.member("indices")) check_indices(*i, vertices);
      }
    }
  }

  void check_indices(const json::Node& node, std::size_t vertices) {
    const Accessor& acc = accessors_[index_into(node, accessors_.size(), "accessors")];
    if (!acc.is_unsigned_index) node.fail("indices must be unsigned byte, short or int scalars");
    if (!acc.view) return;  // all zero (or sparse): in range
    const View& view = views_[*acc.view];
    const std::string& data = buffers_[view.buffer];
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

 public:
  std::vector<std::string> buffers_;
  std::vector<View> views_;
  std::vector<Accessor> accessors_;
};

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

GltfData check_gltf(const std::string& path) {
  const Container container = open_container(path, read_file(path));
  GltfData data;
  data.doc = json::parse(container.json, path);
  const json::Node root(data.doc, "", path);
  check_required_extensions(root);
  Checker checker(path, container, root);
  checker.run();
  data.buffers = std::move(checker.buffers_);
  data.views = std::move(checker.views_);
  return data;
}

}  // namespace valgus
