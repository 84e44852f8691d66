#pragma once
// Validated reading of JSON documents (scene files, glTF headers): every value
// carries the key path that leads to it, so each error can name the file and
// the key, e.g. "scene.json: lights[1].color: expected 3 numbers, got 2".
#include <nlohmann/json.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace valgus::json {

// Keeps keys in file order, so errors and materials follow the file.
using Json = nlohmann::ordered_json;

// Parses `text`; malformed JSON, nesting deeper than limits::kMaxJsonDepth and duplicate keys throw valgus::Error
// "origin:line:column: ..." or "origin: key.path: duplicate key".
Json parse(const std::string& text, const std::string& origin);

class Node {
 public:
  Node(const Json& value, std::string path, const std::string& origin)
      : value_(&value), path_(std::move(path)), origin_(&origin) {}

  const Json& json() const { return *value_; }
  const std::string& path() const { return path_; }
  const std::string& origin() const { return *origin_; }

  // Throws valgus::Error "origin: path: what".
  [[noreturn]] void fail(const std::string& what) const;

  bool is_object() const { return value_->is_object(); }
  bool is_string() const { return value_->is_string(); }

  // Each getter checks the type; numbers must be finite as float.
  float number() const;
  std::int64_t integer() const;
  bool boolean() const;
  std::string string() const;
  // Exactly 3 numbers; `shape` names them in the message ("[r, g, b]").
  glm::vec3 vec3(std::string_view shape = "[x, y, z]") const;
  std::vector<Node> elements() const;  // requires an array

  // A member that may be absent, without any check of the other keys
  // (for formats such as glTF whose extensions we ignore). Requires an object.
  std::optional<Node> member(std::string_view key) const;
  // All members in file order. Requires an object.
  std::vector<std::pair<std::string, Node>> members() const;

 private:
  const Json* value_;
  std::string path_;
  const std::string* origin_;
};

// The members of a JSON object whose keys are all known: any key outside
// `allowed` is rejected at construction, naming its full path.
class Object {
 public:
  Object(const Node& node, std::initializer_list<std::string_view> allowed,
         std::string_view context = {});

  std::optional<Node> get(std::string_view key) const { return node_.member(key); }
  Node required(std::string_view key) const;
  const Node& node() const { return node_; }

 private:
  Node node_;
};

// "an object", "a string", ...: the JSON type of `value` for messages.
std::string describe_type(const Json& value);

}  // namespace valgus::json
