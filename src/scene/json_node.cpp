#include "scene/json_node.h"

#include "scene/limits.h"

#include <valgus/error.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <unordered_set>

namespace valgus::json {
namespace {

bool is_identifier(std::string_view key) {
  if (key.empty() || !(std::isalpha(static_cast<unsigned char>(key[0])) || key[0] == '_')) return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

// lights[1].color, or materials["red metal"] for keys that are not names.
void append_key(std::string& path, std::string_view key) {
  if (!is_identifier(key)) {
    path += "[" + Json(std::string(key)).dump() + "]";
  } else {
    if (!path.empty()) path += '.';
    path += key;
  }
}

void append_index(std::string& path, std::size_t index) { path += "[" + std::to_string(index) + "]"; }

std::string key_path(std::string parent, std::string_view key) {
  append_key(parent, key);
  return parent;
}

std::string index_path(std::string parent, std::size_t index) {
  append_index(parent, index);
  return parent;
}

// nlohmann's text is "[json.exception.parse_error.101] parse error at line 1,
// column 5: syntax error ..."; keep the reason only, we give the position.
std::string reason_of(const std::string& what) {
  std::string reason = what;
  if (!reason.empty() && reason[0] == '[') {
    const std::size_t close = reason.find("] ");
    if (close != std::string::npos) reason.erase(0, close + 2);
  }
  if (reason.rfind("parse error", 0) == 0) {
    const std::size_t colon = reason.find(": ");
    if (colon != std::string::npos) reason.erase(0, colon + 2);
  }
  return reason;
}

// "line:column" (both from 1) of the character at 1-based byte `position`,
// which is how nlohmann counts the characters read when it fails.
std::string line_column(const std::string& text, std::size_t position) {
  const std::size_t index = std::min(position == 0 ? 0 : position - 1, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < index; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return std::to_string(line) + ":" + std::to_string(index - line_start + 1);
}

// A first pass over the text that builds nothing: it reports syntax errors
// with their position (nlohmann's DOM parser loses it for number overflow)
// and duplicate keys with their path (the DOM parser silently keeps one).
class Checker final : public nlohmann::json_sax<Json> {
 public:
  Checker(const std::string& text, const std::string& origin) : text_(text), origin_(origin) {}

  bool null() override { return element(); }
  bool boolean(bool) override { return element(); }
  bool number_integer(number_integer_t) override { return element(); }
  bool number_unsigned(number_unsigned_t) override { return element(); }
  bool number_float(number_float_t, const string_t&) override { return element(); }
  bool string(string_t&) override { return element(); }
  bool binary(binary_t&) override { return element(); }
  bool start_object(std::size_t) override { return push(false); }
  bool key(string_t& key) override {
    Frame& frame = frames_.back();
    if (!frame.keys.insert(key).second) {
      throw Error(origin_ + ": " + key_path(path_to(frames_.size() - 1), key) + ": duplicate key");
    }
    frame.key = key;
    return true;
  }
  bool end_object() override { return pop(); }
  bool start_array(std::size_t) override { return push(true); }
  bool end_array() override { return pop(); }
  bool parse_error(std::size_t position, const std::string&, const Json::exception& e) override {
    throw Error(origin_ + ":" + line_column(text_, position) + ": malformed JSON: " + reason_of(e.what()));
  }

 private:
  // Frames hold only their current member or index; paths are built when an
  // error needs one, so that deep nesting costs linear time.
  struct Frame {
    bool array;
    std::string key;       // current member (objects)
    std::size_t next = 0;  // index of the next element (arrays)
    std::unordered_set<std::string> keys;
  };

  // Path of the container at `depth` (0: the document itself).
  std::string path_to(std::size_t depth) const {
    std::string path;
    for (std::size_t i = 0; i < depth; ++i) {
      const Frame& f = frames_[i];
      if (f.array) {
        append_index(path, f.next - 1);
      } else {
        append_key(path, f.key);
      }
    }
    return path;
  }
  bool element() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().next;
    return true;
  }
  bool push(bool array) {
    element();
    frames_.push_back({array, {}, 0, {}});
    return true;
  }
  bool pop() {
    frames_.pop_back();
    return true;
  }

  const std::string& text_;
  const std::string& origin_;
  std::vector<Frame> frames_;
};

// Nesting depth, found by a scan that builds nothing and recurses nowhere,
// before any parser sees the text: brackets outside strings (a backslash
// escapes the next character inside one). Malformed text is left for the
// parser to report.
void check_depth(const std::string& text, const std::string& origin) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limits::kMaxJsonDepth) {
        throw Error(origin + ":" + line_column(text, i + 1) + ": JSON nested deeper than " +
                    std::to_string(limits::kMaxJsonDepth) + " levels");
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace

Json parse(const std::string& text, const std::string& origin) {
  check_depth(text, origin);
  Checker checker(text, origin);
  Json::sax_parse(text, &checker);
  return Json::parse(text);  // cannot fail: the checker accepted the text
}

std::string describe_type(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::binary: return "binary data";
    case Json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}

void Node::fail(const std::string& what) const {
  throw Error(origin() + ": " + (path_.empty() ? std::string("top level") : path_) + ": " + what);
}

float Node::number() const {
  if (!value_->is_number()) fail("expected a number, got " + describe_type(*value_));
  const double d = value_->get<double>();
  if (!std::isfinite(static_cast<float>(d))) fail("number out of range: " + value_->dump());
  return static_cast<float>(d);
}

std::int64_t Node::integer() const {
  if (value_->is_number_unsigned()) {
    if (value_->get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      fail("integer out of range: " + value_->dump());
    }
    return static_cast<std::int64_t>(value_->get<std::uint64_t>());
  }
  if (value_->is_number_integer()) return value_->get<std::int64_t>();
  if (value_->is_number()) fail("expected an integer, got " + value_->dump());
  fail("expected an integer, got " + describe_type(*value_));
}

bool Node::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + describe_type(*value_));
  return value_->get<bool>();
}

std::string Node::string() const {
  if (!value_->is_string()) fail("expected a string, got " + describe_type(*value_));
  return value_->get<std::string>();
}

glm::vec3 Node::vec3(std::string_view shape) const {
  const std::string expected = "expected 3 numbers " + std::string(shape);
  if (!value_->is_array()) fail(expected + ", got " + describe_type(*value_));
  if (value_->size() != 3) fail(expected + ", got " + std::to_string(value_->size()) + " values");
  const std::vector<Node> e = elements();
  return {e[0].number(), e[1].number(), e[2].number()};
}

std::vector<Node> Node::elements() const {
  if (!value_->is_array()) fail("expected an array, got " + describe_type(*value_));
  std::vector<Node> out;
  out.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i) {
    out.emplace_back((*value_)[i], index_path(path_, i), *origin_);
  }
  return out;
}

std::optional<Node> Node::member(std::string_view key) const {
  if (!value_->is_object()) fail("expected an object, got " + describe_type(*value_));
  const auto it = value_->find(std::string(key));
  if (it == value_->end()) return std::nullopt;
  return Node(*it, key_path(path_, key), *origin_);
}

std::vector<std::pair<std::string, Node>> Node::members() const {
  if (!value_->is_object()) fail("expected an object, got " + describe_type(*value_));
  std::vector<std::pair<std::string, Node>> out;
  out.reserve(value_->size());
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    out.emplace_back(it.key(), Node(it.value(), key_path(path_, it.key()), *origin_));
  }
  return out;
}

Object::Object(const Node& node, std::initializer_list<std::string_view> allowed, std::string_view context)
    : node_(node) {
  for (const auto& [key, value] : node.members()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    value.fail("unknown key" + (context.empty() ? std::string() : " " + std::string(context)) +
               " (allowed: " + list + ")");
  }
}

Node Object::required(std::string_view key) const {
  std::optional<Node> n = get(key);
  if (!n) node_.fail("missing required key \"" + std::string(key) + "\"");
  return *n;
}

}  // namespace valgus::json
