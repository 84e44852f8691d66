#include "scene/ply_reader.h"

#include "io/input_file.h"

#include <valgus/error.h>

#include <algorithm>

#include <bit>
#include <charconv>
#include <cstring>
#include <optional>
#include <sstream>
#include <vector>

namespace valgus {
namespace {

enum class Type { i8, u8, i16, u16, i32, u32, f32, f64 };

std::optional<Type> type_named(const std::string& s) {
  if (s == "char" || s == "int8") return Type::i8;
  if (s == "uchar" || s == "uint8") return Type::u8;
  if (s == "short" || s == "int16") return Type::i16;
  if (s == "ushort" || s == "uint16") return Type::u16;
  if (s == "int" || s == "int32") return Type::i32;
  if (s == "uint" || s == "uint32") return Type::u32;
  if (s == "float" || s == "float32") return Type::f32;
  if (s == "double" || s == "float64") return Type::f64;
  return std::nullopt;
}

std::size_t size_of(Type t) {
  switch (t) {
    case Type::i8: case Type::u8: return 1;
    case Type::i16: case Type::u16: return 2;
    case Type::i32: case Type::u32: case Type::f32: return 4;
    case Type::f64: return 8;
  }
  return 0;
}

bool is_integer(Type t) { return t != Type::f32 && t != Type::f64; }

struct Property {
  std::string name;
  Type type;                      // of the value, or of the list items
  std::optional<Type> list_count;  // set for "property list <count> <item> name"
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, little, big };

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::size_t body = 0;  // offset of the first byte after end_header
};

class Failer {
 public:
  explicit Failer(const std::string& path) : path_(path) {}
  [[noreturn]] void operator()(const std::string& what) const { throw Error(path_ + ": " + what); }

 private:
  const std::string& path_;
};

Header parse_header(const std::string& bytes, const Failer& fail) {
  if (bytes.compare(0, 4, "ply\n") != 0 && bytes.compare(0, 5, "ply\r\n") != 0) {
    fail("not a PLY file (it must start with the line \"ply\")");
  }
  Header h;
  bool have_format = false;
  std::size_t pos = 0, line_no = 0;
  while (true) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) fail("truncated header: no end_header line");
    std::string line = bytes.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = end + 1;
    ++line_no;
    std::istringstream in(line);
    std::string word;
    in >> word;
    const std::string where = "header line " + std::to_string(line_no) + ": ";
    if (line_no == 1 || word.empty() || word == "comment" || word == "obj_info") continue;
    if (word == "end_header") break;
    if (word == "format") {
      std::string f, version;
      in >> f >> version;
      if (f == "ascii") h.format = Format::ascii;
      else if (f == "binary_little_endian") h.format = Format::little;
      else if (f == "binary_big_endian") h.format = Format::big;
      else fail(where + "unknown format \"" + f + "\"");
      if (version != "1.0") fail(where + "unsupported PLY version \"" + version + "\"");
      have_format = true;
    } else if (word == "element") {
      Element e;
      std::string count;
      in >> e.name >> count;
      const auto [p, ec] = std::from_chars(count.data(), count.data() + count.size(), e.count);
      if (e.name.empty() || ec != std::errc() || p != count.data() + count.size()) {
        fail(where + "expected \"element <name> <count>\"");
      }
      h.elements.push_back(e);
    } else if (word == "property") {
      if (h.elements.empty()) fail(where + "property before any element");
      Property prop;
      std::string a, b, c;
      in >> a >> b >> c;
      if (a == "list") {
        const auto count = type_named(b), item = type_named(c);
        in >> prop.name;
        if (!count || !item || !is_integer(*count) || prop.name.empty()) {
          fail(where + "expected \"property list <integer type> <type> <name>\"");
        }
        prop.list_count = count;
        prop.type = *item;
      } else {
        const auto t = type_named(a);
        if (!t || b.empty()) fail(where + "expected \"property <type> <name>\"");
        prop.type = *t;
        prop.name = b;
      }
      h.elements.back().properties.push_back(prop);
    } else {
      fail(where + "unexpected \"" + word + "\"");
    }
  }
  if (!have_format) fail("header has no format line");
  h.body = pos;
  return h;
}

// Reads the values of the body one at a time, as doubles (exact for every
// PLY type), from ASCII text or binary data.
class BodyReader {
 public:
  BodyReader(const std::string& bytes, const Header& h, const Failer& fail)
      : bytes_(bytes), format_(h.format), pos_(h.body), fail_(fail) {}

  // `what` says where we are, for errors: "face 12 of 100".
  double next(Type type, const std::string& what) {
    return format_ == Format::ascii ? next_text(type, what) : next_binary(type, what);
  }

  std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  double next_text(Type type, const std::string& what) {
    while (pos_ < bytes_.size() && std::strchr(" \t\r\n", bytes_[pos_])) {
      if (bytes_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ == bytes_.size()) fail_("truncated: the file ends in " + what);
    std::size_t end = pos_;
    while (end < bytes_.size() && !std::strchr(" \t\r\n", bytes_[end])) ++end;
    const char* first = bytes_.data() + pos_;
    const char* last = bytes_.data() + end;
    double value = 0;
    std::from_chars_result r{};
    if (is_integer(type)) {
      long long i = 0;
      r = std::from_chars(first, last, i);
      value = static_cast<double>(i);
    } else {
      r = std::from_chars(first, last, value);
    }
    if (r.ec != std::errc() || r.ptr != last) {
      fail_("body line " + std::to_string(line_) + ": expected " + (is_integer(type) ? "an integer" : "a number") +
            " in " + what + ", got \"" + std::string(first, last) + "\"");
    }
    pos_ = end;
    return value;
  }

  double next_binary(Type type, const std::string& what) {
    const std::size_t n = size_of(type);
    if (remaining() < n) fail_("truncated: the file ends in " + what);
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + pos_, n);
    pos_ += n;
    const bool swap = (format_ == Format::big) != (std::endian::native == std::endian::big);
    if (swap) {
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    }
    switch (type) {
      case Type::i8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
      case Type::u8: return b[0];
      case Type::i16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::u16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::i32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::u32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::f32: { float v; std::memcpy(&v, b, 4); return v; }
      case Type::f64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }

  const std::string& bytes_;
  Format format_;
  std::size_t pos_;
  std::size_t line_ = 1;
  const Failer& fail_;
};

int find_property(const Element& e, const char* name) {
  for (std::size_t i = 0; i < e.properties.size(); ++i) {
    if (e.properties[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

class PlyParser {
 public:
  PlyParser(const std::string& path, const std::string& bytes, std::uint64_t max_memory)
      : fail_(path), header_(parse_header(bytes, fail_)), body_(bytes, header_, fail_) {
    check_counts(max_memory);
  }

  MeshFile run() {
    for (const Element& e : header_.elements) {
      if (e.name == "vertex") read_vertices(e);
      else if (e.name == "face") read_polygons(e, false);
      else if (e.name == "tristrips") read_polygons(e, true);
      else skip(e);
    }
    check_indices();
    return std::move(out_);
  }

 private:
  static std::string item(const Element& e, std::uint64_t i) {
    return e.name + " " + std::to_string(i) + " of " + std::to_string(e.count);
  }

  // Never trust a header count for allocation: before anything is read, all
  // elements together must fit the body, at one byte per item at least (a
  // 2^31-vertex header on a tiny file fails here, in microseconds), and what
  // the mesh will hold must fit the memory limit. Only one vertex element:
  // the renderer needs one normal per position, and a second element could
  // lack them.
  void check_counts(std::uint64_t max_memory) const {
    long double items = 0, memory = 0;
    bool have_vertices = false;
    for (const Element& e : header_.elements) {
      // An element without properties takes no bytes, yet would be looped
      // over count times.
      if (e.properties.empty() && e.count > 0) fail_("element " + e.name + " has no properties");
      items += static_cast<long double>(e.count);
      if (e.name == "vertex") {
        if (have_vertices) fail_("more than one vertex element");
        have_vertices = true;
        memory += static_cast<long double>(e.count) * 24;  // position and normal
      } else if (e.name == "face" || e.name == "tristrips") {
        memory += static_cast<long double>(e.count) * 16;  // at least one triangle and its material
      }
    }
    if (items > static_cast<long double>(body_.remaining())) {
      std::string counts;
      for (const Element& e : header_.elements) {
        counts += (counts.empty() ? "" : " and ") + std::to_string(e.count) + " " + e.name;
      }
      fail_("truncated: the header announces " + counts + " items but only " +
            std::to_string(body_.remaining()) + " bytes follow");
    }
    if (memory > static_cast<long double>(max_memory)) {
      fail_("the header's counts would need about " + format_bytes(static_cast<std::uint64_t>(memory)) +
            ", more than the memory limit of " + format_bytes(max_memory) + " (--max-memory)");
    }
  }

  // Each element is checked again when reached, against what is left.
  void reserve_for(const Element& e) {
    if (e.count > body_.remaining()) {
      fail_("truncated: the header announces " + std::to_string(e.count) + " " + e.name +
            " items but only " + std::to_string(body_.remaining()) + " bytes follow");
    }
  }

  void read_vertices(const Element& e) {
    const int x = find_property(e, "x"), y = find_property(e, "y"), z = find_property(e, "z");
    const int nx = find_property(e, "nx"), ny = find_property(e, "ny"), nz = find_property(e, "nz");
    if (x < 0 || y < 0 || z < 0) fail_("element vertex has no x, y and z properties");
    for (int p : {x, y, z}) {
      if (e.properties[p].list_count) fail_("vertex property " + e.properties[p].name + " is a list");
    }
    const bool normals = nx >= 0 && ny >= 0 && nz >= 0;
    reserve_for(e);
    out_.mesh.positions.reserve(e.count);
    if (normals) out_.mesh.normals.reserve(e.count);
    std::vector<double> values(e.properties.size());
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (std::size_t p = 0; p < e.properties.size(); ++p) values[p] = read_property(e.properties[p], e, i);
      out_.mesh.positions.emplace_back(values[x], values[y], values[z]);
      if (normals) out_.mesh.normals.emplace_back(values[nx], values[ny], values[nz]);
    }
    vertex_count_ += e.count;
  }

  // Lists are read and dropped: only their length matters to advance.
  double read_property(const Property& p, const Element& e, std::uint64_t i) {
    if (!p.list_count) return body_.next(p.type, item(e, i));
    const double n = body_.next(*p.list_count, item(e, i));
    if (n < 0) fail_(item(e, i) + ": negative list length");
    for (double k = 0; k < n; ++k) body_.next(p.type, item(e, i));
    return 0;
  }

  void read_polygons(const Element& e, bool strips) {
    int list = find_property(e, "vertex_indices");
    if (list < 0) list = find_property(e, "vertex_index");
    if (list < 0 || !e.properties[list].list_count || !is_integer(e.properties[list].type)) {
      fail_("element " + e.name + " has no integer list property vertex_indices");
    }
    reserve_for(e);
    // At least one triangle per face (bounded by the file's size, checked
    // above): grown by doubling, the array would reach twice a mesh's size.
    if (!strips) out_.mesh.triangles.reserve(out_.mesh.triangles.size() + e.count);
    std::vector<std::int64_t> indices;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (std::size_t p = 0; p < e.properties.size(); ++p) {
        if (static_cast<int>(p) != list) {
          read_property(e.properties[p], e, i);
          continue;
        }
        const double n = body_.next(*e.properties[p].list_count, item(e, i));
        if (n < 0) fail_(item(e, i) + ": negative list length");
        indices.clear();
        for (double k = 0; k < n; ++k) {
          indices.push_back(static_cast<std::int64_t>(body_.next(e.properties[p].type, item(e, i))));
        }
        if (strips) add_strips(indices, e, i);
        else add_polygon(indices, e, i);
      }
    }
  }

  void add_polygon(const std::vector<std::int64_t>& v, const Element& e, std::uint64_t i) {
    for (std::int64_t index : v) {
      if (index < 0) fail_(item(e, i) + ": negative vertex index " + std::to_string(index));
    }
    // Fewer than 3 corners draw nothing; more are split into a fan
    // (exact for the convex polygons PLY files hold).
    for (std::size_t k = 2; k < v.size(); ++k) add_triangle(v[0], v[k - 1], v[k]);
  }

  void add_strips(const std::vector<std::int64_t>& v, const Element& e, std::uint64_t i) {
    std::size_t start = 0;  // first vertex of the current strip
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v[k] == -1) {
        start = k + 1;
        continue;
      }
      if (v[k] < 0) fail_(item(e, i) + ": negative vertex index " + std::to_string(v[k]));
      if (k < start + 2) continue;
      // Every second triangle of a strip is wound the other way round.
      const bool odd = (k - start) % 2 == 1;
      const std::int64_t a = v[k - 2], b = v[k - 1], c = v[k];
      // Repeated indices only stitch strips together; they have no area.
      if (a == b || b == c || a == c) continue;
      if (odd) add_triangle(b, a, c);
      else add_triangle(a, b, c);
    }
  }

  void add_triangle(std::int64_t a, std::int64_t b, std::int64_t c) {
    out_.mesh.triangles.emplace_back(static_cast<std::uint32_t>(std::min<std::int64_t>(a, 0xffffffff)),
                                     static_cast<std::uint32_t>(std::min<std::int64_t>(b, 0xffffffff)),
                                     static_cast<std::uint32_t>(std::min<std::int64_t>(c, 0xffffffff)));
  }

  // Faces may come before the vertices in a PLY body, so indices are checked
  // once everything is read.
  void check_indices() const {
    for (std::size_t t = 0; t < out_.mesh.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        if (out_.mesh.triangles[t][k] >= vertex_count_) {
          fail_("triangle " + std::to_string(t) + ": vertex index " + std::to_string(out_.mesh.triangles[t][k]) +
                " out of range (" + std::to_string(vertex_count_) + " vertices)");
        }
      }
    }
  }

  void skip(const Element& e) {
    reserve_for(e);
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const Property& p : e.properties) read_property(p, e, i);
    }
  }

  Failer fail_;
  Header header_;
  BodyReader body_;
  MeshFile out_;
  std::uint64_t vertex_count_ = 0;
};

}  // namespace

MeshFile read_ply(const std::string& path, const std::string& bytes, std::uint64_t max_memory) {
  return PlyParser(path, bytes, max_memory).run();
}

}  // namespace valgus
